// haze's own BVH for the beam query: a 4-wide bounding-volume hierarchy over the photon
// spheres, tested four boxes or four spheres at a time (SSE, with a scalar fallback of
// the same semantics), built in parallel and deterministically.
//
// Why the box test needs no widening by the radius: a sphere is reported when its
// projection t lies in [tMin, tMax) and d2 < r^2, so the ray's point at t is inside the
// sphere, which is inside every box above it; the segment [tMin, tMax] itself therefore
// meets those boxes. Boxes and segment are widened by a few ulps against rounding only.
//
// The tree: splits by count, at multiples of kPacket (8) spheres, along the widest axis
// of the centres (ties by index), shaped as a complete 4-ary tree but for its last
// branches (childUnit). All leaves but the last hold kPacket spheres, leaf i holds
// spheres 8i .. 8i + 7 of the reordered set, and the layout (nodes in depth-first order)
// follows from the input alone, so the structure is the same for any thread count. In
// haze's measurements this answers the query faster than binned SAH. With the adaptive
// radius the boxes are dominated by the radii, so small leaves cull little: leaves of
// four were faster than eight with nodes of 128 bytes, eight are faster with nodes of 64
// (docs/results.md, issue 19).
//
// Layout: nodes of 64 bytes, one cache line (the node's box, its four children's boxes
// in 8-bit quanta of it, and four child references; a node over leaves bounds them by
// spheres instead, see Node4); leaves are packets of eight spheres
// (x[8], y[8], z[8], r2[8], 128 bytes, tested four lanes at a time), the photons' original
// indices in a parallel array (order()). Large arrays ask for transparent huge pages
// (fewer TLB misses in the query, far fewer page faults in the build).
//
// The query is branch-free where it can be: hit children are appended to the node stack
// or to a batch of leaves by masked stores, nodes pass through a ring of prefetched ones
// before they are tested, the leaves of a batch are tested with prefetching, and hits are
// appended to a local buffer by masked stores.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <new>
#include <stdexcept>
#include <utility>

#include "photons/big_array.h"
#include "photons/disc_query.h"
#include "photons/float4.h"

