// The build of the beam query's BVH (layout in disc_bvh.h): in parallel, and
// deterministic.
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
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "photons/disc_bvh.h"
#include "photons/float4.h"

namespace haze::disc_bvh {
namespace {

using namespace float4;  // NOLINT: the build is written in these operations

constexpr float kInf = std::numeric_limits<float>::infinity();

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

}  // namespace

Tree build(const std::vector<Vec3>& centers, const std::vector<float>& radii) {
  Tree tree;
  if (centers.size() != radii.size())
    throw std::invalid_argument("beam query: as many radii as centres are needed");
  if (centers.size() >= size_t(1) << 31)
    throw std::length_error("beam query: at most 2^31 - 1 photons");
  const uint32_t total = uint32_t(centers.size());
  if (total == 0) return tree;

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
    if (n == 0) return tree;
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
    tree.nodes = BigArray<Node4>(countNodes(packetCount, count));
    Builder builder(prims, tree.nodes, count);
    builder.build(0, {0, n, builder.bounds(0, n)});
    tree.root = packetCount <= 4 ? kBall : 0;
  }
  // Leaf i is packet i: spheres 8i .. 8i + 7 in the order the splits left them.
  tree.packets = BigArray<Packet>(packetCount);
  tree.indices = BigArray<uint32_t>(size_t(packetCount) * kPacket);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, packetCount, 1u << 12), [&](const auto& r) {
    for (uint32_t p = r.begin(); p < r.end(); ++p) {
      Packet& pk = tree.packets[p];
      for (uint32_t i = 0; i < kPacket; ++i) {
        const uint32_t j = p * kPacket + i;
        if (j < n) {
          const Prim& q = prims[j];
          pk.x[i] = q.c[0];
          pk.y[i] = q.c[1];
          pk.z[i] = q.c[2];
          pk.r2[i] = q.c[3] * q.c[3];
          tree.indices[j] = q.index;
        } else {
          pk.x[i] = pk.y[i] = pk.z[i] = 0.0f;
          pk.r2[i] = -1.0f;
          tree.indices[j] = 0;
        }
      }
    }
  });
  return tree;
}

}  // namespace haze::disc_bvh
