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
                                      const Frame* frame, const Color& ratios, int depth,
                                      Rng& rng) const {
  // Mitsuba 0.6's shadow rays cross at most the vertices the path has left.
  const Crossings crossings{true,
                            scene.crossingsCount && maxDepth_ >= 0 ? maxDepth_ - depth - 1 : -1};
  DirectSample ds = sampleDirectLight(scene, p, wo, medium, hit, frame, rng, crossings);
  if (ds.value.isBlack()) return ds.value;
  // Channel k (as the hero) would have sampled this path by the light with density
  // ratios_k * lightPdf and by the phase function or BSDF with ratios_k * scatterPdf *
  // passPdf_k (in units of the hero's prefix density). Each technique's density is the
  // mean over the channels (the hero is drawn uniformly), and the two techniques are
  // weighed by the power heuristic; emitted() in Li weighs the other side the same way.
  float light = ratios.average();
  if (ds.delta) return ds.value / light;
  // The shadow ray's crossing densities enter relative to their channel mean: the
  // techniques are weighed as if transmittance were grey (Veach's usual weights), the
  // channels by how likely each was to cross.
  float scatter =
      (ratios * ds.passPdf).average() / ds.passPdf.average() * (ds.scatterPdf / ds.lightPdf);
  return ds.value * (light / (light * light + scatter * scatter));
}

