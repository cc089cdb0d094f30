// haze's own BVH for the beam query: a 4-wide bounding-volume hierarchy over the photon
// spheres, built with binned SAH (parallel, deterministic), tested four boxes or four
// spheres at a time (SSE, with a scalar fallback of the same semantics).
//
// Why the box test needs no widening: a sphere is reported when its projection t lies in
// [tMin, tMax) and d2 < r^2, so the ray's point at t is inside the sphere, which is
// inside every box above it; the segment [tMin, tMax] itself therefore meets those
// boxes. The boxes and the segment are widened by a few ulps against rounding only.
//
// Layout: nodes of 128 bytes (the six bounds of four children, SoA, and four child
// references); leaves of up to four spheres, one 64-byte packet (x[4], y[4], z[4],
// r2[4]) in leaf order, with the photons' original indices in a parallel array.
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <deque>
#include <limits>
#include <stdexcept>

#include "photons/beam_query.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace haze {
#ifdef HAZE_BVH_STATS
size_t gNodes, gLeaves, gHits, gPackets;
double gFill;
#define STAT(x) x
#else
#define STAT(x)
#endif
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// ---- Four floats at a time --------------------------------------------------------
// min/max follow SSE's minps/maxps: min(a, b) = a < b ? a : b, so a NaN in the first
// operand yields the second. The traversal relies on that to ignore the 0 * inf = NaN
// slab of an axis the ray is parallel to and lies on a face of.
#if defined(__SSE2__)
struct F4 {
  __m128 v;
};
inline F4 load4(const float* p) { return {_mm_load_ps(p)}; }
inline F4 loadu4(const float* p) { return {_mm_loadu_ps(p)}; }
inline void store4(float* p, F4 a) { _mm_store_ps(p, a.v); }
inline F4 splat(float a) { return {_mm_set1_ps(a)}; }
inline F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline F4 min4(F4 a, F4 b) { return {_mm_min_ps(a.v, b.v)}; }
inline F4 max4(F4 a, F4 b) { return {_mm_max_ps(a.v, b.v)}; }
// Bit i set where a[i] <= b[i].
inline unsigned maskLe(F4 a, F4 b) { return unsigned(_mm_movemask_ps(_mm_cmple_ps(a.v, b.v))); }
// Bit i set where lo[i] <= t[i] < hi[i] and d2[i] < r2[i].
inline unsigned maskHit(F4 t, F4 lo, F4 hi, F4 d2, F4 r2) {
  __m128 m = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(t.v, lo.v), _mm_cmplt_ps(t.v, hi.v)),
                        _mm_cmplt_ps(d2.v, r2.v));
  return unsigned(_mm_movemask_ps(m));
}
#else
struct F4 {
  float v[4];
};
inline F4 load4(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline F4 loadu4(const float* p) { return load4(p); }
inline void store4(float* p, F4 a) { std::memcpy(p, a.v, sizeof a.v); }
inline F4 splat(float a) { return {{a, a, a, a}}; }
#define HAZE_F4_OP(NAME, EXPR)                   \
  inline F4 NAME(F4 a, F4 b) {                   \
    F4 r;                                        \
    for (int i = 0; i < 4; ++i) r.v[i] = (EXPR); \
    return r;                                    \
  }
HAZE_F4_OP(operator+, a.v[i] + b.v[i])
HAZE_F4_OP(operator-, a.v[i] - b.v[i])
HAZE_F4_OP(operator*, a.v[i] * b.v[i])
HAZE_F4_OP(min4, a.v[i] < b.v[i] ? a.v[i] : b.v[i])
HAZE_F4_OP(max4, a.v[i] > b.v[i] ? a.v[i] : b.v[i])
#undef HAZE_F4_OP
inline unsigned maskLe(F4 a, F4 b) {
  unsigned m = 0;
  for (int i = 0; i < 4; ++i) m |= unsigned(a.v[i] <= b.v[i]) << i;
  return m;
}
inline unsigned maskHit(F4 t, F4 lo, F4 hi, F4 d2, F4 r2) {
  unsigned m = 0;
  for (int i = 0; i < 4; ++i)
    m |= unsigned(t.v[i] >= lo.v[i] && t.v[i] < hi.v[i] && d2.v[i] < r2.v[i]) << i;
  return m;
}
#endif

// ---- The hierarchy ----------------------------------------------------------------
// Bounds of four children: b[0] lo x, b[1] hi x, b[2] lo y, b[3] hi y, b[4] lo z,
// b[5] hi z. An empty slot has lo = +inf, hi = -inf, which no ray meets.
struct alignas(64) Node4 {
  float b[6][4];
  uint32_t child[4];
};
static_assert(sizeof(Node4) == 128);

// A child reference: a node index, or kLeaf | packet index (one packet per leaf).
constexpr uint32_t kLeaf = 0x80000000u;
constexpr uint32_t kMaxPackets = kLeaf - 1;
constexpr int kLeafSize = 4;

struct alignas(64) Packet {
  float x[4], y[4], z[4], r2[4];  // an unused lane has r2 = -1: never hit
};

// ---- Build --------------------------------------------------------------------------
struct Prim {
  float c[4];  // centre, radius
  uint32_t index;
};

struct Box {
  F4 lo = splat(kInf), hi = splat(-kInf);  // x, y, z, (unused)
  void expand(const Box& b) {
    lo = min4(lo, b.lo);
    hi = max4(hi, b.hi);
  }
  float halfArea() const {
    alignas(16) float l[4], h[4];
    store4(l, lo);
    store4(h, hi);
    float dx = h[0] - l[0], dy = h[1] - l[1], dz = h[2] - l[2];
    if (!(dx >= 0)) return 0.0f;
    return dx * dy + dy * dz + dz * dx;
  }
};

// The sphere's box, widened by a few ulps so that rounding in the traversal's slab test
// never culls a sphere the exact test would accept.
inline Box primBox(const Prim& p) {
  F4 c = loadu4(p.c);
  alignas(16) float a[4];
  store4(a, c);
  float r = std::max(p.c[3], 0.0f);
  float m = std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])});
  F4 pad = splat(r + (r + m) * 1e-6f);
  return {c - pad, c + pad};
}

