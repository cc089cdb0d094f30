// The photon-beam query structures: a binned-SAH BVH over pieces of the beams'
// cylinders, and the all-pairs loop it must agree with.
//
// Why a box test suffices: a beam piece [v0, v1) is reported when the closest points
// x(t) on the ray and y(v) on the beam lie less than r apart with v in [v0, v1) and t in
// [tMin, tMax): x(t) is then inside the piece's segment widened by r in every axis, so the
// ray segment meets that box and every box above it. The boxes are widened by a few ulps
// more against rounding, and quantised outwards.
//
// Pieces: a beam of length l is cut at float(j) * L, j = 1, 2, ..., so every v in
// [0, l) falls in exactly one piece, and each piece's test uses the beam's own origin and
// direction: the hits are the all-pairs loop's, bit for bit. The tree is the same for any
// thread count.
//
// Memory (issue 16's budget): a node is 16 bytes (its box in 16 bits an axis), a piece is
// a 4-byte reference (the beam and the piece's number; its ends are computed again in
// the leaf), and a beam adds the 32-byte record its tests read (origin, decoded
// direction, length, piece length). Whole beams: about 47 bytes a beam.
#include "photons/beam_query.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace haze {

bool closestApproach(const Vec3& o1, const Vec3& d1, float tMin, float tMax, const Vec3& o2,
                     const Vec3& d2, float v0, float v1, float r2, BeamHit& h) {
  // Minimising |w + t d1 - v d2|^2, w = o1 - o2, over t and v: the normal equations
  // t - b v = -dot(d1, w) and b t - v = -dot(d2, w), b = dot(d1, d2).
  const Vec3 w = o1 - o2;
  const float b = dot(d1, d2);
  const float s2 = 1.0f - b * b;  // sin^2 theta
  if (!(s2 > 1e-6f)) return false;
  const float dw1 = dot(d1, w), dw2 = dot(d2, w);
  const float inv = 1.0f / s2;
  const float t = (b * dw2 - dw1) * inv;
  if (!(t >= tMin && t < tMax)) return false;
  const float v = (dw2 - b * dw1) * inv;
  if (!(v >= v0 && v < v1)) return false;
  const float u2 = lengthSquared(w + d1 * t - d2 * v);
  if (!(u2 < r2)) return false;
  h.t = t;
  h.v = v;
  h.u2 = u2;
  h.sinTheta = std::sqrt(s2);
  return true;
}

bool cylinderChord(const Vec3& o1, const Vec3& d1, float tMin, float tMax, const Vec3& o2,
                   const Vec3& d2, float v0, float v1, float r2, BeamHit& h) {
  // The ray's point at t lies beside the beam's line at v(t) = dot(w, d2) + t b.
  const Vec3 w = o1 - o2;
  const float b = dot(d1, d2);
  const float s2 = 1.0f - b * b;
  const float dw1 = dot(d1, w), dw2 = dot(d2, w);
  float ta = tMin, tb = tMax;
  if (b > 0) {
    ta = std::max(ta, (v0 - dw2) / b);
    tb = std::min(tb, (v1 - dw2) / b);
  } else if (b < 0) {
    ta = std::max(ta, (v1 - dw2) / b);
    tb = std::min(tb, (v0 - dw2) / b);
  } else if (!(dw2 >= v0 && dw2 < v1)) {
    return false;
  }
  float tc = 0;  // the closest approach (parallel: the middle)
  if (s2 > 1e-6f) {
    tc = (b * dw2 - dw1) / s2;
    const float vc = (dw2 - b * dw1) / s2;
    h.u2 = lengthSquared(w + d1 * tc - d2 * vc);
    if (!(h.u2 < r2)) return false;
    const float half = std::sqrt((r2 - h.u2) / s2);
    ta = std::max(ta, tc - half);
    tb = std::min(tb, tc + half);
    if (!(ta < tb)) return false;
    h.sinTheta = std::sqrt(s2);
  } else {
    if (!(ta < tb)) return false;
    tc = ta + 0.5f * (tb - ta);
    h.u2 = lengthSquared(w + d1 * tc - d2 * (dw2 + tc * b));
    if (!(h.u2 < r2)) return false;
    h.sinTheta = 0;
  }
  h.t = ta + 0.5f * (tb - ta);
  h.v = dw2 + h.t * b;
  h.s0 = ta - tc;
  h.s1 = tb - tc;
  return true;
}

