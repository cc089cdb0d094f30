// haze's own BVH for the beam query (makeBvhDiscQuery): a 4-wide bounding-volume
// hierarchy over the photon spheres. This header is its layout, shared by the build
// (disc_bvh_build.cpp) and the query (disc_query_bvh.cpp); nothing outside them uses it.
//
// Layout: nodes of 64 bytes, one cache line (the node's box, its four children's boxes
// in 8-bit quanta of it, and four child references; a node over leaves bounds them by
// spheres instead, see Node4); leaves are packets of eight spheres
// (x[8], y[8], z[8], r2[8], 128 bytes, tested four lanes at a time), the photons' original
// indices in a parallel array (order()). Large arrays ask for transparent huge pages
// (fewer TLB misses in the query, far fewer page faults in the build).
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "photons/big_array.h"

namespace haze::disc_bvh {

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

inline uint32_t packetsOf(uint32_t n) { return (n + kPacket - 1) / kPacket; }

// The structure. Leaf i is packets[i]; position 8i + j of indices (the query's order) is
// lane j of leaf i, the index of its photon in the arrays given to build (padding lanes
// name photon 0).
struct Tree {
  BigArray<Node4> nodes;
  BigArray<Packet> packets;
  BigArray<uint32_t> indices;
  uint32_t root = kLeaf;  // node 0, kBall (ball node 0) over two to four leaves, or leaf 0
};

// The tree over the spheres (centers[i], radii[i]). Photons with a NaN or infinite centre
// or a NaN radius are left out. Throws std::invalid_argument when the sizes differ and
// std::length_error from 2^31 photons on.
Tree build(const std::vector<Vec3>& centers, const std::vector<float>& radii);

}  // namespace haze::disc_bvh