struct BNode {
  Box box;
  const BNode* kid[2] = {nullptr, nullptr};  // both null in a leaf
  uint32_t begin = 0, count = 0;
};

constexpr int kBins = 32;
constexpr int kMaxSahDepth = 48;  // then median splits, so that the depth stays bounded
constexpr uint32_t kParallelBinning = 1u << 17;
constexpr uint32_t kParallelSplit = 4096;

// Bounds of the boxes and of the centres of a range of prims.
struct RangeBounds {
  Box box, centers;
  void add(const Prim& p) {
    box.expand(primBox(p));
    F4 c = loadu4(p.c);
    centers.lo = min4(centers.lo, c);
    centers.hi = max4(centers.hi, c);
  }
  void join(const RangeBounds& o) {
    box.expand(o.box);
    centers.expand(o.centers);
  }
};

struct Binner {
  int axis[3];
  int axes = 0;
  float lo[3], scale[3];
  int bin(const Prim& p, int a) const {
    int k = int((p.c[axis[a]] - lo[a]) * scale[a]);
    return std::clamp(k, 0, kBins - 1);
  }
};

struct Bins {
  Box box[3][kBins];
  uint32_t count[3][kBins] = {};
  void add(const Binner& b, const Prim& p) {
    Box pb = primBox(p);
    for (int a = 0; a < b.axes; ++a) {
      int k = b.bin(p, a);
      box[a][k].expand(pb);
      ++count[a][k];
    }
  }
  void join(const Bins& o, int axes) {
    for (int a = 0; a < axes; ++a)
      for (int k = 0; k < kBins; ++k) {
        box[a][k].expand(o.box[a][k]);
        count[a][k] += o.count[a][k];
      }
  }
};

// The cost of a leaf of n spheres, in packets.
inline float packets(uint32_t n) { return float((n + kLeafSize - 1) / kLeafSize); }

class Builder {
 public:
  explicit Builder(std::vector<Prim>& prims) : prims_(prims) {}

  const BNode* build() {
    RangeBounds rb = bounds(0, uint32_t(prims_.size()));
    return buildRange(0, uint32_t(prims_.size()), rb, 0);
  }

