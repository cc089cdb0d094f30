#include "photons/photon_map.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>

namespace haze {

namespace {
void buildRange(std::vector<Photon>& ph, uint32_t lo, uint32_t hi) {
  if (hi - lo == 0) return;
  Bounds3 b;
  for (uint32_t i = lo; i < hi; ++i) b.expand(ph[i].p);
  Vec3 ext = b.hi - b.lo;
  int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  uint32_t mid = lo + (hi - lo) / 2;
  // Ties are broken by the remaining coordinates so the tree does not depend on the
  // order nth_element happens to leave equal keys in.
  std::nth_element(ph.begin() + lo, ph.begin() + mid, ph.begin() + hi,
                   [axis](const Photon& a, const Photon& c) {
                     if (a.p[axis] != c.p[axis]) return a.p[axis] < c.p[axis];
                     if (a.p.x != c.p.x) return a.p.x < c.p.x;
                     if (a.p.y != c.p.y) return a.p.y < c.p.y;
                     return a.p.z < c.p.z;
                   });
  ph[mid].axis = uint8_t(axis);
  if (hi - lo > 50000) {
    tbb::parallel_invoke([&] { buildRange(ph, lo, mid); }, [&] { buildRange(ph, mid + 1, hi); });
  } else {
    buildRange(ph, lo, mid);
    buildRange(ph, mid + 1, hi);
  }
}
}  // namespace

void PhotonMap::build() {
  if (photons_.size() >= (size_t(1) << 31)) photons_.resize((size_t(1) << 31) - 1);
  buildRange(photons_, 0, uint32_t(photons_.size()));
}

void PhotonMap::knn(const Vec3& x, int k, float maxRadius2, KnnResult& out) const {
  out.neighbors.clear();
  out.radius2 = maxRadius2;
  if (photons_.empty() || k < 1) return;
  // Max-heap of the k closest so far; once full, its top bounds the search.
  std::vector<Neighbor>& heap = out.neighbors;
  heap.reserve(size_t(k));
  float r2 = maxRadius2;
  // Each pending range carries the squared distance from x to the splitting plane that
  // separates it from x (0 on x's side); it is skipped once the radius shrinks below.
  struct Range {
    uint32_t lo, hi;
    float plane2;
  };
  Range stack[128];
  int top = 0;
  stack[top++] = {0, uint32_t(photons_.size()), 0.0f};
  while (top > 0) {
    Range r = stack[--top];
    if (r.plane2 >= r2) continue;
    uint32_t mid = r.lo + (r.hi - r.lo) / 2;
    const Photon& ph = photons_[mid];
    float d2 = lengthSquared(ph.p - x);
    if (d2 < r2) {
      if (int(heap.size()) < k) {
        heap.push_back({d2, mid});
        std::push_heap(heap.begin(), heap.end());
        if (int(heap.size()) == k) r2 = heap.front().d2;
      } else {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = {d2, mid};
        std::push_heap(heap.begin(), heap.end());
        r2 = heap.front().d2;
      }
    }
    if (r.hi - r.lo == 1) continue;
    float delta = x[ph.axis] - ph.p[ph.axis];
    float delta2 = delta * delta;
    // Far side first on the stack, so the near side is searched first.
    if (delta < 0) {
      if (mid + 1 < r.hi && delta2 < r2) stack[top++] = {mid + 1, r.hi, delta2};
      if (mid > r.lo) stack[top++] = {r.lo, mid, r.plane2};
    } else {
      if (mid > r.lo && delta2 < r2) stack[top++] = {r.lo, mid, delta2};
      if (mid + 1 < r.hi) stack[top++] = {mid + 1, r.hi, r.plane2};
    }
  }
  if (int(heap.size()) == k) {
    // Drop the k-th: it defines the radius.
    std::pop_heap(heap.begin(), heap.end());
    out.radius2 = heap.back().d2;
    heap.pop_back();
  }
}

}  // namespace haze