namespace haze {
namespace {

using namespace float4;  // NOLINT: the query is written in these operations

constexpr float kInf = std::numeric_limits<float>::infinity();

// ---- The hierarchy ----------------------------------------------------------------
// A node of four children in one cache line: the children's boxes quantised to 8 bits a
// plane within the node's own box (the compressed wide BVH of Ylitie, Karras & Laine
// 2017, "Efficient Incoherent Ray Traversal on GPUs Through Compressed Wide BVHs", there
// with 8 children). Plane j of axis a is at lo[a] + q * scale[a] with q in 0 .. 255,
// rounded outward, so each child's box holds its spheres. q[0] lo x, q[1] hi x, q[2] lo y,
// q[3] hi y, q[4] lo z, q[5] hi z. An empty slot has child reference 0 (node 0 is the
// root, no one's child).
//
// A node whose children are all leaves (a "ball" node) bounds them by spheres instead:
// with the adaptive radius a leaf's box is not much bigger than one photon's sphere, and
// a sphere about the leaf's centroid, of radius R >= |c_i - c| + r_i for each of its
// spheres, culls about a third of the leaves whose box a ray meets. (Where a ray meets
// sphere i at its projection t_i, it passes within R of c at t_i +- |c_i - c|.) Its
// children are consecutive leaves, first .. first + count - 1; their centres are in
// 16-bit quanta of scale[0] from lo, rounded to nearest, their radii in the same quanta
// rounded up, with the centres' rounding added.
struct alignas(64) Node4 {
  float lo[3], scale[3];
  union {
    struct {
      uint8_t q[6][4];
      uint32_t child[4];
    } box;
    struct {
      uint16_t c[3][4], R[4];
      uint32_t first, count;
    } ball;
  };
};
static_assert(sizeof(Node4) == 64);

constexpr uint32_t kPacket = 8;  // spheres per leaf, a multiple of 4
// A child reference: a node index, kBall | the index of a ball node, or kLeaf | leaf
// index.
constexpr uint32_t kLeaf = 0x80000000u, kBall = 0x40000000u;
constexpr uint32_t kIndex = ~(kLeaf | kBall);

struct alignas(64) Packet {
  float x[kPacket], y[kPacket], z[kPacket], r2[kPacket];  // an unused lane: r2 = -1, never hit
};

// A bound on the depth: ceil(log4(packets)) <= 16.
constexpr int kMaxDepth = 32;

// ---- Build --------------------------------------------------------------------------
struct Prim {
  float c[4];  // centre, radius
  uint32_t index;
};

// (The accumulator is the second operand of min4/max4 throughout.)
struct Box {
  F4 lo = splat(kInf), hi = splat(-kInf);  // x, y, z, (unused)
  void expand(const Box& b) {
    lo = min4(b.lo, lo);
    hi = max4(b.hi, hi);
  }
};

// Bounds of the spheres and of the centres of a range of prims.
struct RangeBounds {
  Box box, centers;
  void add(const Prim& p) {
    F4 c = loadu4(p.c), r = splat(std::max(p.c[3], 0.0f));
    box.lo = min4(c - r, box.lo);
    box.hi = max4(c + r, box.hi);
    centers.lo = min4(c, centers.lo);
    centers.hi = max4(c, centers.hi);
  }
  void join(const RangeBounds& o) {
    box.expand(o.box);
    centers.expand(o.centers);
  }
};

constexpr uint32_t kParallelPass = 1u << 16;
constexpr uint32_t kParallelTask = 1u << 12;

inline uint32_t packetsOf(uint32_t n) { return (n + kPacket - 1) / kPacket; }

// The tree is a complete 4-ary one but for its last branches: a node over p > 1 packets
// has ceil(p / u) children of u packets, the last one of the rest, with u the largest
// power of 4 below p. So (almost) all nodes have four children, whereas halving twice
// leaves many with two when p is not near a power of 4.
inline uint32_t childUnit(uint32_t p) {
  uint32_t u = 1;
  while (4 * uint64_t(u) < p) u *= 4;
  return u;
}

// A range of prims: [begin, end), with its bounds.
struct Range {
  uint32_t begin, end;
  RangeBounds rb;
  uint32_t size() const { return end - begin; }
};

// The order of the splits: by one coordinate, ties by index (a strict total order, so
// the split depends on the input alone).
struct AxisLess {
  int axis;
  bool operator()(const Prim& a, const Prim& b) const {
    float x = a.c[axis], y = b.c[axis];
    return (x < y) | ((x == y) & (a.index < b.index));
  }
};

// Moves the prims for which pred holds to the front, without branches; returns their
// number.
template <class Pred>
uint32_t partitionBy(Prim* a, uint32_t n, Pred pred) {
  uint32_t s = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const Prim x = a[i];
    const bool b = pred(x);
    a[i] = a[s];
    a[s] = x;
    s += uint32_t(b);
  }
  return s;
}

// Reorders a[0, n) so that a[0, k) holds the k smallest in AxisLess{axis}: Floyd and
// Rivest's selection, with two pivots from a sample bracketing rank k and branch-free
// partitions (about 1.5 n moves); std::nth_element finishes small ranges.
void select(Prim* a, uint32_t n, uint32_t k, int axis) {
  const AxisLess less{axis};
  uint32_t lo = 0, hi = n;  // rank k lies in [lo, hi)
  for (int round = 0; round < 8 && hi - lo > 128; ++round) {
    const uint32_t m = hi - lo;
    // Samples of 128 (pivots 10 ranks either side) or 32 (4 ranks).
    const int sampleSize = m >= 8192 ? 128 : 32, spread = m >= 8192 ? 10 : 4;
    Prim sample[128];
    for (int i = 0; i < sampleSize; ++i)
      sample[i] = a[lo + uint32_t((uint64_t(i) * 2 + 1) * m / (2 * uint64_t(sampleSize)))];
    std::sort(sample, sample + sampleSize, less);
    const int rank = int(uint64_t(k - lo) * uint64_t(sampleSize) / m);
    const int r1 = rank - spread, r2 = rank + spread;
    if (r1 > 0) {
      const Prim p = sample[r1];
      const uint32_t below = partitionBy(a + lo, m, [&](const Prim& x) { return less(x, p); });
      if (k < lo + below) {
        hi = lo + below;
        continue;
      }
      lo += below;
    }
    if (r2 < sampleSize - 1) {
      const Prim p = sample[r2];
      const uint32_t upTo =
          partitionBy(a + lo, hi - lo, [&](const Prim& x) { return !less(p, x); });
      if (k >= lo + upTo) {
        lo += upTo;
        continue;
      }
      hi = lo + upTo;
    }
  }
  std::nth_element(a + lo, a + k, a + hi, less);
}

class Builder {
 public:
  Builder(BigArray<Prim>& prims, BigArray<Node4>& nodes, const std::map<uint32_t, uint32_t>& count)
      : prims_(prims), nodes_(nodes), count_(count) {}