 private:
  // min/max and integer counts are associative, so the parallel reductions give the
  // same bounds and bins for any thread count and partitioning.
  RangeBounds bounds(uint32_t begin, uint32_t end) const {
    auto body = [this](const tbb::blocked_range<uint32_t>& r, RangeBounds acc) {
      for (uint32_t i = r.begin(); i < r.end(); ++i) acc.add(prims_[i]);
      return acc;
    };
    if (end - begin < kParallelBinning) return body({begin, end}, RangeBounds{});
    return tbb::parallel_reduce(tbb::blocked_range<uint32_t>(begin, end, 1u << 14), RangeBounds{},
                                body, [](RangeBounds a, const RangeBounds& b) {
                                  a.join(b);
                                  return a;
                                });
  }

  Bins bin(uint32_t begin, uint32_t end, const Binner& b) const {
    auto body = [this, &b](const tbb::blocked_range<uint32_t>& r, Bins acc) {
      for (uint32_t i = r.begin(); i < r.end(); ++i) acc.add(b, prims_[i]);
      return acc;
    };
    if (end - begin < kParallelBinning) return body({begin, end}, Bins{});
    return tbb::parallel_reduce(tbb::blocked_range<uint32_t>(begin, end, 1u << 14), Bins{}, body,
                                [&b](Bins x, const Bins& y) {
                                  x.join(y, b.axes);
                                  return x;
                                });
  }

  BNode* newNode() { return &arena_.local().emplace_back(); }

  const BNode* buildRange(uint32_t begin, uint32_t end, const RangeBounds& rb, int depth) {
    BNode* node = newNode();
    node->box = rb.box;
    node->begin = begin;
    node->count = end - begin;
    const uint32_t n = end - begin;
    if (n <= uint32_t(kLeafSize)) return node;

    alignas(16) float clo[4], chi[4];
    store4(clo, rb.centers.lo);
    store4(chi, rb.centers.hi);
    Binner binner;
    for (int a = 0; a < 3; ++a) {
      float ext = chi[a] - clo[a];
      if (ext > 0 && std::isfinite(ext)) {
        binner.axis[binner.axes] = a;
        binner.lo[binner.axes] = clo[a];
        binner.scale[binner.axes] = float(kBins) * (1.0f - 1e-6f) / ext;
        ++binner.axes;
      }
    }

    uint32_t mid = begin + n / 2;
    bool sah = depth < kMaxSahDepth && binner.axes > 0;
    if (sah) {
      Bins bins = bin(begin, end, binner);
      float best = kInf;
      int bestAxis = -1, bestSplit = -1;
      uint32_t bestLeft = 0;
      for (int a = 0; a < binner.axes; ++a) {
        // Right-to-left sweep of the costs of the right sides, then left-to-right.
        float rightCost[kBins];
        Box acc;
        uint32_t cnt = 0;
        for (int k = kBins - 1; k > 0; --k) {
          acc.expand(bins.box[a][k]);
          cnt += bins.count[a][k];
          rightCost[k] = cnt ? acc.halfArea() * packets(cnt) : kInf;
        }
        acc = Box{};
        cnt = 0;
        for (int k = 0; k < kBins - 1; ++k) {
          acc.expand(bins.box[a][k]);
          cnt += bins.count[a][k];
          if (cnt == 0 || cnt == n) continue;
          float cost = acc.halfArea() * packets(cnt) + rightCost[k + 1];
          if (cost < best) {
            best = cost;
            bestAxis = a;
            bestSplit = k;
            bestLeft = cnt;
          }
        }
      }
      if (bestAxis < 0) {
        sah = false;
      } else {
        const Binner& b = binner;
        const int a = bestAxis, s = bestSplit;
        Prim* first = prims_.data() + begin;
        std::partition(first, prims_.data() + end,
                       [&b, a, s](const Prim& p) { return b.bin(p, a) <= s; });
        mid = begin + bestLeft;
      }
    }
    if (!sah) {
      // Median along the widest axis of the centres; ties by index, so the order is
      // fixed by the input alone.
      int axis = 0;
      for (int a = 1; a < 3; ++a)
        if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
      std::nth_element(prims_.begin() + begin, prims_.begin() + mid, prims_.begin() + end,
                       [axis](const Prim& p, const Prim& q) {
                         if (p.c[axis] != q.c[axis]) return p.c[axis] < q.c[axis];
                         return p.index < q.index;
                       });
    }

    const BNode* kids[2];
    auto left = [&] { kids[0] = buildRange(begin, mid, bounds(begin, mid), depth + 1); };
    auto right = [&] { kids[1] = buildRange(mid, end, bounds(mid, end), depth + 1); };
    if (n >= kParallelSplit) {
      tbb::parallel_invoke(left, right);
    } else {
      left();
      right();
    }
    node->kid[0] = kids[0];
    node->kid[1] = kids[1];
    return node;
  }

