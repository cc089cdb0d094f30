#include "photons/estimate.h"

#include <cmath>

namespace haze {

Color volumeRadianceEstimate(const PhotonMap& map, const PhaseFunction& phase, const Vec3& x,
                             const Vec3& wo, int k, float maxRadius2, KnnResult& scratch) {
  if (map.empty()) return Color(0.0f);
  map.knn(x, k, maxRadius2, scratch);
  if (scratch.neighbors.empty() || !(scratch.radius2 < kInfinity)) return Color(0.0f);
  Color sum(0.0f);
  for (const Neighbor& n : scratch.neighbors) {
    const Photon& ph = map[n.index];
    sum += ph.power * phase.eval(wo, ph.direction());
  }
  // Constant kernel over the sphere: K3 = 1 / (4/3 pi r^3).
  float r3 = scratch.radius2 * std::sqrt(scratch.radius2);
  return sum * (3.0f / (4.0f * kPi * r3));
}

Color surfaceRadianceEstimate(const PhotonMap& map, const BSDF& bsdf, const SurfaceHit& hit,
                              const Frame& frame, const Vec3& wo, int k, float maxRadius2,
                              KnnResult& scratch) {
  if (map.empty()) return Color(0.0f);
  map.knn(hit.p, k, maxRadius2, scratch);
  if (scratch.neighbors.empty() || !(scratch.radius2 < kInfinity)) return Color(0.0f);
  Vec3 woL = frame.toLocal(wo);
  float woSide = dot(wo, hit.ng);
  Color sum(0.0f);
  for (const Neighbor& n : scratch.neighbors) {
    const Photon& ph = map[n.index];
    Vec3 wi = ph.direction();
    if (dot(wi, hit.ng) * woSide <= 0) continue;
    Vec3 wiL = frame.toLocal(wi);
    if (std::abs(wiL.z) < 1e-4f) continue;
    // eval() includes |cos theta_i|; the flux density already accounts for it.
    sum += ph.power * bsdf.eval(woL, wiL, TransportMode::Radiance) / std::abs(wiL.z);
  }
  // Constant kernel over the disc: K2 = 1 / (pi r^2) (Jensen 1996).
  return sum / (kPi * scratch.radius2);
}

}  // namespace haze