  // Node `index` over range r (more than one packet); its subtree takes the indices from
  // there on, depth first.
  void build(uint32_t index, const Range& r) {
    // Children of childUnit(P) packets each, but the last: a split after the first
    // ceil(c / 2) children, then one in each group of two.
    const uint32_t unit = childUnit(packetsOf(r.size()));
    const int c = int((packetsOf(r.size()) + unit - 1) / unit);
    Range kids[4], groups[2];
    split(r, unit * uint32_t((c + 1) / 2), groups);
    auto pair = [&](const Range& g, Range* out) {
      if (packetsOf(g.size()) > unit) {
        split(g, unit, out);
      } else {
        out[0] = g;
      }
    };
    const int leftKids = (c + 1) / 2;
    if (r.size() >= kParallelTask) {
      tbb::parallel_invoke([&] { pair(groups[0], kids); },
                           [&] { pair(groups[1], kids + leftKids); });
    } else {
      pair(groups[0], kids);
      pair(groups[1], kids + leftKids);
    }
    const int k = c;

    Node4& nd = nodes_[index];
    if (packetsOf(r.size()) <= 4) {  // every child a leaf
      ball(nd, kids, k);
      return;
    }
    uint32_t next = index + 1, first[4] = {};
    alignas(16) float lo[4][4], hi[4][4];  // the children's boxes, widened
    for (int i = 0; i < 4; ++i) {
      nd.box.child[i] = 0;
      if (i >= k) continue;
      store4(lo[i], kids[i].rb.box.lo);
      store4(hi[i], kids[i].rb.box.hi);
      for (int a = 0; a < 3; ++a) {
        // Widened by a few ulps, so that rounding in the slab test never culls a sphere
        // the exact test accepts.
        const float pad = std::max(std::abs(lo[i][a]), std::abs(hi[i][a])) * 1e-6f;
        lo[i][a] -= pad;
        hi[i][a] += pad;
      }
      if (kids[i].size() <= kPacket) {
        nd.box.child[i] = kLeaf | kids[i].begin / kPacket;
      } else {
        first[i] = next;
        nd.box.child[i] = next | (packetsOf(kids[i].size()) <= 4 ? kBall : 0);
        next += count_.at(packetsOf(kids[i].size()));
      }
    }
    quantise(nd, lo, hi, k);
    auto child = [&](int i) {
      if (kids[i].size() > kPacket) build(first[i], kids[i]);
    };
    if (r.size() >= kParallelTask) {
      tbb::parallel_invoke([&] { child(0); }, [&] { child(1); },
                           [&] {
                             if (k > 2) child(2);
                           },
                           [&] {
                             if (k > 3) child(3);
                           });
    } else {
      for (int i = 0; i < k; ++i) child(i);
    }
  }