  std::vector<Prim>& prims_;
  // Nodes live in per-thread deques (stable addresses) until they are flattened.
  tbb::enumerable_thread_specific<std::deque<BNode>> arena_;
};

// ---- The query structure ----------------------------------------------------------
class BvhBeamQuery final : public BeamQuery {
 public:
  void build(const std::vector<Vec3>& centers, const std::vector<float>& radii) override {
    if (centers.size() != radii.size())
      throw std::invalid_argument("beam query: as many radii as centres are needed");
    if (centers.size() >= size_t(kMaxPackets))
      throw std::length_error("beam query: too many photons");
    nodes_.clear();
    nodes_.shrink_to_fit();
    packets_.clear();
    packets_.shrink_to_fit();
    indices_.clear();
    indices_.shrink_to_fit();
    root_ = kLeaf;
    if (centers.empty()) return;

    std::vector<Prim> prims(centers.size());
    for (size_t i = 0; i < centers.size(); ++i)
      prims[i] = {{centers[i].x, centers[i].y, centers[i].z, radii[i]}, uint32_t(i)};
    Builder builder(prims);
    const BNode* root = builder.build();
    // Flattening in depth-first, left-to-right order, so leaves come in the order of
    // their prims.
    packets_.reserve((prims.size() + kLeafSize - 1) / kLeafSize + prims.size() / 8);
    indices_.reserve(packets_.capacity() * kLeafSize);
    nodes_.reserve(packets_.capacity() / 2);
    root_ = flatten(root, prims);
    STAT(gFill = double(prims.size()) / double(packets_.size());)
  }

  void query(const Ray& ray, float tMin, float tMax, std::vector<BeamHit>& out) const override {
    out.clear();
    if (packets_.empty() || !(tMin < tMax)) return;
    // The segment, widened by a few ulps for the box tests only.
    const float tLo = tMin - std::abs(tMin) * 1e-6f, tHi = tMax + std::abs(tMax) * 1e-6f;
    const Vec3 o = ray.o, d = ray.d;
    // 1 / +0 = +inf, so a zero component (of either sign) selects the lo planes as near.
    const float inv[3] = {1.0f / (d.x == 0 ? 0.0f : d.x), 1.0f / (d.y == 0 ? 0.0f : d.y),
                          1.0f / (d.z == 0 ? 0.0f : d.z)};
    const int nearX = inv[0] < 0, nearY = 2 + (inv[1] < 0), nearZ = 4 + (inv[2] < 0);
    const int farX = nearX ^ 1, farY = nearY ^ 1, farZ = nearZ ^ 1;
    const F4 ox = splat(o.x), oy = splat(o.y), oz = splat(o.z);
    const F4 dx = splat(d.x), dy = splat(d.y), dz = splat(d.z);
    const F4 ix = splat(inv[0]), iy = splat(inv[1]), iz = splat(inv[2]);
    const F4 tLo4 = splat(tLo), tHi4 = splat(tHi), tMin4 = splat(tMin), tMax4 = splat(tMax);
    const Node4* nodes = nodes_.data();
    const Packet* packets = packets_.data();
    const uint32_t* indices = indices_.data();

    auto leaf = [&](uint32_t ref) {
      const uint32_t p = ref & ~kLeaf;
      STAT(++gLeaves; ++gPackets;)
      const Packet& pk = packets[p];
      F4 vx = load4(pk.x) - ox, vy = load4(pk.y) - oy, vz = load4(pk.z) - oz;
      F4 t = vx * dx + vy * dy + vz * dz;
      F4 ex = vx - dx * t, ey = vy - dy * t, ez = vz - dz * t;
      F4 d2 = ex * ex + ey * ey + ez * ez;
      unsigned m = maskHit(t, tMin4, tMax4, d2, load4(pk.r2));
      if (!m) return;
      alignas(16) float ts[4], d2s[4];
      store4(ts, t);
      store4(d2s, d2);
      do {
        int i = std::countr_zero(m);
        m &= m - 1;
        STAT(++gHits;)
        out.push_back({indices[size_t(p) * kLeafSize + i], ts[i], d2s[i]});
      } while (m);
    };

    // Each node pushes at most three more entries than it pops; the build bounds the
    // depth by kMaxSahDepth + 32.
    uint32_t stack[3 * (kMaxSahDepth + 34)];
    int sp = 0;
    stack[sp++] = root_;
    while (sp > 0) {
      const uint32_t ref = stack[--sp];
      if (ref & kLeaf) {
        leaf(ref);
        continue;
      }
      const Node4& nd = nodes[ref];
      STAT(++gNodes;)
      // The axis term goes first: a NaN slab (0 * inf) leaves the accumulator as it is.
      F4 tn = max4((load4(nd.b[nearX]) - ox) * ix, tLo4);
      F4 tf = min4((load4(nd.b[farX]) - ox) * ix, tHi4);
      tn = max4((load4(nd.b[nearY]) - oy) * iy, tn);
      tf = min4((load4(nd.b[farY]) - oy) * iy, tf);
      tn = max4((load4(nd.b[nearZ]) - oz) * iz, tn);
      tf = min4((load4(nd.b[farZ]) - oz) * iz, tf);
      unsigned m = maskLe(tn, tf);
      while (m) {
        int i = std::countr_zero(m);
        m &= m - 1;
        const uint32_t c = nd.child[i];
        if (c & kLeaf) {
          leaf(c);
        } else {
          stack[sp++] = c;
        }
      }
    }
  }

