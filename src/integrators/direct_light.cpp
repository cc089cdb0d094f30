#include "integrators/direct_light.h"

#include <algorithm>

namespace haze {

DirectSample sampleDirectLight(const Scene& scene, const Vec3& p, const Vec3& wo,
                               const Medium* medium, const SurfaceHit* hit, const Frame* frame,
                               Rng& rng, const Crossings& crossings) {
  DirectSample out;
  if (scene.lights.empty()) return out;
  size_t n = scene.lights.size();
  size_t idx = std::min(size_t(rng.next1D() * float(n)), n - 1);
  const Light& light = *scene.lights[idx];
  float selectPdf = 1.0f / float(n);
  Vec2 u = rng.next2D();
  LightSample ls = light.sampleLi(p, u, rng.next1D());
  if (ls.pdf <= 0 || ls.Li.isBlack()) return out;

  Color f;
  float scatterPdf;
  const Vec3 pL = p + ls.wi * ls.dist;  // the light's point (when it has one)
  Vec3 origin = p, toLight = ls.wi;
  float dist = ls.dist, skip = 0.0f;  // skip: the lift's share of the path (spawnSkip)
  const Medium* shadowMedium = medium;
  if (hit) {
    Vec3 woL = frame->toLocal(wo), wiL = frame->toLocal(ls.wi);
    const BSDFContext ctx = surfaceContext(*hit, *frame, TransportMode::Radiance);
    f = hit->shape->bsdf->eval(woL, wiL, ctx);
    // Reject light that would leak through the geometric surface.
    bool reflect = dot(ls.wi, hit->ng) * dot(wo, hit->ng) > 0;
    if ((reflect && wiL.z * woL.z < 0) || (!reflect && wiL.z * woL.z > 0)) return out;
    scatterPdf = hit->shape->bsdf->pdf(woL, wiL, ctx);
    origin = spawnRay(*hit, ls.wi).o;
    if (dist < kInfinity) {
      // Aimed from the lifted origin at the light's point, not along wi: the parallel ray,
      // shorter by the lift over cos(theta) at grazing angles, would end past the light
      // and be shadowed by it.
      dist = length(pL - origin);
      toLight = (pL - origin) / dist;
      skip = std::max(0.0f, ls.dist - dist);
    } else {
      skip = spawnSkip(*hit, ls.wi);
    }
    shadowMedium = Scene::mediumAfter(*hit, ls.wi, medium);
  } else {
    float ph = medium->phase().eval(wo, ls.wi);
    f = Color(ph);
    scatterPdf = ph;
  }
  if (f.isBlack()) return out;
  // The shadow ray stops short of the light's surface by the float error there; a
  // medium's transmittance still runs to the light (the tail).
  float tail = 0.0f;
  if (dist < kInfinity) {
    tail = dist * 1e-4f + rayEpsilon(pL);
    dist -= tail;
  }
  Color tr = scene.transmittance(origin, toLight, dist, shadowMedium, rng, &out.passPdf, skip, tail,
                                 crossings);
  if (tr.isBlack()) return out;
  out.value = f * tr * ls.Li / (ls.pdf * selectPdf);
  out.lightPdf = ls.pdf * selectPdf;
  out.scatterPdf = scatterPdf;
  out.delta = ls.delta;
  return out;
}

}  // namespace haze