  // The node's box and its children's planes in quanta of it, rounded outward (an empty
  // slot gets the inverted box 255 .. 0, and child 0 besides).
  static void quantise(Node4& nd, const float (*lo)[4], const float (*hi)[4], int k) {
    for (int a = 0; a < 3; ++a) {
      float l = kInf, h = -kInf;
      for (int i = 0; i < k; ++i) {
        l = std::min(l, lo[i][a]);
        h = std::max(h, hi[i][a]);
      }
      // A scale (about the smallest) with l + 255 scale >= h in floats.
      float s = (h - l) / 255.0f;
      float step = std::max(s * 0x1p-23f, std::numeric_limits<float>::denorm_min());
      for (; l + 255.0f * s < h; step *= 2.0f) s += step;
      nd.lo[a] = l;
      nd.scale[a] = s;
      for (int i = 0; i < 4; ++i) {
        int ql = 255, qh = 0;
        if (i < k && s > 0 && std::isfinite(s)) {
          ql = std::clamp(int(std::floor((lo[i][a] - l) / s)), 0, 255);
          while (ql > 0 && l + float(ql) * s > lo[i][a]) --ql;
          qh = std::clamp(int(std::ceil((hi[i][a] - l) / s)), 0, 255);
          while (qh < 255 && l + float(qh) * s < hi[i][a]) ++qh;
        } else if (i < k) {
          ql = 0;  // a flat box (s = 0: every plane at l) or an unbounded one (NaN scale:
          qh = 0;  // its tests are NaN, which the traversal ignores, so never culled)
        }
        nd.box.q[2 * a][i] = uint8_t(ql);
        nd.box.q[2 * a + 1][i] = uint8_t(qh);
      }
    }
  }

  // A ball node over the k leaves kids[0, k).
  void ball(Node4& nd, const Range* kids, int k) const {
    double c[4][3] = {}, R[4] = {}, lo[3], hi[3], extent = 0;
    for (int a = 0; a < 3; ++a) {
      lo[a] = kInf;
      hi[a] = -kInf;
    }
    for (int i = 0; i < k; ++i) {
      const Prim* q = prims_.data() + kids[i].begin;
      const uint32_t m = kids[i].size();
      for (uint32_t j = 0; j < m; ++j)
        for (int a = 0; a < 3; ++a) c[i][a] += double(q[j].c[a]) / double(m);
      for (uint32_t j = 0; j < m; ++j) {
        double d2 = 0;
        for (int a = 0; a < 3; ++a) {
          d2 += (double(q[j].c[a]) - c[i][a]) * (double(q[j].c[a]) - c[i][a]);
          extent = std::max(extent, std::abs(double(q[j].c[a])));
        }
        R[i] = std::max(R[i], std::sqrt(d2) + std::max(double(q[j].c[3]), 0.0));
      }
      // Against the rounding of the query's test (as the boxes' pad).
      R[i] = R[i] * (1 + 1e-5) + extent * 1e-6;
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], c[i][a] - R[i]);
        hi[a] = std::max(hi[a], c[i][a] + R[i]);
      }
    }
    double size = 0;
    for (int a = 0; a < 3; ++a) size = std::max(size, hi[a] - lo[a]);
    // The quantum: centres within lo + [0, 65535] quanta, radii (at most size / 2, plus
    // the centres' rounding) as well.
    const float u = float(size / 65000.0);
    for (int a = 0; a < 3; ++a) {
      nd.lo[a] = float(lo[a]);
      nd.scale[a] = u;
    }
    nd.ball.first = kids[0].begin / kPacket;
    nd.ball.count = uint32_t(k);
    for (int i = 0; i < 4; ++i) {
      double err2 = 0;  // the squared distance from the centre as the query computes it
      for (int a = 0; a < 3; ++a) {
        long q = 0;
        if (i < k && u > 0) q = std::lround((c[i][a] - double(nd.lo[a])) / double(u));
        q = std::clamp(q, 0L, 65535L);
        nd.ball.c[a][i] = uint16_t(q);
        const double e = double(nd.lo[a]) + double(q) * double(u) - c[i][a];
        err2 += e * e;
      }
      long qR = 0;
      if (i < k) qR = u > 0 ? long(std::ceil((R[i] + std::sqrt(err2)) / double(u))) + 2 : 0;
      nd.ball.R[i] = uint16_t(std::clamp(qR, 0L, 65535L));
    }
  }

  // min/max are associative, so the parallel reduction gives the same bounds for any
  // thread count and partitioning.
  RangeBounds bounds(uint32_t begin, uint32_t end) const {
    auto body = [this](const tbb::blocked_range<uint32_t>& r, RangeBounds acc) {
      for (uint32_t i = r.begin(); i < r.end(); ++i) acc.add(prims_[i]);
      return acc;
    };
    if (end - begin < kParallelPass) return body({begin, end}, RangeBounds{});
    return tbb::parallel_reduce(tbb::blocked_range<uint32_t>(begin, end, 1u << 14), RangeBounds{},
                                body, [](RangeBounds a, const RangeBounds& b) {
                                  a.join(b);
                                  return a;
                                });
  }

 private:
  // Splits r after its first `packets` packets, along the widest axis of its centres.
  void split(const Range& r, uint32_t packets, Range* out) {
    alignas(16) float clo[4], chi[4];
    store4(clo, r.rb.centers.lo);
    store4(chi, r.rb.centers.hi);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
    const uint32_t mid = r.begin + packets * kPacket;
    select(prims_.data() + r.begin, r.size(), mid - r.begin, axis);
    auto left = [&] { out[0] = {r.begin, mid, bounds(r.begin, mid)}; };
    auto right = [&] { out[1] = {mid, r.end, bounds(mid, r.end)}; };
    if (r.size() >= kParallelTask) {
      tbb::parallel_invoke(left, right);
    } else {
      left();
      right();
    }
  }

  BigArray<Prim>& prims_;
  BigArray<Node4>& nodes_;
  const std::map<uint32_t, uint32_t>& count_;
};

