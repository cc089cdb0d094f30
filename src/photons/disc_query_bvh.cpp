// The beam query over haze's own BVH (layout in disc_bvh.h, build in disc_bvh_build.cpp):
// four boxes or four spheres tested at a time (SSE, with a scalar fallback of the same
// semantics).
//
// Why the box test needs no widening by the radius: a sphere is reported when its
// projection t lies in [tMin, tMax) and d2 < r^2, so the ray's point at t is inside the
// sphere, which is inside every box above it; the segment [tMin, tMax] itself therefore
// meets those boxes. Boxes and segment are widened by a few ulps against rounding only.
//
// The query is branch-free where it can be: hit children are appended to the node stack
// or to a batch of leaves by masked stores, nodes pass through a ring of prefetched ones
// before they are tested, the leaves of a batch are tested with prefetching, and hits are
// appended to a local buffer by masked stores.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "photons/disc_bvh.h"
#include "photons/disc_query.h"
#include "photons/float4.h"

namespace haze {
namespace {

using namespace float4;    // NOLINT: the query is written in these operations
using namespace disc_bvh;  // NOLINT: and on this layout

// ---- The query structure ----------------------------------------------------------
static_assert(sizeof(DiscHit) == 16 && offsetof(DiscHit, t) == 4 && offsetof(DiscHit, d2) == 8 &&
              offsetof(DiscHit, r2) == 12);

class BvhDiscQuery final : public DiscQuery {
 public:
  void build(const std::vector<Vec3>& centers, const std::vector<float>& radii) override {
    tree_ = {};  // the old tree's memory goes before the new one's is taken
    tree_ = disc_bvh::build(centers, radii);
  }

  void query(const Ray& ray, float tMin, float tMax, std::vector<DiscHit>& out) const override;

  // Leaf order: position 8i + j is lane j of leaf i (padding lanes name photon 0).
  std::span<const uint32_t> order() const override {
    return {tree_.indices.data(), tree_.indices.size()};
  }

  size_t bytes() const override {
    return tree_.nodes.size() * sizeof(Node4) + tree_.packets.size() * sizeof(Packet) +
           tree_.indices.size() * sizeof(uint32_t);
  }
  std::string name() const override { return "bvh"; }

 private:
  Tree tree_;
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
  if (tree_.packets.size() == 0 || !(tMin < tMax)) return;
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
  const Node4* nodes = tree_.nodes.data();
  const Packet* packets = tree_.packets.data();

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
  if (tree_.root & kLeaf) {
    leaves[nl++] = tree_.root;
  } else {
    ring[head++] = tree_.root;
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
