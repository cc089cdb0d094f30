#include "integrators/volpath.h"

#include <fmt/format.h>

#include "core/log.h"
#include "core/sampling.h"
#include "integrators/direct_light.h"

namespace haze {

VolPathIntegrator::VolPathIntegrator(const Properties& props) {
  maxDepth_ = props.getIntInRange("maxDepth", -1, -1, 1 << 20);
  rrDepth_ = props.getIntInRange("rrDepth", 5, 1, 1 << 20);
  hideEmitters_ = props.getBool("hideEmitters", false);
  props.checkAllUsed();
}

void VolPathIntegrator::beginPass(const Scene& scene, int pass, uint64_t) {
  if (pass != 0) return;
  for (const auto& light : scene.lights)
    if (!light->sampledDirectly())
      logWarning(
          fmt::format("volpath cannot reach the light '{}' ({}): it adds nothing to the "
                      "image; the photon mapper renders it",
                      light->id.empty() ? "unnamed" : light->id, light->describe()));
}

std::vector<std::pair<std::string, std::string>> VolPathIntegrator::parameters() const {
  return {{"maxDepth", fmt::format("{}", maxDepth_)},
          {"rrDepth", fmt::format("{}", rrDepth_)},
          {"hideEmitters", hideEmitters_ ? "true" : "false"}};
}

Color VolPathIntegrator::sampleDirect(const Scene& scene, const Vec3& p, const Vec3& wo,
                                      const Medium* medium, const SurfaceHit* hit,
                                      const Frame* frame, Rng& rng) const {
  DirectSample ds = sampleDirectLight(scene, p, wo, medium, hit, frame, rng);
  if (ds.value.isBlack()) return ds.value;
  return ds.value * (ds.delta ? 1.0f : powerHeuristic(ds.lightPdf, ds.scatterPdf));
}

Color VolPathIntegrator::Li(const Scene& scene, const Ray& cameraRay, Rng& rng) const {
  Color L(0.0f), beta(1.0f);
  Ray ray = cameraRay;
  const Medium* medium = scene.camera->medium;
  int depth = 0;  // scattering vertices so far; a path with k of them has depth k + 1
  bool specular = true;
  float prevPdf = 0;
  Vec3 prevP = ray.o;
  const float selectPdf = scene.lights.empty() ? 0.0f : 1.0f / float(scene.lights.size());

  constexpr int kMaxVertices = 100000;  // a cap against endless paths, counted if reached
  int guard = 0;
  for (; guard < kMaxVertices; ++guard) {
    SurfaceHit hit;
    bool found = scene.intersect(ray, hit);
    float tMax = found ? hit.t : kInfinity;
    MediumSample ms;
    if (medium) {
      ms = medium->sampleDistance(ray, tMax, rng);
      beta *= ms.weight;
      if (beta.isBlack()) break;
    }
    if (ms.scattered) {
      ++depth;
      if (maxDepth_ >= 0 && depth >= maxDepth_) break;
      Vec3 p = ray.at(ms.t);
      Vec3 wo = -ray.d;
      L += beta * sampleDirect(scene, p, wo, medium, nullptr, nullptr, rng);
      PhaseSample ps = medium->phase().sample(wo, rng.next2D());
      if (ps.pdf <= 0) break;
      specular = false;
      prevPdf = ps.pdf;
      prevP = p;
      ray = {p, ps.wi, kInfinity};
    } else {
      if (!found) {
        if (scene.environment && !(hideEmitters_ && depth == 0)) {
          Color Le = scene.environment->Le({}, -ray.d);
          float w = specular
                        ? 1.0f
                        : powerHeuristic(
                              prevPdf, scene.environment->pdfLi(prevP, ray.d, {}, {}) * selectPdf);
          L += beta * Le * w;
        }
        break;
      }
      if (hit.shape->areaLight && !(hideEmitters_ && depth == 0)) {
        Color Le = hit.shape->areaLight->Le(hit.ng, -ray.d);
        if (!Le.isBlack()) {
          float w = specular
                        ? 1.0f
                        : powerHeuristic(
                              prevPdf,
                              hit.shape->areaLight->pdfLi(prevP, ray.d, hit.p, hit.ng) * selectPdf);
          L += beta * Le * w;
        }
      }
      const BSDF* bsdf = hit.shape->bsdf;
      if (!bsdf) {  // index-matched boundary: cross it without scattering
        medium = Scene::mediumAfter(hit, ray.d, medium);
        ray = spawnRay(hit, ray.d);
        continue;
      }
      ++depth;
      if (maxDepth_ >= 0 && depth >= maxDepth_) break;
      Vec3 wo = -ray.d;
      Frame frame(hit.ns);
      if (!bsdf->isDelta()) L += beta * sampleDirect(scene, hit.p, wo, medium, &hit, &frame, rng);
      Vec3 woL = frame.toLocal(wo);
      BSDFSample bs;
      float uLobe = rng.next1D();
      if (!bsdf->sample(woL, rng.next2D(), uLobe, {TransportMode::Radiance, kAllLobes, hit.uv}, bs))
        break;
      Vec3 wi = frame.toWorld(bs.wi);
      bool reflect = dot(wi, hit.ng) * dot(wo, hit.ng) > 0;
      if (reflect == bs.transmitted) break;  // shading normal disagrees with geometry
      beta *= bs.weight;
      if (beta.isBlack()) break;
      specular = bs.delta;
      prevPdf = bs.pdf;
      prevP = hit.p;
      medium = Scene::mediumAfter(hit, wi, medium);
      ray = spawnRay(hit, wi);
    }
    if (depth >= rrDepth_ && !survivesRoulette(beta, rng)) break;
  }
  if (guard == kMaxVertices) pathsCut_.fetch_add(1, std::memory_order_relaxed);
  return L;
}

std::vector<std::pair<std::string, double>> VolPathIntegrator::statistics() const {
  return {{"pathsCut", double(pathsCut_.load())}};
}

}  // namespace haze
