#include "integrators/direct_light.h"

namespace haze {

DirectSample sampleDirectLight(const Scene& scene, const Vec3& p, const Vec3& wo,
                               const Medium* medium, const SurfaceHit* hit, const Frame* frame,
                               Rng& rng) {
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
  Vec3 origin = p;
  const Medium* shadowMedium = medium;
  if (hit) {
    Vec3 woL = frame->toLocal(wo), wiL = frame->toLocal(ls.wi);
    const BSDFContext ctx = surfaceContext(*hit, *frame, TransportMode::Radiance);
    f = hit->shape->bsdf->eval(woL, wiL, ctx);
    // Reject light that would leak through the geometric surface.
    bool reflect = dot(ls.wi, hit->ng) * dot(wo, hit->ng) > 0;
    if ((reflect && wiL.z * woL.z < 0) || (!reflect && wiL.z * woL.z > 0)) return out;
    scatterPdf = hit->shape->bsdf->pdf(woL, wiL, ctx);
    Ray r = spawnRay(*hit, ls.wi);
    origin = r.o;
    shadowMedium = Scene::mediumAfter(*hit, ls.wi, medium);
  } else {
    float ph = medium->phase().eval(wo, ls.wi);
    f = Color(ph);
    scatterPdf = ph;
  }
  if (f.isBlack()) return out;
  float dist = ls.dist < kInfinity ? ls.dist * (1.0f - 1e-4f) - rayEpsilon(origin) : kInfinity;
  Color tr = scene.transmittance(origin, ls.wi, dist, shadowMedium, rng, &out.passPdf);
  if (tr.isBlack()) return out;
  out.value = f * tr * ls.Li / (ls.pdf * selectPdf);
  out.lightPdf = ls.pdf * selectPdf;
  out.scatterPdf = scatterPdf;
  out.delta = ls.delta;
  return out;
}

}  // namespace haze
