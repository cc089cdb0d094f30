// The photon mapper's volume estimators: siblings behind one interface, each in its own
// file with its paper's equations at the lines that implement them.
//   march  ray-marched k-nearest point queries (Jensen & Christensen 1998), march.cpp
//   beam   the beam radiance estimate (Jarosz, Zwicker & Jensen 2008), bre.cpp
//   beams  photon beams, Beam x Beam 1D (Jarosz et al. 2011), photon_beams.cpp
//   beams2d  the same beams gathered by Beam x Beam 2D, photon_beams.cpp
// Each pass, the photon tracer records what the estimator asks for (volume photons,
// beams, or both), prepare() builds its structures from them, and inscattered() answers
// per camera-ray segment in a medium.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "photons/estimate.h"
#include "photons/photon_tracer.h"
#include "scene/photon_mapper_settings.h"
#include "scene/scene.h"

namespace haze {

// What a pass gives an estimator.
struct VolumePass {
  const Scene& scene;
  const PhotonTracingResult& photons;
  int pass;            // from 0
  float sceneRadius;   // R: the scene's bounding radius (10 mean free paths without shapes)
  float volumeRadius;  // the largest volume lookup radius (volumeLookupRadius R, or kInfinity)
  float step;          // the march's step
};

class VolumeEstimator {
 public:
  virtual ~VolumeEstimator() = default;
  // What the photon tracer must record for it.
  virtual bool wantsPoints() const = 0;
  virtual bool wantsBeams() const = 0;
  // The dimension of its blur: 3 for spheres about points, 2 for discs, 1 for beams. It
  // sets the progressive exponent: r_i = r_1 i^((alpha - 1) / d) (Knaus & Zwicker 2011).
  virtual int blurDimension() const = 0;
  virtual void prepare(const VolumePass& pass) = 0;
  // Whether inscattered() reads the pass's volume photon map after prepare(); if not,
  // the photon mapper frees it.
  virtual bool keepsPhotonMap() const { return wantsPoints(); }
  // Drops the last pass's structures (before the next pass's tracing: the peak memory).
  virtual void release() = 0;
  // The in-scattered radiance along ray over [0, tMax) in medium, as it reaches ray.o:
  //   int_0^tMax Tr(o, x_t) sigma_s(x_t) int p(w, w') L_i(x_t, w') dw' dt,
  // from the pass's photon data alone.
  virtual Color inscattered(const Ray& ray, float tMax, const Medium& medium, Rng& rng) const = 0;
  // Bytes per stored photon (or beam) with the query structure, as built this pass.
  virtual double bytesPerPhoton() const = 0;
  // The memory it will need for `count` stored photons (or photon paths with beams).
  virtual uint64_t memoryEstimate(uint64_t count) const = 0;
  virtual void statistics(std::vector<std::pair<std::string, double>>&) const {}
  // The factor this pass's radii carry from the progressive reduction.
  float radiusScale() const { return scale_; }

 protected:
  // r_i / r_1 for pass i = pass + 1: i^((alpha - 1) / d).
  static float progressiveScale(int pass, float alpha, int d);
  float scale_ = 1;
};

// The registry: volumeEstimate's names and their makers are the same table.
struct VolumeEstimatorEntry {
  const char* name;
  std::unique_ptr<VolumeEstimator> (*make)(const PhotonMapperSettings&);
};
const std::vector<VolumeEstimatorEntry>& volumeEstimators();
// Throws std::invalid_argument on a name the registry lacks.
std::unique_ptr<VolumeEstimator> makeVolumeEstimator(const PhotonMapperSettings& settings);

std::unique_ptr<VolumeEstimator> makeMarchEstimator(const PhotonMapperSettings& settings);
std::unique_ptr<VolumeEstimator> makeBeamRadianceEstimator(const PhotonMapperSettings& settings);
std::unique_ptr<VolumeEstimator> makePhotonBeamsEstimator(const PhotonMapperSettings& settings);
std::unique_ptr<VolumeEstimator> makePhotonBeams2dEstimator(const PhotonMapperSettings& settings);

// The volumeKernel setting as the beam estimates take it (read once, not per query).
BeamKernel beamKernel(const PhotonMapperSettings& settings);

// The Riemann sum of the in-scattering integral along ray over [0, tMax) with steps dt
// and a jittered start, the seed's ray march: dt sum_t Tr(o, x_t) estimate(x_t), with
// the transmittance walked along the ray; unbiased for the integral given the estimates
// at the points. On an unbounded segment it stops once Tr is below 1e-4 in every channel.
template <class F>
Color marchSegment(const Ray& ray, float tMax, const Medium& medium, float dt, Rng& rng,
                   F&& estimate) {
  Color sum(0.0f);
  const bool infinite = !(tMax < kInfinity);
  TransmittanceWalk walk(medium, ray, rng);
  for (float t = rng.next1D() * dt; t < tMax; t += dt) {
    Color tr = walk.to(t);
    if (infinite && tr.maxValue() < 1e-4f) break;  // the rest is negligible
    sum += tr * estimate(ray.at(t));
  }
  return sum * dt;
}

// Single scattering by light sampling along ray over [0, tMax) (volumeDirect="sampled"):
// a Riemann sum with steps dt and a jittered start of Tr(o, x_t) sigma_s(x_t) times one
// light sample's in-scattered radiance at x_t, unbiased for the integral given the
// samples.
Color sampledSingleScattering(const Scene& scene, const Ray& ray, float tMax, const Medium& medium,
                              float dt, Rng& rng);

}  // namespace haze