// The number of nodes of the subtree over p > 1 packets, memoised (the splits reach at
// most two values of p per level).
uint32_t countNodes(uint32_t p, std::map<uint32_t, uint32_t>& memo) {
  auto it = memo.find(p);
  if (it != memo.end()) return it->second;
  uint32_t n = 1;
  const uint32_t unit = childUnit(p), c = (p + unit - 1) / unit;
  if (unit > 1) n += (c - 1) * countNodes(unit, memo);
  if (p - (c - 1) * unit > 1) n += countNodes(p - (c - 1) * unit, memo);
  memo[p] = n;
  return n;
}

// ---- The query structure ----------------------------------------------------------
static_assert(sizeof(DiscHit) == 16 && offsetof(DiscHit, t) == 4 && offsetof(DiscHit, d2) == 8 &&
              offsetof(DiscHit, r2) == 12);

class BvhDiscQuery final : public DiscQuery {
 public:
  void build(const std::vector<Vec3>& centers, const std::vector<float>& radii) override {
    if (centers.size() != radii.size())
      throw std::invalid_argument("beam query: as many radii as centres are needed");
    if (centers.size() >= size_t(1) << 31)
      throw std::length_error("beam query: at most 2^31 - 1 photons");
    nodes_ = {};
    packets_ = {};
    indices_ = {};
    root_ = kLeaf;
    const uint32_t total = uint32_t(centers.size());
    if (total == 0) return;

    // Photons with a NaN or infinite centre or a NaN radius can never be hit (and would
    // break the splits' order): they are left out.
    auto valid = [&](uint32_t i) { return isFinite(centers[i]) && !std::isnan(radii[i]); };
    const bool allValid = tbb::parallel_reduce(
        tbb::blocked_range<uint32_t>(0, total, 1u << 14), true,
        [&](const tbb::blocked_range<uint32_t>& r, bool ok) {
          for (uint32_t i = r.begin(); ok && i < r.end(); ++i) ok = valid(i);
          return ok;
        },
        [](bool a, bool b) { return a && b; });
    uint32_t n = total;
    if (!allValid) {
      n = 0;
      for (uint32_t i = 0; i < total; ++i) n += valid(i);
      if (n == 0) return;
    }
    BigArray<Prim> prims(n);
    if (allValid) {
      tbb::parallel_for(tbb::blocked_range<uint32_t>(0, n, 1u << 14), [&](const auto& r) {
        for (uint32_t i = r.begin(); i < r.end(); ++i)
          prims[i] = {{centers[i].x, centers[i].y, centers[i].z, radii[i]}, i};
      });
    } else {
      for (uint32_t i = 0, j = 0; i < total; ++i)
        if (valid(i)) prims[j++] = {{centers[i].x, centers[i].y, centers[i].z, radii[i]}, i};
    }
    const uint32_t packetCount = packetsOf(n);
    std::map<uint32_t, uint32_t> count;
    if (packetCount > 1) {
      nodes_ = BigArray<Node4>(countNodes(packetCount, count));
      Builder builder(prims, nodes_, count);
      builder.build(0, {0, n, builder.bounds(0, n)});
      root_ = packetCount <= 4 ? kBall : 0;
    }
    // Leaf i is packet i: spheres 8i .. 8i + 7 in the order the splits left them.
    packets_ = BigArray<Packet>(packetCount);
    indices_ = BigArray<uint32_t>(size_t(packetCount) * kPacket);
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, packetCount, 1u << 12), [&](const auto& r) {
      for (uint32_t p = r.begin(); p < r.end(); ++p) {
        Packet& pk = packets_[p];
        for (uint32_t i = 0; i < kPacket; ++i) {
          const uint32_t j = p * kPacket + i;
          if (j < n) {
            const Prim& q = prims[j];
            pk.x[i] = q.c[0];
            pk.y[i] = q.c[1];
            pk.z[i] = q.c[2];
            pk.r2[i] = q.c[3] * q.c[3];
            indices_[j] = q.index;
          } else {
            pk.x[i] = pk.y[i] = pk.z[i] = 0.0f;
            pk.r2[i] = -1.0f;
            indices_[j] = 0;
          }
        }
      }
    });
  }

  void query(const Ray& ray, float tMin, float tMax, std::vector<DiscHit>& out) const override;

  // Leaf order: position 8i + j is lane j of leaf i (padding lanes name photon 0).
  std::span<const uint32_t> order() const override { return {indices_.data(), indices_.size()}; }

  size_t bytes() const override {
    return nodes_.size() * sizeof(Node4) + packets_.size() * sizeof(Packet) +
           indices_.size() * sizeof(uint32_t);
  }
  std::string name() const override { return "bvh"; }

 private:
  BigArray<Node4> nodes_;
  BigArray<Packet> packets_;
  BigArray<uint32_t> indices_;
  uint32_t root_ = kLeaf;  // node 0, or leaf 0 when there is a single packet
};