// Spectral MIS over the whole path (pbrt-v4's rescaled path probabilities; Wilkie et al.
// 2014, "Hero wavelength spectral sampling"): one hero channel samples every free flight
// of the path; ru carries each channel's density of the path so far over the hero's, rl
// the light-sampling technique's for the vertex ahead (over the scatter pdf), and a
// contribution is beta over the channels' mean density, the one-sample balance
// heuristic over which channel was the hero. A channel's weight is then bounded by its
// albedos instead of growing with each event.
Color VolPathIntegrator::Li(const Scene& scene, const Ray& cameraRay, Rng& rng,
                            uint64_t sampleIndex) const {
  Color L(0.0f), beta(1.0f), ru(1.0f), rl(0.0f);
  Color segment(1.0f);  // the channels' crossing densities since the last scattering
  // The hero is stratified over the pixel's samples: each run of three takes every
  // channel once, so the channels' shares of the one-sample MIS do not add variance.
  const int hero = int(sampleIndex % 3);
  Ray ray = cameraRay;
  const Medium* medium = scene.camera->medium;
  // Scattering vertices so far (and straight crossings, where they count:
  // Scene::crossingsCount); a path with k of them has depth k + 1.
  int depth = 0;
  const bool crossingsCount = scene.crossingsCount && maxDepth_ >= 0;
  bool specular = true;
  Vec3 prevP = ray.o;
  const float selectPdf = scene.lights.empty() ? 0.0f : 1.0f / float(scene.lights.size());
  // Emission found along the ray, weighted against light sampling from prevP.
  auto emitted = [&](const Color& Le, float lightPdf) {
    float scatter = ru.average();
    float light = specular ? 0.0f : (rl * lightPdf).average() * segment.average();
    return beta * Le * (scatter / (scatter * scatter + light * light));
  };

  constexpr int kMaxVertices = 100000;  // a cap against endless paths, counted if reached
  int guard = 0;
  float skip = 0.0f;  // the path before ray.o that a lift off a surface left out (spawnSkip)
  for (; guard < kMaxVertices; ++guard) {
    SurfaceHit hit;
    bool found = scene.intersect(ray, hit);
    float tMax = found ? hit.t : kInfinity;
    const Ray flight = extendedBack(ray, skip);  // the medium's segment, from the surface
    FlightSample fs;
    if (medium) {
      fs = medium->sampleFlight(flight, tMax + skip, hero, rng);
      if (!(fs.heroPdf > 0)) break;
      beta *= fs.f / fs.heroPdf;
      ru *= fs.pdf / fs.heroPdf;
      rl = rl / fs.heroPdf;
      if (!fs.scattered) segment *= fs.pdf;
      if (beta.isBlack()) break;
    }
    if (fs.scattered) {
      ++depth;
      if (maxDepth_ >= 0 && depth >= maxDepth_) break;
      Vec3 p = flight.at(fs.t);
      Vec3 wo = -ray.d;
      L += beta * sampleDirect(scene, p, wo, medium, nullptr, nullptr, ru, depth, rng);
      PhaseSample ps = medium->phase().sample(wo, rng.next2D());
      if (ps.pdf <= 0) break;
      specular = false;
      rl = ru / ps.pdf;
      segment = Color(1.0f);
      prevP = p;
      ray = {p, ps.wi, kInfinity};
      skip = 0.0f;
    } else {
      if (!found) {
        if (scene.environment && !(hideEmitters_ && depth == 0))
          L +=
              emitted(scene.environment->Le({}, -ray.d),
                      specular ? 0.0f : scene.environment->pdfLi(prevP, ray.d, {}, {}) * selectPdf);
        break;
      }
      if (hit.shape->areaLight && !(hideEmitters_ && depth == 0)) {
        Color Le = hit.shape->areaLight->Le(hit.ng, -ray.d);
        if (!Le.isBlack())
          L += emitted(
              Le, specular ? 0.0f
                           : hit.shape->areaLight->pdfLi(prevP, ray.d, hit.p, hit.ng) * selectPdf);
      }
      const BSDF* bsdf = hit.shape->bsdf;
      // A straight crossing: the medium may change; the path's last scattering vertex
      // stays the one MIS weighs emission against (the shadow rays cross here too).
      auto crossStraight = [&] {
        medium = Scene::mediumAfter(hit, ray.d, medium);
        skip = spawnSkip(hit, ray.d);
        ray = spawnRay(hit, ray.d);
      };
      const bool lastVertex = maxDepth_ >= 0 && depth + 1 >= maxDepth_;
      if (!bsdf) {  // index-matched boundary: cross it without scattering
        if (crossingsCount && ++depth >= maxDepth_) break;
        crossStraight();
        continue;
      }
      Vec3 wo = -ray.d;
      const Frame frame = shadingFrame(hit);
      Vec3 woL = frame.toLocal(wo);
      const BSDFContext ctx = surfaceContext(hit, frame, TransportMode::Radiance);
      // At the last vertex only a crossing that does not count goes on.
      if (lastVertex && (crossingsCount || bsdf->passThrough(woL, ctx).isBlack())) break;
      if (!lastVertex && !bsdf->isDelta())
        L += beta * sampleDirect(scene, hit.p, wo, medium, &hit, &frame, ru, depth + 1, rng);
      BSDFSample bs;
      float uLobe = rng.next1D();
      if (!bsdf->sample(woL, rng.next2D(), uLobe, ctx, bs)) break;
      if (bs.passedThrough) {
        beta *= bs.weight;
        if (beta.isBlack()) break;
        if (crossingsCount) ++depth;
        crossStraight();
        continue;
      }
      if (lastVertex) break;
      ++depth;
      Vec3 wi = frame.toWorld(bs.wi);
      bool reflect = dot(wi, hit.ng) * dot(wo, hit.ng) > 0;
      if (reflect == bs.transmitted) break;  // shading normal disagrees with geometry
      beta *= bs.weight;
      if (beta.isBlack()) break;
      specular = bs.delta;
      if (!bs.delta) {
        rl = ru / bs.pdf;
        segment = Color(1.0f);
      }
      prevP = hit.p;
      medium = Scene::mediumAfter(hit, wi, medium);
      skip = spawnSkip(hit, wi);
      ray = spawnRay(hit, wi);
    }
    if (depth >= rrDepth_) {
      // Roulette on what the path contributes: its throughput over the MIS denominator.
      // Only below 1, and survival by the value itself (as pbrt's): a surviving path is
      // back at 1, so weights cannot compound over the many events of a dense albedo-1
      // medium (a cap like min(value, 0.95) would divide by 0.95 at every one of them).
      float q = survivalProbability((beta / ru.average()).maxValue(), depth);
      if (q < 1.0f) {
        if (rng.next1D() >= q) break;
        beta = beta / q;
      }
    }
  }
  if (guard == kMaxVertices) pathsCut_.fetch_add(1, std::memory_order_relaxed);
  return L;
}

std::vector<std::pair<std::string, double>> VolPathIntegrator::statistics() const {
  return {{"pathsCut", double(pathsCut_.load())}};
}

}  // namespace haze
