// The render loop: passes over the image until the sample count or the time budget is
// reached, each pixel's samples seeded from (seed, pixel, sample index) so the image is
// identical for any thread count.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>

#include "integrators/integrator.h"
#include "io/image_io.h"

namespace haze {

struct RenderOptions {
  int spp = -1;           // samples per pixel; -1: the scene's sampleCount (unless timed)
  double timeLimit = -1;  // seconds; < 0: none
  uint64_t seed = 0;
  const std::atomic<bool>* interrupt = nullptr;  // set by SIGINT: stop after this pass
  bool progress = false;                         // print progress on stderr
};

struct RenderStats {
  int64_t passes = 0;  // passes with samples in the image (the last may be partial)
  int64_t spp = 0;     // samples per pixel in the image
  double seconds = 0;
  uint64_t nonFiniteSamples = 0;
  bool interrupted = false;
};

Image render(const Scene& scene, Integrator& integrator, const RenderOptions& opt,
             RenderStats& stats);

// spp samples per pixel with the given seed (for tests and benchmarks).
inline Image render(const Scene& scene, Integrator& integrator, int spp, uint64_t seed) {
  RenderOptions opt;
  opt.spp = spp;
  opt.seed = seed;
  RenderStats stats;
  return render(scene, integrator, opt, stats);
}

}  // namespace haze