// Hits collect in a local buffer (kHitBuffer of them) by masked stores, named by the
// spheres' positions in leaf order (order()), and go to `out` when it is nearly full.
constexpr int kHitBuffer = 512;

// Writes the lanes of mask m at hits[n], hits[n + 1], ..., the sphere of lane i being
// at position base + i; returns the new count. (n stays in a register: every store's
// slot is a prefix count of the mask.)
inline int addHits(DiscHit* hits, int n, unsigned m, uint32_t base, F4 t, F4 d2, F4 r2) {
#if defined(__SSE2__)
  __m128 a = _mm_castsi128_ps(_mm_add_epi32(_mm_set1_epi32(int(base)), _mm_setr_epi32(0, 1, 2, 3)));
  __m128 b = t.v, c = d2.v, d = r2.v;
  _MM_TRANSPOSE4_PS(a, b, c, d);
  float* h = reinterpret_cast<float*>(hits);
  const int n1 = n + int(m & 1), n2 = n1 + int((m >> 1) & 1), n3 = n2 + int((m >> 2) & 1);
  _mm_storeu_ps(h + 4 * n, a);
  _mm_storeu_ps(h + 4 * n1, b);
  _mm_storeu_ps(h + 4 * n2, c);
  _mm_storeu_ps(h + 4 * n3, d);
  return n3 + int(m >> 3);
#else
  for (int i = 0; i < 4; ++i) {
    hits[n] = {base + uint32_t(i), t.v[i], d2.v[i], r2.v[i]};
    n += int((m >> i) & 1);
  }
  return n;
#endif
}

// The traversal: leaves are tested in batches of about kBatch, prefetched kLeafPrefetch
// ahead; nodes are prefetched kLookahead ahead.
constexpr int kBatch = 64;
constexpr int kLeafPrefetch = 16;
constexpr unsigned kLookahead = 32;

// Four points v (relative to the ray's origin) against the ray's line of direction d:
// their projections t = v . d and, returned, their squared distances |v - t d|^2.
inline F4 lineDistance2(F4 vx, F4 vy, F4 vz, F4 dx, F4 dy, F4 dz, F4& t) {
  t = vx * dx + vy * dy + vz * dz;
  const F4 ex = vx - dx * t, ey = vy - dy * t, ez = vz - dz * t;
  return ex * ex + ey * ey + ez * ez;
}

