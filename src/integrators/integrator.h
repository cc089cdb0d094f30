// The integrator interface the render loop drives, and the factory that builds one
// from the scene file's <integrator> parameters.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/color.h"
#include "core/rng.h"
#include "photons/photon_exchange.h"
#include "scene/scene.h"

namespace haze {

// The sampleIndex of a pixel's sample s: s plus an offset hashed from the seed and the
// pixel, so that strata taken modulo a small count do not line up across pixels.
inline uint64_t pixelSampleIndex(uint64_t seed, uint64_t pixel, uint64_t s) {
  return (mixSeed(seed, pixel, 0x737472617461ULL) >> 32) + s;
}

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Samples per pixel one pass renders; a pass is the unit --time counts in. spp is the
  // samples per pixel asked for (--spp, else the scene's sampleCount); timed: a --time
  // budget ends the render (then without --spp the sampleCount is no target).
  virtual int samplesPerPass(const Scene& scene, int spp, bool timed) const {
    (void)scene, (void)spp, (void)timed;
    return 1;
  }
  // Called before each pass (e.g. to trace the pass's photons); pass counts from 0.
  virtual void beginPass(const Scene& scene, int pass, uint64_t seed) {
    (void)scene, (void)pass, (void)seed;
  }
  // Radiance arriving along the camera ray (one sample). sampleIndex numbers a pixel's
  // samples consecutively from a per-pixel offset (pixelSampleIndex): an integrator may
  // stratify a discrete choice over consecutive samples with it (volpath's hero channel
  // takes sampleIndex mod 3).
  virtual Color Li(const Scene& scene, const Ray& ray, Rng& rng, uint64_t sampleIndex) const = 0;
  virtual std::string name() const = 0;
  // Every parameter with the value in force (defaults included), for `haze info`.
  virtual std::vector<std::pair<std::string, std::string>> parameters() const = 0;
  // Extra figures for the summary (name, value).
  virtual std::vector<std::pair<std::string, double>> statistics() const { return {}; }
  // An upper estimate of the memory, in bytes, that the integrator's per-pass data for
  // this scene will take (photon maps and query structures), for --max-memory.
  virtual uint64_t memoryEstimate(const Scene& scene) const {
    (void)scene;
    return 0;
  }
  // The parameters that would scale the per-pass data by `fraction` (e.g. "-P
  // globalPhotons=1000"), for the message of a refused render; empty if none.
  virtual std::string scaledCounts(const Scene& scene, double fraction) const {
    (void)scene, (void)fraction;
    return {};
  }
  // A flag that SIGINT sets: long work inside a pass (photon tracing) stops early.
  void setInterrupt(const std::atomic<bool>* flag) { interrupt_ = flag; }
  // The end of a --time budget: long work inside a pass stops there, keeping what it
  // finished (none: no budget).
  void setDeadline(std::optional<std::chrono::steady_clock::time_point> t) { deadline_ = t; }
  // Processes that trace each pass's photons together (null: this one alone).
  void setPhotonExchange(PhotonExchange* e) { exchange_ = e; }

 protected:
  const std::atomic<bool>* interrupt_ = nullptr;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  PhotonExchange* exchange_ = nullptr;
};

// Builds the integrator named by props.pluginType(); unknown names or parameters throw
// InputError.
std::unique_ptr<Integrator> makeIntegrator(const Properties& props);
std::vector<std::string> integratorNames();

}  // namespace haze
