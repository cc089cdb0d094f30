// Photon density estimates (constant kernels), shared by the integrators and tested on
// hand-placed photons.
#pragma once
#include "geometry/accel.h"
#include "photons/photon_map.h"
#include "scene/bsdf.h"
#include "scene/phase.h"

namespace haze {

// sigma_s L_i(x, wo) from the k nearest volume photons within sqrt(maxRadius2):
//   sum_p p(wo, w_p) Phi_p / (4/3 pi r^3)
// over the photons strictly inside r, the distance to the k-th nearest (or the maximum
// radius when fewer are found) (DESIGN.md's convention; Jensen & Christensen 1998).
Color volumeRadianceEstimate(const PhotonMap& map, const PhaseFunction& phase, const Vec3& x,
                             const Vec3& wo, int k, float maxRadius2, KnnResult& scratch);

// Reflected radiance at a surface point toward wo from the k nearest surface photons
// within sqrt(maxRadius2): sum_p f_r(wo, w_p) Phi_p / (pi r^2), f_r = BSDF eval / |cos|,
// counting only photons that arrived on wo's side of the geometric surface.
Color surfaceRadianceEstimate(const PhotonMap& map, const BSDF& bsdf, const SurfaceHit& hit,
                              const Frame& frame, const Vec3& wo, int k, float maxRadius2,
                              KnnResult& scratch);

}  // namespace haze