namespace {

// The test of blur 1 or 2.
bool beamTest(int blur, const Vec3& o1, const Vec3& d1, float tMin, float tMax, const Vec3& o2,
              const Vec3& d2, float v0, float v1, float r2, BeamHit& h) {
  return blur == 2 ? cylinderChord(o1, d1, tMin, tMax, o2, d2, v0, v1, r2, h)
                   : closestApproach(o1, d1, tMin, tMax, o2, d2, v0, v1, r2, h);
}

// A beam's pieces: of length L, or longer where the beam would need more than
// kMaxPieces of them (whole beams: one piece); piece j covers [j step, min(l, (j + 1)
// step)). Build and query cut with this one function, so the pieces tile [0, l) the same
// way in both.
constexpr uint32_t kPieceBits = 5, kMaxPieces = 1u << kPieceBits;

inline float pieceStep(float l, float L) {
  return L < kInfinity ? std::max(L, l * (1.0f / (float(kMaxPieces) - 0.5f))) : l;
}
inline void pieceBounds(float l, float step, uint32_t j, float& v0, float& v1) {
  v0 = float(j) * step;
  v1 = std::min(l, float(j + 1) * step);
}

// What a leaf's test reads of a beam, in one 32-byte record: its line, its length and
// its pieces' length.
struct alignas(32) BeamLine {
  Vec3 o;
  float length;
  Vec3 d;
  float step;
};
static_assert(sizeof(BeamLine) == 32);

// The beams' records, their pieces of length pieceLength (kInfinity: whole beams).
std::vector<BeamLine> beamLines(const std::vector<PhotonBeam>& beams, float pieceLength) {
  std::vector<BeamLine> lines(beams.size());
  for (size_t i = 0; i < beams.size(); ++i)
    lines[i] = {beams[i].o, beams[i].length, beams[i].dir(),
                pieceStep(beams[i].length, pieceLength)};
  return lines;
}

class BruteForceBeamQuery final : public BeamQuery {
 public:
  explicit BruteForceBeamQuery(int blur) : blur_(blur) {}
  void build(const std::vector<PhotonBeam>& beams, float radius) override {
    lines_ = beamLines(beams, kInfinity);
    r2_ = radius * radius;
  }
  void query(const Ray& ray, float tMin, float tMax, std::vector<BeamHit>& out) const override {
    out.clear();
    BeamHit h;
    for (size_t i = 0; i < lines_.size(); ++i) {
      const BeamLine& b = lines_[i];
      if (!beamTest(blur_, ray.o, ray.d, tMin, tMax, b.o, b.d, 0.0f, b.length, r2_, h)) continue;
      h.beam = uint32_t(i);
      out.push_back(h);
    }
  }
  size_t bytes() const override { return lines_.size() * sizeof(BeamLine); }
  std::string name() const override { return "all-pairs"; }

 private:
  int blur_;
  std::vector<BeamLine> lines_;
  float r2_ = 0;
};

// 16 bytes: the box quantised to 16 bits an axis within the tree's bounds (rounded
// outwards, and one step more against the rounding of the dequantised planes), and
// either the second child's index (the first follows the node) or a leaf's first piece
// and count.
struct Node {
  uint16_t lo[3], hi[3];
  uint32_t word;  // leaf: count << kIndexBits | first piece; interior: second child
  static constexpr uint32_t kIndexBits = 28;
  uint32_t count() const { return word >> kIndexBits; }
  uint32_t index() const { return word & ((1u << kIndexBits) - 1); }
};
static_assert(sizeof(Node) == 16);

constexpr int kBins = 16;
constexpr uint32_t kLeafMax = 4;

struct Box {
  Vec3 lo{kInfinity}, hi{-kInfinity};
  void grow(const Box& b) {
    lo = vmin(lo, b.lo);
    hi = vmax(hi, b.hi);
  }
  void grow(const Vec3& p) {
    lo = vmin(lo, p);
    hi = vmax(hi, p);
  }
  float area() const {
    Vec3 e = hi - lo;
    return e.x < 0 ? 0.0f : e.x * e.y + e.y * e.z + e.z * e.x;
  }
};

// A piece's reference: the beam's index above the piece's number.
uint32_t pieceRef(uint32_t beam, uint32_t j) { return beam << kPieceBits | j; }

class BvhBeamQuery final : public BeamQuery {
 public:
  BvhBeamQuery(float pieceLength, int blur) : pieceLength_(pieceLength), blur_(blur) {}

