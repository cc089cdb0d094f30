// The photon-beam query (Jarosz et al. 2011): every photon beam a camera ray segment
// passes within the beams' radius of, with where the two come closest.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.h"
#include "photons/photon_beam.h"

namespace haze {

struct BeamHit {
  uint32_t beam;   // the beam's index in the array the structure was built from
  float t;         // the camera ray's parameter at the closest approach (2D: see below)
  float v;         // the distance along the beam there
  float u2;        // the squared distance between the two lines there
  float sinTheta;  // the sine of the angle between the ray and the beam
  // 2D (cylinderChord): the ray's part within r of the beam, [t_c + s0, t_c + s1) from
  // the closest approach t_c, where the squared distance to the beam's line is
  // u2 + s^2 sin^2(theta); t is its middle.
  float s0 = 0, s1 = 0;
};

// The closest approach of the ray's line o1 + t d1 and the beam's line o2 + v d2 (unit
// directions): true, with h filled (but h.beam), when t lies in [tMin, tMax), v in
// [v0, v1) and u2 < r2. Lines within 1e-3 rad of parallel are left out: the 1D estimate
// divides by sin(theta) there. Every query structure decides with this one function,
// so they agree with an all-pairs loop exactly.
bool closestApproach(const Vec3& o1, const Vec3& d1, float tMin, float tMax, const Vec3& o2,
                     const Vec3& d2, float v0, float v1, float r2, BeamHit& h);

// The part of the ray's segment [tMin, tMax) within sqrt(r2) of the beam's segment
// [v0, v1) (the cylinder about it, without caps): true, with h filled (but h.beam), when
// it is not empty: h.t is its middle, h.v the point of the beam beside it, h.s0 and h.s1
// its ends from the lines' closest approach, h.u2 and h.sinTheta theirs. Lines within
// 1e-3 rad of parallel count as parallel: sinTheta 0, u2 the squared distance at h.t,
// s0 and s1 from h.t. Beam x Beam 2D's query: no pair is left out, parallel ones
// included.
bool cylinderChord(const Vec3& o1, const Vec3& d1, float tMin, float tMax, const Vec3& o2,
                   const Vec3& d2, float v0, float v1, float r2, BeamHit& h);

// A set of beams of one radius queried by ray segments; query() returns every beam
// closestApproach accepts over [0, length), in no particular order, in `out` (cleared
// first); ray.d must be unit length.
class BeamQuery {
 public:
  virtual ~BeamQuery() = default;
  virtual void build(const std::vector<PhotonBeam>& beams, float radius) = 0;
  virtual void query(const Ray& ray, float tMin, float tMax, std::vector<BeamHit>& out) const = 0;
  virtual size_t bytes() const = 0;  // memory of the structure beside the beams
  virtual std::string name() const = 0;
};

// haze's own binned-SAH BVH over the beams' cylinders, each beam cut into pieces of at
// most pieceLength (kInfinity: whole beams) so that long diagonal beams do not make
// large boxes. blur 1: hits by closestApproach (a beam's closest approach, per piece
// holding it); 2: by cylinderChord (each piece's part of the chord).
std::unique_ptr<BeamQuery> makeBvhBeamQuery(float pieceLength = kInfinity, int blur = 1);
// Every beam tested (tests, and the benchmark's baseline).
std::unique_ptr<BeamQuery> makeBruteForceBeamQuery(int blur = 1);

}  // namespace haze
