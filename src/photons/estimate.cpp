#include "photons/estimate.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace haze {

Color volumeRadianceEstimate(const PhotonMap& map, const PhaseFunction& phase, const Vec3& x,
                             const Vec3& wo, int k, float maxRadius2, KnnResult& scratch,
                             float shrink, float hint2) {
  if (map.empty()) return Color(0.0f);
  map.knnNear(x, k, maxRadius2, hint2, scratch);
  if (scratch.neighbors.empty() || !(scratch.radius2 < kInfinity)) return Color(0.0f);
  const float r2 = scratch.radius2 * shrink * shrink;
  Color sum(0.0f);
  for (const Neighbor& n : scratch.neighbors) {
    if (shrink < 1.0f && !(n.d2 < r2)) continue;
    const Photon& ph = map[n.index];
    sum += ph.power * phase.eval(wo, ph.direction());
  }
  // Constant kernel over the sphere: K3 = 1 / (4/3 pi r^3).
  float r3 = r2 * std::sqrt(r2);
  return sum * (3.0f / (4.0f * kPi * r3));
}

Color surfaceRadianceEstimate(const PhotonMap& map, const BSDF& bsdf, const BSDFContext& ctx,
                              const SurfaceHit& hit, const Frame& frame, const Vec3& wo, int k,
                              float maxRadius2, KnnResult& scratch) {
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
    sum += ph.power * bsdf.eval(woL, wiL, ctx) / std::abs(wiL.z);
  }
  // Constant kernel over the disc: K2 = 1 / (pi r^2) (Jensen 1996).
  return sum / (kPi * scratch.radius2);
}

std::vector<float> adaptiveRadii(const PhotonMap& map, int k, float maxRadius, float scale,
                                 int group) {
  std::vector<float> radii(map.size(), 0.0f);
  const float maxR2 = maxRadius < kInfinity ? maxRadius * maxRadius : kInfinity;
  const size_t g = size_t(std::max(group, 1)), runs = (map.size() + g - 1) / g;
  // Runs [r.begin(), r.end()), each of g photons (the last one shorter) sharing the search
  // at its middle photon.
  auto searchRuns = [&](const tbb::blocked_range<size_t>& r) {
    KnnResult res;
    float last2 = kInfinity;  // the previous search's squared radius
    for (size_t run = r.begin(); run < r.end(); ++run) {
      const size_t lo = run * g, hi = std::min(lo + g, map.size());
      // The map is in kd-tree order, so consecutive photons are near each other and so
      // are their radii: the last one is the search's hint (the same radii; 1.94 times
      // faster on the default scene's volume map, k 120, bench BM_AdaptiveRadii).
      map.knnNear(map[lo + (hi - lo - 1) / 2].p, k, maxR2, last2, res);
      last2 = res.radius2;
      const float radius = std::sqrt(res.radius2);
      std::fill(radii.begin() + ptrdiff_t(lo), radii.begin() + ptrdiff_t(hi),
                radius < kInfinity ? radius * scale : 0.0f);
    }
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, runs, std::max<size_t>(1, 1024 / g)), searchRuns);
  return radii;
}

std::vector<DiscPhoton> packDiscPhotons(const PhotonMap& map, uint64_t seed) {
  std::vector<DiscPhoton> out(map.size());
  tbb::parallel_for(size_t(0), map.size(), [&](size_t i) {
    const float u = float(mixSeed(seed, i) >> 40) * 0x1p-24f;
    out[i] = {PackedPower::encode(map[i].power, u), map[i].wi};
  });
  return out;
}

Color beamRadianceEstimate(const std::vector<DiscPhoton>& photons, const DiscQuery& query,
                           const Ray& ray, float tMax, const Medium& medium, BeamKernel kernel,
                           std::vector<DiscHit>& scratch, Rng& rng) {
  scratch.clear();
  query.query(ray, 0.0f, tMax, scratch);
  if (scratch.empty()) return Color(0.0f);
  const PhaseLookup phase(medium.phase());
  const Vec3 wo = -ray.d;
  // Outside homogeneous media one transmittance estimate advances along the ray
  // through the photons in order of t_p (TransmittanceWalk).
  TransmittanceWalk tr(medium, ray, rng);
  if (!tr.anyOrder())
    std::sort(scratch.begin(), scratch.end(),
              [](const DiscHit& a, const DiscHit& b) { return a.t < b.t; });
  Color sum(0.0f);
  for (const DiscHit& h : scratch) {
    Color t = tr.to(h.t);
    if (t.isBlack() && !tr.anyOrder()) break;  // and so is every later photon
    const DiscPhoton& ph = photons[h.index];
    float w = 1.0f / (kPi * h.r2);
    if (kernel == BeamKernel::Biweight) {
      float u = 1.0f - h.d2 / h.r2;
      w *= 3.0f * u * u;
    }
    const float p = phase.eval(wo, ph.wi.decode());
    sum += t * ph.power.decode() * (p * w);
  }
  return sum;
}

}  // namespace haze