  void build(const std::vector<PhotonBeam>& beams, float radius) override {
    lines_ = beamLines(beams, pieceLength_);
    r2_ = radius * radius;
    refs_.clear();
    nodes_.clear();
    if (beams.size() >= (size_t(1) << (32 - kPieceBits)))
      throw std::length_error("too many photon beams for one query structure: " +
                              std::to_string(beams.size()));
    for (size_t i = 0; i < beams.size(); ++i) {
      const float l = beams[i].length;
      if (!(l > 0)) continue;
      const float step = lines_[i].step;
      for (uint32_t j = 0; j < kMaxPieces; ++j) {
        float v0, v1;
        pieceBounds(l, step, j, v0, v1);
        if (!(v0 < l)) break;
        if (v1 > v0) refs_.push_back(pieceRef(uint32_t(i), j));
      }
    }
    if (refs_.empty()) return;
    if (refs_.size() >= (size_t(1) << Node::kIndexBits))
      throw std::length_error("too many photon-beam pieces for one query structure: " +
                              std::to_string(refs_.size()));
    // Each piece's box: its segment widened by the radius and a relative margin.
    boxes_.resize(refs_.size());
    centers_.resize(refs_.size());
    Box all;
    for (size_t k = 0; k < refs_.size(); ++k) {
      const BeamLine& pb = lines_[refs_[k] >> kPieceBits];
      float v0, v1;
      pieceBounds(pb.length, pb.step, refs_[k] & (kMaxPieces - 1), v0, v1);
      Box b;
      b.grow(pb.o + pb.d * v0);
      b.grow(pb.o + pb.d * v1);
      Vec3 scale = vmax(vabs(b.lo), vabs(b.hi));
      Vec3 pad = Vec3(radius) + scale * 1e-5f;
      b.lo = b.lo - pad;
      b.hi = b.hi + pad;
      boxes_[k] = b;
      centers_[k] = b.lo + b.hi;
      all.grow(b);
    }
    origin_ = all.lo;
    for (int a = 0; a < 3; ++a) {
      step_[a] = std::max((all.hi[a] - all.lo[a]) / 65535.0f, 1e-30f);
      invStep_[a] = 1.0f / step_[a];
    }
    order_.resize(refs_.size());
    for (uint32_t k = 0; k < order_.size(); ++k) order_[k] = k;
    nodes_ = buildSubtree(0, uint32_t(refs_.size()));
    std::vector<uint32_t> sorted(refs_.size());
    for (size_t k = 0; k < order_.size(); ++k) sorted[k] = refs_[order_[k]];
    refs_ = std::move(sorted);
    boxes_ = {};
    centers_ = {};
    order_ = {};
  }

  void query(const Ray& ray, float tMin, float tMax, std::vector<BeamHit>& out) const override {
    out.clear();
    if (nodes_.empty()) return;
    const RayBoxes rb{{origin_.x - ray.o.x, origin_.y - ray.o.y, origin_.z - ray.o.z},
                      {step_[0], step_[1], step_[2]},
                      {1.0f / ray.d.x, 1.0f / ray.d.y, 1.0f / ray.d.z}};
    uint32_t stack[64];
    int sp = 0;
    uint32_t n = 0;
    BeamHit h;
    for (;;) {
      const Node& node = nodes_[n];
      if (hitsBox(node, rb, tMin, tMax)) {
        const uint32_t count = node.count();
        if (count == 0) {
          stack[sp++] = node.index();
          ++n;
          continue;
        }
        for (uint32_t k = node.index(); k < node.index() + count; ++k) {
          const uint32_t i = refs_[k] >> kPieceBits;
          const BeamLine& b = lines_[i];
          float v0, v1;
          pieceBounds(b.length, b.step, refs_[k] & (kMaxPieces - 1), v0, v1);
          if (beamTest(blur_, ray.o, ray.d, tMin, tMax, b.o, b.d, v0, v1, r2_, h)) {
            h.beam = i;
            out.push_back(h);
          }
        }
      }
      if (sp == 0) break;
      n = stack[--sp];
    }
  }

  size_t bytes() const override {
    return nodes_.size() * sizeof(Node) + refs_.size() * sizeof(uint32_t) +
           lines_.size() * sizeof(BeamLine);
  }
  std::string name() const override { return "bvh"; }

 private:
  // The ray as the box tests take it: the tree's low corner relative to the ray's
  // origin, the quantisation steps and the inverse direction, an axis each.
  struct RayBoxes {
    float base[3], step[3], inv[3];
  };
  static bool hitsBox(const Node& b, const RayBoxes& r, float tMin, float tMax) {
    float t0 = tMin, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
      float ta = (float(b.lo[a]) * r.step[a] + r.base[a]) * r.inv[a];
      float tb = (float(b.hi[a]) * r.step[a] + r.base[a]) * r.inv[a];
      if (ta > tb) std::swap(ta, tb);
      // (NaN from 0 * inf, a ray in a slab's plane, keeps the interval: conservative.)
      t0 = ta > t0 ? ta : t0;
      t1 = tb < t1 ? tb : t1;
    }
    return t0 <= t1;
  }

  // The node's box in 16 bits an axis, never smaller than b.
  void quantise(const Box& b, Node& node) const {
    for (int a = 0; a < 3; ++a) {
      const float lo = std::floor((b.lo[a] - origin_[a]) * invStep_[a]) - 1.0f;
      const float hi = std::ceil((b.hi[a] - origin_[a]) * invStep_[a]) + 1.0f;
      node.lo[a] = uint16_t(std::clamp(lo, 0.0f, 65535.0f));
      node.hi[a] = uint16_t(std::clamp(hi, 0.0f, 65535.0f));
    }
  }