// What a batch of leaf tests needs of the ray.
struct LeafRay {
  float o[3], d[3], tMin, tMax;
};

// Tests the leaves leaves[0, nl) (references, kLeaf set), kLeafPrefetch ahead, appending
// hits to hits[nh, ...) and moving them to `out` when the buffer is nearly full; returns
// the new count. Four lanes at a time (SSE or the scalar fallback).
int testLeaves(const Packet* packets, const uint32_t* leaves, int nl, const LeafRay& r,
               DiscHit* hits, int nh, std::vector<DiscHit>& out) {
  const F4 ox = splat(r.o[0]), oy = splat(r.o[1]), oz = splat(r.o[2]);
  const F4 dx = splat(r.d[0]), dy = splat(r.d[1]), dz = splat(r.d[2]);
  const F4 tMin4 = splat(r.tMin), tMax4 = splat(r.tMax);
  auto prefetchLeaf = [&](uint32_t ref) {
    const char* a = reinterpret_cast<const char*>(packets + (ref & ~kLeaf));
    for (size_t b = 0; b < sizeof(Packet); b += 64) prefetch(a + b);
  };
  for (int l = 0; l < std::min(nl, kLeafPrefetch); ++l) prefetchLeaf(leaves[l]);
  for (int l = 0; l < nl; ++l) {
    if (l + kLeafPrefetch < nl) prefetchLeaf(leaves[l + kLeafPrefetch]);
    const uint32_t p = leaves[l] & ~kLeaf;
    const Packet& pk = packets[p];
    for (uint32_t g = 0; g < kPacket; g += 4) {
      F4 t;
      const F4 d2 = lineDistance2(load4(pk.x + g) - ox, load4(pk.y + g) - oy, load4(pk.z + g) - oz,
                                  dx, dy, dz, t);
      const F4 r2 = load4(pk.r2 + g);
      nh = addHits(hits, nh, maskHit(t, tMin4, tMax4, d2, r2), p * kPacket + g, t, d2, r2);
    }
    if (nh > kHitBuffer - int(kPacket)) {
      out.insert(out.end(), hits, hits + nh);
      nh = 0;
    }
  }
  return nh;
}

// The stack's bound. While sp < kStackGuard the ring is refilled to kLookahead, else only
// when it is empty, which is a depth-first traversal. Each node processed pushes at
// most four references, so sp < kStackGuard + 4 when it turns depth first; the ring's
// remaining nodes add at most 4 kLookahead, and a depth-first traversal from there at
// most 3 kMaxDepth + 1 while it stays above (it returns below once that subtree is
// done, and the ring refills only below kStackGuard).
constexpr int kStackSize = 1024;
constexpr int kStackGuard = kStackSize - (3 * kMaxDepth + 4 * int(kLookahead) + 16);
static_assert(kStackGuard > 256);

