// Photon density estimates (constant kernels), shared by the integrators and tested on
// hand-placed photons.
#pragma once
#include "geometry/accel.h"
#include "photons/disc_query.h"
#include "photons/photon_map.h"
#include "scene/bsdf.h"
#include "scene/medium.h"
#include "scene/phase.h"

namespace haze {

// sigma_s L_i(x, wo) from the k nearest volume photons within sqrt(maxRadius2):
//   sum_p p(wo, w_p) Phi_p / (4/3 pi r^3)
// over the photons strictly inside r, the distance to the k-th nearest (or the maximum
// radius when fewer are found) (DESIGN.md's convention; Jensen & Christensen 1998).
// shrink < 1 (progressive passes) estimates over the ball of radius shrink * r instead,
// counting only the photons inside it. hint2: the squared radius of a nearby point's
// search (the march's last step, scratch.radius2 after the call), which speeds the
// search (PhotonMap::knnNear); kInfinity: none.
Color volumeRadianceEstimate(const PhotonMap& map, const PhaseFunction& phase, const Vec3& x,
                             const Vec3& wo, int k, float maxRadius2, KnnResult& scratch,
                             float shrink = 1.0f, float hint2 = kInfinity);

// Reflected radiance at a surface point toward wo from the k nearest surface photons
// within sqrt(maxRadius2): sum_p f_r(wo, w_p) Phi_p / (pi r^2), f_r the eval / |cos| of
// ctx's lobes, counting only photons that arrived on wo's side of the geometric surface.
Color surfaceRadianceEstimate(const PhotonMap& map, const BSDF& bsdf, const BSDFContext& ctx,
                              const SurfaceHit& hit, const Frame& frame, const Vec3& wo, int k,
                              float maxRadius2, KnnResult& scratch);

// Each photon's radius for the beam estimate: the distance to its k-th nearest photon
// (itself included) or maxRadius when fewer than k lie within it (kInfinity: no bound;
// then 0 for a map of fewer than k photons), times scale. In parallel.
// With group > 1 the map's photons, in kd-tree order, go in runs of `group`, and one
// search at each run's middle photon gives the whole run its radius: the k-th distance is
// 1-Lipschitz in the position, so a photon's radius is off by at most its distance to
// that middle photon (issue 19: the radii in a fraction of the time).
std::vector<float> adaptiveRadii(const PhotonMap& map, int k, float maxRadius, float scale,
                                 int group = 1);

// Bounds each volume photon's radius by mfps mean free paths at the photon (its stored
// extinction; photons without one keep theirs): radii[i] <= mfps / sigma_t,i.
void boundByMeanFreePaths(const PhotonMap& map, float mfps, std::vector<float>& radii);

enum class BeamKernel { Constant, Biweight };

// A volume photon as the beam radiance estimate keeps it, beside its query structure
// whose leaves hold the centre and squared radius (16 bytes): its power, packed, and its
// direction, 8 bytes (issue 19: a volume photon with its radius in 24 bytes).
struct DiscPhoton {
  PackedPower power;
  OctDirection wi;
};
static_assert(sizeof(DiscPhoton) == 8);

// The map's photons packed, in order. Photon i's power is dithered by a hash of (seed,
// i): the packing is deterministic, and unbiased over the photons.
std::vector<DiscPhoton> packDiscPhotons(const PhotonMap& map, uint64_t seed);

// The beam radiance estimate along ray over [0, tMax) in medium (Jarosz, Zwicker &
// Jensen 2008, eq. 24, with DESIGN.md's power convention in which Phi_p holds
// sigma_s / sigma_t already):
//   L_m ~= sum_p Tr(x, x(t_p)) p(w, w_p) Phi_p K2(d_p, r_p)
// over the photons whose disc the segment crosses; query was built from the photons'
// centres and radii (DiscHit::r2), and `photons` are in the query's order
// (inQueryOrder). Kernels normalised over the disc: constant
// 1 / (pi r^2), biweight 3 / (pi r^2) (1 - d^2 / r^2)^2. Tr is the closed form in a
// homogeneous medium, else the medium's (unbiased, stochastic) estimate per photon,
// drawing on rng.
Color beamRadianceEstimate(const std::vector<DiscPhoton>& photons, const DiscQuery& query,
                           const Ray& ray, float tMax, const Medium& medium, BeamKernel kernel,
                           std::vector<DiscHit>& scratch, Rng& rng);

}  // namespace haze