  // The subtree over order_[begin, end), its root first and its node indices relative
  // to it; binned SAH over the box centres along each axis (Wald 2007). Large ranges
  // build their two halves in parallel, on disjoint parts of order_, and splice them
  // in the same order whatever the threads: the tree depends on the input alone.
  std::vector<Node> buildSubtree(uint32_t begin, uint32_t end) {
    std::vector<Node> out(1);
    Box bounds, cb;
    for (uint32_t k = begin; k < end; ++k) {
      bounds.grow(boxes_[order_[k]]);
      cb.grow(centers_[order_[k]]);
    }
    quantise(bounds, out[0]);
    const uint32_t n = end - begin;
    out[0].word = n << Node::kIndexBits | begin;
    if (n <= kLeafMax) return out;
    const uint32_t mid = split(begin, end, cb);
    std::vector<Node> left, right;
    if (n > 65536)
      tbb::parallel_invoke([&] { left = buildSubtree(begin, mid); },
                           [&] { right = buildSubtree(mid, end); });
    else
      left = buildSubtree(begin, mid), right = buildSubtree(mid, end);
    out[0].word = uint32_t(1 + left.size());
    out.reserve(1 + left.size() + right.size());
    for (Node nd : left) {
      if (nd.count() == 0) nd.word += 1;
      out.push_back(nd);
    }
    for (Node nd : right) {
      if (nd.count() == 0) nd.word += uint32_t(1 + left.size());
      out.push_back(nd);
    }
    return out;
  }

  // Partitions order_[begin, end) at the best binned-SAH plane; returns the split point.
  uint32_t split(uint32_t begin, uint32_t end, const Box& cb) {
    const uint32_t n = end - begin;
    int bestAxis = -1, bestSplit = 0;
    float bestCost = kInfinity;
    for (int a = 0; a < 3; ++a) {
      const float lo = cb.lo[a], ext = cb.hi[a] - cb.lo[a];
      if (!(ext > 0)) continue;
      std::array<Box, kBins> bin;
      std::array<uint32_t, kBins> cnt{};
      const float k = float(kBins) * (1.0f - 1e-5f) / ext;
      for (uint32_t i = begin; i < end; ++i) {
        int b = std::min(kBins - 1, int((centers_[order_[i]][a] - lo) * k));
        bin[b].grow(boxes_[order_[i]]);
        ++cnt[b];
      }
      std::array<float, kBins> rightCost{};
      Box acc;
      uint32_t c = 0;
      for (int b = kBins - 1; b > 0; --b) {
        acc.grow(bin[b]);
        c += cnt[b];
        rightCost[b] = acc.area() * float(c);
      }
      acc = Box();
      c = 0;
      for (int b = 0; b < kBins - 1; ++b) {
        acc.grow(bin[b]);
        c += cnt[b];
        float cost = acc.area() * float(c) + rightCost[b + 1];
        if (c > 0 && c < n && cost < bestCost) bestCost = cost, bestAxis = a, bestSplit = b;
      }
    }
    if (bestAxis < 0) return begin + n / 2;  // all centres coincide: split by count
    const float lo = cb.lo[bestAxis], ext = cb.hi[bestAxis] - cb.lo[bestAxis];
    const float k = float(kBins) * (1.0f - 1e-5f) / ext;
    auto* first = order_.data() + begin;
    auto* m = std::stable_partition(first, order_.data() + end, [&](uint32_t i) {
      return std::min(kBins - 1, int((centers_[i][bestAxis] - lo) * k)) <= bestSplit;
    });
    return begin + uint32_t(m - first);
  }

  float pieceLength_;
  int blur_;
  std::vector<BeamLine> lines_;  // the beams, as the tests read them
  std::vector<uint32_t> refs_;   // the pieces, in leaf order (pieceRef)
  std::vector<Node> nodes_;
  Vec3 origin_;                           // the tree's bounds' low corner,
  float step_[3] = {}, invStep_[3] = {};  // and its quantisation step an axis
  float r2_ = 0;
  // Build scratch.
  std::vector<Box> boxes_;
  std::vector<Vec3> centers_;
  std::vector<uint32_t> order_;
};

}  // namespace

std::unique_ptr<BeamQuery> makeBvhBeamQuery(float pieceLength, int blur) {
  return std::make_unique<BvhBeamQuery>(pieceLength, blur);
}
std::unique_ptr<BeamQuery> makeBruteForceBeamQuery(int blur) {
  return std::make_unique<BruteForceBeamQuery>(blur);
}

}  // namespace haze
