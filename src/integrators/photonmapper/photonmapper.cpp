#include "integrators/photonmapper/photonmapper.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/log.h"
#include "integrators/direct_light.h"
#include "photons/estimate.h"

namespace haze {

PhotonMapperIntegrator::PhotonMapperIntegrator(const Properties& props)
    : PhotonMapperIntegrator(PhotonMapperSettings::parse(props)) {
  props.checkAllUsed();
}

PhotonMapperIntegrator::PhotonMapperIntegrator(const PhotonMapperSettings& s)
    : settings_(s),
      wanted_{s.globalPhotons, s.causticPhotons, s.volumePhotons},
      sampledDirect_(s.volumeDirect == "sampled") {
  if (auto [name, why] = s.inconsistency(); !why.empty())
    throw std::invalid_argument("photonmapper: " + name + " " + why);
  volume_ = makeVolumeEstimator(s);
  if (!volume_->wantsPoints()) wanted_[kVolumeMap] = 0;
}

std::vector<std::pair<std::string, std::string>> PhotonMapperIntegrator::parameters() const {
  return settings_.echo();
}

std::vector<std::pair<std::string, double>> PhotonMapperIntegrator::statistics() const {
  std::vector<std::pair<std::string, double>> out = {
      {"photonPaths", double(emitted_)},
      {"globalPhotons", double(photons_.maps[kGlobalMap].size())},
      {"causticPhotons", double(photons_.maps[kCausticMap].size())},
      {"volumePhotons", double(volumePhotons_)},
      {"bytesPerPhoton", double(sizeof(Photon))},
      {"kdTreeBytesPerPhoton", 16.0},
      {"photonPathsCut", double(pathsCut_)},
      {"photonTraceSeconds", traceSeconds_},
      {"kdBuildSeconds", buildSeconds_},
      {"stepSize", step_}};
  volume_->statistics(out);
  return out;
}

int PhotonMapperIntegrator::samplesPerPass(const Scene&, int spp, bool timed) const {
  int n = settings_.passSamples > 0 ? settings_.passSamples
          : timed                   ? PhotonMapperSettings::kTimedPassSamples
                                    : spp;
  // The largest divisor of spp up to n: the passes render exactly the samples asked for
  // (and a timed render of a scene of sampleCount 1 keeps 1 a pass).
  n = std::clamp(n, 1, spp);
  while (spp % n != 0) --n;
  return n;
}

uint64_t PhotonMapperIntegrator::memoryEstimate(const Scene& scene) const {
  const uint64_t volume = scene.media.empty() ? 0 : wanted_[kVolumeMap];
  const uint64_t photons = wanted_[kGlobalMap] + wanted_[kCausticMap] + volume;
  // Each photon: 32 bytes in its map (reserved up front), up to 32 more in the batch of
  // paths being merged, and the kd-tree's 16-byte node copy.
  uint64_t bytes = photons * (2 * sizeof(Photon) + 16);
  if (!scene.media.empty())
    bytes += volume_->memoryEstimate(volume_->wantsBeams() ? settings_.beamPhotons : volume);
  return bytes;
}

std::string PhotonMapperIntegrator::scaledCounts(const Scene& scene, double fraction) const {
  static const char* names[kMapKinds] = {"globalPhotons", "causticPhotons", "volumePhotons"};
  std::string out;
  for (int m = 0; m < kMapKinds; ++m) {
    if (wanted_[m] == 0 || (m == kVolumeMap && scene.media.empty())) continue;
    out += fmt::format("{}-P {}={}", out.empty() ? "" : " ", names[m],
                       uint64_t(std::floor(double(wanted_[m]) * fraction)));
  }
  return out;
}

void PhotonMapperIntegrator::beginPass(const Scene& scene, int pass, uint64_t seed) {
  PhotonTracerSettings s;
  s.wanted = wanted_;
  s.maxDepth = settings_.maxDepth;
  s.rrDepth = settings_.rrDepth;
  s.skipDirectVolume = sampledDirect_;
  if (volume_->wantsBeams() && !scene.media.empty()) s.beamPaths = settings_.beamPhotons;
  s.seed = mixSeed(seed, uint64_t(pass), 0x7061737350ULL);
  if (scene.media.empty()) s.wanted[kVolumeMap] = 0;
  s.interrupt = interrupt_;
  s.exchange = exchange_;
  if (deadline_ && pass == 0) {
    // Later passes start only when they are expected to fit. The first one's tracing may
    // take a third of the time left: the maps' build and the volume estimator's radii and
    // structure (together about as long as the tracing of their photons with the beam
    // estimate, measured; half as long with the march) and one sample per pixel still
    // have to fit.
    const auto now = std::chrono::steady_clock::now();
    s.deadline = now + (*deadline_ - now) / 3;
  }
  // The last pass's photons and beams go first: they would double the peak memory.
  photons_ = PhotonTracingResult();
  volume_->release();
  photons_ = tracePhotons(scene, s);
  pathsCut_ += photons_.guardHits;
  if (photons_.interrupted) return;  // the render loop drops this pass
  emitted_ += photons_.emittedPaths;
  traceSeconds_ += photons_.traceSeconds;
  buildSeconds_ += photons_.buildSeconds;
  if (photons_.cut && pass == 0)
    logWarning(fmt::format(
        "photonmapper: --time ran out while tracing the first pass's photons; it renders with "
        "the {} photon paths traced (maps: {} global, {} caustic, {} volume photons)",
        photons_.emittedPaths, photons_.maps[kGlobalMap].size(), photons_.maps[kCausticMap].size(),
        photons_.maps[kVolumeMap].size()));
  if (pass == 0 && !photons_.cut) {
    for (int m = 0; m < kMapKinds; ++m) {
      if (s.wanted[m] == 0 || photons_.full[m]) continue;
      if (photons_.maps[m].empty())
        logWarning(
            fmt::format("photonmapper: no photon reached the {} map in {} photon paths; it "
                        "stays empty",
                        mapName(m), photons_.emittedPaths));
      else
        logWarning(fmt::format(
            "photonmapper: the {} map holds {} of the {} photons asked for: it fills too slowly "
            "to reach its count within the cap; it took the photons of the first {} photon "
            "paths, by which its power is divided",
            mapName(m), photons_.maps[m].size(), s.wanted[m], photons_.paths[m]));
    }
  }

  float mfp = kInfinity;  // the smallest mean free path among the media
  for (const auto& m : scene.media) {
    float st = m->maxSigmaT();
    if (st > 0) mfp = std::min(mfp, 1.0f / st);
  }
  // The scene's bounding radius; a scene of media alone (no shapes) takes ten mean free
  // paths as its scale.
  float R = scene.bounds.boundingRadius();
  if (!(R > 0)) R = mfp < kInfinity ? 10.0f * mfp : 1.0f;
  globalRadius_ = settings_.globalLookupRadius * R;
  causticRadius_ = settings_.causticLookupRadius * R;
  const float volumeRadius =
      settings_.volumeLookupRadius > 0 ? settings_.volumeLookupRadius * R : kInfinity;
  if (settings_.stepSize > 0) {
    step_ = settings_.stepSize;
  } else {
    // Automatic step: about one kernel radius (the median distance to the k-th nearest
    // volume photon, at 256 photons spread over the map), so consecutive queries share
    // few photons, but at most half the smallest mean free path; kept within
    // [R / 1000, R / 10] of the scene's bounding radius R.
    float step = 0.5f * mfp;
    const PhotonMap& vm = photons_.maps[kVolumeMap];
    if (vm.size() > size_t(settings_.volumeK())) {
      std::vector<float> radii;
      KnnResult res;
      for (size_t i = 0; i < 256; ++i) {
        vm.knn(vm[i * vm.size() / 256].p, settings_.volumeK(), volumeRadius * volumeRadius, res);
        radii.push_back(std::sqrt(res.radius2));
      }
      std::nth_element(radii.begin(), radii.begin() + 128, radii.end());
      step = std::min(step, radii[128]);
    }
    step_ = std::clamp(step, R * 1e-3f, R * 0.1f);
  }
  volume_->prepare({scene, photons_, pass, R, volumeRadius, step_});
  volumePhotons_ = photons_.maps[kVolumeMap].size();
  if (!volume_->keepsPhotonMap()) photons_.maps[kVolumeMap] = PhotonMap();
}

Color PhotonMapperIntegrator::directSurface(const Scene& scene, const SurfaceHit& hit,
                                            const Frame& frame, const Vec3& wo,
                                            const Medium* medium, Rng& rng) const {
  if (settings_.directSamples == 0) return Color(0.0f);
  Color sum(0.0f);
  for (int i = 0; i < settings_.directSamples; ++i)
    sum += sampleDirectLight(scene, hit.p, wo, medium, &hit, &frame, rng).value;
  return sum / float(settings_.directSamples);
}

Color PhotonMapperIntegrator::Li(const Scene& scene, const Ray& cameraRay, Rng& rng,
                                 uint64_t) const {
  return trace(scene, cameraRay, scene.camera->medium, 0, true, rng);
}

Color PhotonMapperIntegrator::trace(const Scene& scene, const Ray& startRay, const Medium* medium,
                                    int depth, bool countEmission, Rng& rng, float skip) const {
  // depth: glossy and specular bounces so far (but straight crossings in Mitsuba 2/3
  // files); crossed: the null boundaries crossed, in 0.x files (Scene::crossingsCount).
  // countEmission: false right after a glossy bounce, whose vertex sampled the lights
  // directly.
  Color L(0.0f), beta(1.0f);
  int crossed = 0;
  Ray ray = startRay;
  for (int guard = 0; guard < 10000; ++guard) {
    SurfaceHit hit;
    bool found = scene.intersect(ray, hit);
    float tMax = found ? hit.t : kInfinity;
    if (medium) {
      const Ray flight = extendedBack(ray, skip);  // the medium's segment, from the surface
      L += beta * volume_->inscattered(flight, tMax + skip, *medium, rng);
      if (sampledDirect_)
        L += beta * sampledSingleScattering(scene, flight, tMax + skip, *medium, step_, rng);
      beta *= medium->transmittance(flight, tMax + skip, rng);
      if (beta.isBlack()) break;
    }
    const bool emission = countEmission && !(settings_.hideEmitters && depth == 0);
    if (!found) {
      if (scene.environment && emission) L += beta * scene.environment->Le({}, -ray.d);
      break;
    }
    if (hit.shape->areaLight && emission) L += beta * hit.shape->areaLight->Le(hit.ng, -ray.d);
    const BSDF* bsdf = hit.shape->bsdf;
    if (!bsdf) {  // index-matched boundary
      crossed += scene.crossingsCount;
      medium = Scene::mediumAfter(hit, ray.d, medium);
      skip = spawnSkip(hit, ray.d);
      ray = spawnRay(hit, ray.d);
      continue;
    }
    Vec3 wo = -ray.d;
    const Frame frame = shadingFrame(hit);
    // Direct light by sampling, through every non-delta lobe.
    if (!bsdf->isDelta()) L += beta * directSurface(scene, hit, frame, wo, medium, rng);
    if (bsdf->hasDiffuse()) {
      // The diffuse lobe ends the path: caustics and the rest of the indirect light from
      // the photon maps, read directly through it (no final gather).
      const BSDFContext diffuse = surfaceContext(hit, frame, TransportMode::Radiance, kDiffuseLobe);
      thread_local KnnResult scratch;
      Color Ls =
          surfaceRadianceEstimate(photons_.maps[kCausticMap], *bsdf, diffuse, hit, frame, wo,
                                  settings_.lookupSize, causticRadius_ * causticRadius_, scratch);
      Ls += surfaceRadianceEstimate(photons_.maps[kGlobalMap], *bsdf, diffuse, hit, frame, wo,
                                    settings_.lookupSize, globalRadius_ * globalRadius_, scratch);
      L += beta * Ls;
    }
    // Glossy and delta lobes continue the path, sampled alone; at the last vertex only a
    // straight crossing that does not count.
    if (!bsdf->hasSpecular()) break;
    const BSDFContext ctx =
        surfaceContext(hit, frame, TransportMode::Radiance, kGlossyLobe | kDeltaLobe);
    const Vec3 woL = frame.toLocal(wo);
    const bool last = settings_.maxDepth >= 0 && depth + crossed + 2 > settings_.maxDepth;
    if (last && (scene.crossingsCount || bsdf->passThrough(woL, ctx).isBlack())) break;
    if (depth == 0 && settings_.glossySamples > 1 && (bsdf->lobes() & kGlossyLobe)) {
      // The first glossy surface a camera ray meets is integrated with glossySamples
      // directions (Mitsuba's glossySamples); each goes on as a path of its own.
      Color sum(0.0f);
      for (int i = 0; i < settings_.glossySamples; ++i) {
        BSDFSample bs;
        float uLobe = rng.next1D();
        if (!bsdf->sample(woL, rng.next2D(), uLobe, ctx, bs)) continue;
        Vec3 wi = frame.toWorld(bs.wi);
        if ((dot(wi, hit.ng) * dot(wo, hit.ng) > 0) == bs.transmitted) continue;
        if (last && !bs.passedThrough) continue;
        // At least 1, so that the path it goes on as integrates no glossy surface with
        // glossySamples again (a straight crossing of a 2/3 file, a masked leaf's
        // transparency, counts here: behind layers of masked glossy leaves the paths would
        // multiply by glossySamples at each).
        const int next = std::max(1, crossed + (scene.crossingsCount || !bs.passedThrough));
        sum += bs.weight * trace(scene, spawnRay(hit, wi), Scene::mediumAfter(hit, wi, medium),
                                 next, bs.delta, rng, spawnSkip(hit, wi));
      }
      L += beta * sum / float(settings_.glossySamples);
      break;
    }
    BSDFSample bs;
    float uLobe = rng.next1D();
    if (!bsdf->sample(woL, rng.next2D(), uLobe, ctx, bs)) break;
    Vec3 wi = frame.toWorld(bs.wi);
    bool reflect = dot(wi, hit.ng) * dot(wo, hit.ng) > 0;
    if (reflect == bs.transmitted) break;
    if (last && !bs.passedThrough) break;
    beta *= bs.weight;
    if (beta.isBlack()) break;
    if (scene.crossingsCount || !bs.passedThrough) ++depth;
    countEmission = bs.delta;
    medium = Scene::mediumAfter(hit, wi, medium);
    skip = spawnSkip(hit, wi);
    ray = spawnRay(hit, wi);
    if (depth >= settings_.rrDepth && !survivesRoulette(beta, depth, rng)) break;
  }
  return L;
}

}  // namespace haze