  size_t bytes() const override {
    return nodes_.size() * sizeof(Node4) + packets_.size() * sizeof(Packet) +
           indices_.size() * sizeof(uint32_t);
  }
  std::string name() const override { return "bvh"; }

 private:
  uint32_t flattenLeaf(const BNode* b, const std::vector<Prim>& prims) {
    const uint32_t p = uint32_t(packets_.size());
    Packet& pk = packets_.emplace_back();
    for (int i = 0; i < kLeafSize; ++i) {
      if (uint32_t(i) < b->count) {
        const Prim& q = prims[b->begin + uint32_t(i)];
        pk.x[i] = q.c[0];
        pk.y[i] = q.c[1];
        pk.z[i] = q.c[2];
        pk.r2[i] = q.c[3] * q.c[3];
        indices_.push_back(q.index);
      } else {
        pk.x[i] = pk.y[i] = pk.z[i] = 0.0f;
        pk.r2[i] = -1.0f;
        indices_.push_back(0);
      }
    }
    return kLeaf | p;
  }

  uint32_t flatten(const BNode* b, const std::vector<Prim>& prims) {
    if (!b->kid[0]) return flattenLeaf(b, prims);
    // Up to four children: open the inner child of largest area until there are four.
    const BNode* kids[4] = {b->kid[0], b->kid[1]};
    int k = 2;
    while (k < 4) {
      int best = -1;
      float bestArea = -1;
      for (int i = 0; i < k; ++i) {
        if (!kids[i]->kid[0]) continue;
        float a = kids[i]->box.halfArea();
        if (a > bestArea) {
          bestArea = a;
          best = i;
        }
      }
      if (best < 0) break;
      const BNode* open = kids[best];
      for (int i = k; i > best + 1; --i) kids[i] = kids[i - 1];
      kids[best] = open->kid[0];
      kids[best + 1] = open->kid[1];
      ++k;
    }
    const uint32_t index = uint32_t(nodes_.size());
    nodes_.emplace_back();
    for (int i = 0; i < 4; ++i) {
      alignas(16) float lo[4], hi[4];
      if (i < k) {
        store4(lo, kids[i]->box.lo);
        store4(hi, kids[i]->box.hi);
      } else {
        std::fill_n(lo, 4, kInf);
        std::fill_n(hi, 4, -kInf);
      }
      Node4& nd = nodes_[index];
      for (int a = 0; a < 3; ++a) {
        nd.b[2 * a][i] = lo[a];
        nd.b[2 * a + 1][i] = hi[a];
      }
      nd.child[i] = 0;
    }
    for (int i = 0; i < k; ++i) {
      uint32_t ref = flatten(kids[i], prims);
      nodes_[index].child[i] = ref;
    }
    return index;
  }

  std::vector<Node4> nodes_;
  std::vector<Packet> packets_;
  std::vector<uint32_t> indices_;
  uint32_t root_ = kLeaf;
};

}  // namespace

std::unique_ptr<BeamQuery> makeBvhBeamQuery() { return std::make_unique<BvhBeamQuery>(); }

}  // namespace haze
