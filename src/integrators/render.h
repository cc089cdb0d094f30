// The render loop: passes over the image until the sample count or the time budget is
// reached, each pixel's samples seeded from (seed, pixel, sample index) so the image is
// identical for any thread count. Its state (RenderState) is what a checkpoint holds: a
// render resumed from it, a range of passes rendered apart and merged, or passes spread
// over MPI ranks (PassGroup) give the same image as one uninterrupted process.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>

#include "integrators/film_sum.h"
#include "integrators/integrator.h"
#include "io/image_io.h"

namespace haze {

// Where a render stands: the passes [firstPass, nextPass) are in `sum`, and so are the
// first nextSample samples of pass nextPass (whole rounds).
struct RenderState {
  int64_t nextPass = 0;
  int nextSample = 0;
  int64_t passes = 0;   // passes with samples in the image (the last may be partial)
  int64_t samples = 0;  // samples per pixel in the image
  double seconds = 0;   // rendering time so far, over every session of the render
  uint64_t nonFinite = 0;
  FilmSum sum;  // width x height x 3, row-major, top row first
};

// The processes that share one render (MPI ranks); see app/commands/mpi_group.cpp. The
// render loop gives member r the passes nextPass + r, nextPass + size + r, ... (or, with
// RenderOptions::sharePhotons, every member every pass and every size()-th row).
class PassGroup {
 public:
  virtual ~PassGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every member calls it with its own figures and gets the largest seconds and
  // whether any member was interrupted.
  virtual void agree(double& seconds, bool& interrupted) = 0;
  // Every member calls it; member 0 gets the sum of all members' `part` (sums, passes,
  // samples, non-finite counts; nextPass and seconds as member 0's).
  virtual RenderState reduce(const RenderState& part) = 0;
  // The same members as photon tracers of one pass (RenderOptions::sharePhotons).
  virtual PhotonExchange* photonExchange() = 0;
};

struct RenderOptions {
  int spp = -1;           // samples per pixel; -1: the scene's sampleCount (unless timed)
  double timeLimit = -1;  // seconds, over every session of the render; < 0: none
  uint64_t seed = 0;
  const std::atomic<bool>* interrupt = nullptr;  // set by SIGINT: stop after this round
  bool progress = false;                         // print progress on stderr
  // The passes [firstPass, firstPass + passCount) (haze render --passes); passCount < 0:
  // as many as spp or the time budget ask for, from firstPass.
  int64_t firstPass = 0;
  int64_t passCount = -1;
  // Continue from this state (a checkpoint) instead of from firstPass with empty sums.
  const RenderState* resume = nullptr;
  // Called with the whole render's state every checkpointEvery seconds (after the round
  // or, with a group, the passes in flight) and once at the end; with a group, on member
  // 0 only. checkpointEvery < 0: only at the end.
  std::function<void(const RenderState&)> checkpoint;
  double checkpointEvery = -1;
  PassGroup* group = nullptr;  // none: this process renders every pass
  // With a group: the members render each pass together, tracing its photons together
  // (photon_exchange.h) and each taking every size()-th row of pixels, instead of a pass
  // each (for passes of very many photons). The image is the same either way.
  bool sharePhotons = false;
};

struct RenderStats {
  int64_t passes = 0;  // passes with samples in the image (the last may be partial)
  int64_t spp = 0;     // samples per pixel in the image
  double seconds = 0;  // this session's rendering time
  uint64_t nonFiniteSamples = 0;
  bool interrupted = false;
};

// With a group, every member returns the whole image (member 0's is the one to write).
Image render(const Scene& scene, Integrator& integrator, const RenderOptions& opt,
             RenderStats& stats);

// The image a state holds: its sums over its samples per pixel (with the scene's film's
// tone map for 8-bit files).
Image imageOf(int width, int height, const RenderState& state);
Image imageOf(const Scene& scene, const RenderState& state);

// The samples per pixel one pass of a render of these options takes (at least 1).
int samplesPerPass(const Scene& scene, const Integrator& integrator, const RenderOptions& opt);
// The number of passes a render of these options runs (-1: until the time runs out).
int64_t plannedPasses(const Scene& scene, const Integrator& integrator, const RenderOptions& opt);

// spp samples per pixel with the given seed (for tests and benchmarks).
inline Image render(const Scene& scene, Integrator& integrator, int spp, uint64_t seed) {
  RenderOptions opt;
  opt.spp = spp;
  opt.seed = seed;
  RenderStats stats;
  return render(scene, integrator, opt, stats);
}

}  // namespace haze