void BvhDiscQuery::query(const Ray& ray, float tMin, float tMax, std::vector<DiscHit>& out) const {
  out.clear();
  if (packets_.size() == 0 || !(tMin < tMax)) return;
  // The segment, widened by a few ulps for the box tests only.
  const float tLo = tMin - std::abs(tMin) * 1e-6f, tHi = tMax + std::abs(tMax) * 1e-6f;
  const Vec3 o = ray.o, d = ray.d;
  // 1 / +0 = +inf, so a zero component (of either sign) selects the lo planes as near.
  const float inv[3] = {1.0f / (d.x == 0 ? 0.0f : d.x), 1.0f / (d.y == 0 ? 0.0f : d.y),
                        1.0f / (d.z == 0 ? 0.0f : d.z)};
  const int nearX = inv[0] < 0, nearY = 2 + (inv[1] < 0), nearZ = 4 + (inv[2] < 0);
  const int farX = nearX ^ 1, farY = nearY ^ 1, farZ = nearZ ^ 1;
  const F4 tLo4 = splat(tLo), tHi4 = splat(tHi);
  const F4 dx = splat(d.x), dy = splat(d.y), dz = splat(d.z);
  const LeafRay lr{{o.x, o.y, o.z}, {d.x, d.y, d.z}, tMin, tMax};
  const Node4* nodes = nodes_.data();
  const Packet* packets = packets_.data();

  DiscHit hits[kHitBuffer];
  int nh = 0;
  uint32_t leaves[kBatch + 4];
  int nl = 0;
  // Nodes pass from the stack through a ring of kLookahead prefetched ones, so that the
  // latency of loading a node is hidden behind the tests of the ones before it.
  uint32_t stack[kStackSize];
  int sp = 0;
  uint32_t ring[kLookahead];
  unsigned head = 0, tail = 0;  // the ring holds [tail, head), modulo kLookahead
  if (root_ & kLeaf) {
    leaves[nl++] = root_;
  } else {
    ring[head++] = root_;
  }
  for (;;) {
    while (head != tail && nl <= kBatch - 4) {
      const uint32_t ref = ring[tail++ % kLookahead];
      const Node4& nd = nodes[ref & kIndex];
      if (ref & kBall) {
        // Sphere j at lo + q_j u: v = q_j u + (lo - o); hits append leaves first + j.
        const F4 u = splat(nd.scale[0]);
        F4 t;
        const F4 d2 =
            lineDistance2(shorts4(nd.ball.c[0]) * u + splat(nd.lo[0] - o.x),
                          shorts4(nd.ball.c[1]) * u + splat(nd.lo[1] - o.y),
                          shorts4(nd.ball.c[2]) * u + splat(nd.lo[2] - o.z), dx, dy, dz, t);
        const unsigned m =
            maskBound(t, shorts4(nd.ball.R) * u, tLo4, tHi4, d2) & ((1u << nd.ball.count) - 1);
        for (uint32_t i = 0; i < 4; ++i) {
          leaves[nl] = kLeaf | (nd.ball.first + i);
          nl += int((m >> i) & 1);
        }
      } else {
        // A plane at lo + q scale is met at t = q (scale / d) + (lo - o) / d. The axis term
        // goes first: a NaN slab (0 * inf, on an axis the ray is parallel to) leaves the
        // accumulator as it is, which never culls a box.
        const F4 ax = splat(nd.scale[0] * inv[0]), bx = splat((nd.lo[0] - o.x) * inv[0]);
        const F4 ay = splat(nd.scale[1] * inv[1]), by = splat((nd.lo[1] - o.y) * inv[1]);
        const F4 az = splat(nd.scale[2] * inv[2]), bz = splat((nd.lo[2] - o.z) * inv[2]);
        F4 tn = max4(bytes4(nd.box.q[nearX]) * ax + bx, tLo4);
        F4 tf = min4(bytes4(nd.box.q[farX]) * ax + bx, tHi4);
        tn = max4(bytes4(nd.box.q[nearY]) * ay + by, tn);
        tf = min4(bytes4(nd.box.q[farY]) * ay + by, tf);
        tn = max4(bytes4(nd.box.q[nearZ]) * az + bz, tn);
        tf = min4(bytes4(nd.box.q[farZ]) * az + bz, tf);
        const unsigned m = maskLe(tn, tf);
        for (int i = 0; i < 4; ++i) {
          const uint32_t c = nd.box.child[i];
          const unsigned hit = (m >> i) & unsigned(c != 0), leaf = c >> 31;
          stack[sp] = c;
          sp += int(hit & ~leaf);
          leaves[nl] = c;
          nl += int(hit & leaf);
        }
      }
      // Near the stack's capacity, the traversal turns depth first (see kStackGuard).
      const unsigned ahead = sp < kStackGuard ? kLookahead : 1;
      while (head - tail < ahead && sp > 0) {
        const uint32_t r = stack[--sp];
        prefetch(nodes + (r & kIndex));
        ring[head++ % kLookahead] = r;
      }
    }
    const bool more = head != tail;
    nh = testLeaves(packets, leaves, nl, lr, hits, nh, out);
    nl = 0;
    if (!more) break;
  }
  out.insert(out.end(), hits, hits + nh);
}

}  // namespace

std::unique_ptr<DiscQuery> makeBvhDiscQuery() { return std::make_unique<BvhDiscQuery>(); }

}  // namespace haze
