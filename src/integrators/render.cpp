#include "integrators/render.h"

#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "core/log.h"

namespace haze {

namespace {
// A pass's samples are taken in rounds over the whole image, at most this many samples
// per pixel each: a pass of a million samples per pixel still reports progress, and an
// interrupt keeps the rounds that finished.
constexpr int kRoundSamples = 16;
// A render projected to take longer than this is announced, with its projection.
constexpr double kLongRenderSeconds = 24 * 3600;
constexpr double kProjectAfterSeconds = 2;

std::string duration(double s) {
  if (s < 2 * 3600) return fmt::format("{:.0f} minutes", s / 60);
  if (s < 2 * 86400) return fmt::format("{:.0f} hours", s / 3600);
  if (s < 2 * 365.25 * 86400) return fmt::format("{:.0f} days", s / 86400);
  return fmt::format("{:.3g} years", s / (365.25 * 86400));
}
}  // namespace

Image render(const Scene& scene, Integrator& integrator, const RenderOptions& opt,
             RenderStats& stats) {
  using Clock = std::chrono::steady_clock;
  const Camera& cam = *scene.camera;
  const int w = cam.width(), h = cam.height();
  bool timed = opt.timeLimit >= 0;
  const int askedSpp = opt.spp > 0 ? opt.spp : scene.sampleCount;
  const int perPass = std::max(1, integrator.samplesPerPass(scene, askedSpp));
  const int64_t targetSpp = opt.spp > 0 ? opt.spp : (timed ? -1 : scene.sampleCount);
  const int64_t maxPasses =
      targetSpp > 0 ? std::max<int64_t>(1, (targetSpp + perPass - 1) / perPass) : int64_t(1) << 40;

  std::vector<double> sum(size_t(w) * size_t(h) * 3, 0.0);
  // A round adds into its own buffer, which joins `sum` only if the round was not
  // interrupted: the image is always that of whole rounds.
  std::vector<double> roundSum(sum.size(), 0.0);
  integrator.setInterrupt(opt.interrupt);
  auto interrupted = [&] { return opt.interrupt && opt.interrupt->load(); };
  std::atomic<uint64_t> nonFinite{0};
  auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  bool tty = opt.progress && isatty(fileno(stderr));
  // Samples [first, first + count) of every pixel into roundSum; false if interrupted
  // (some tiles were left out).
  auto renderRound = [&](uint64_t first, int count) {
    std::fill(roundSum.begin(), roundSum.end(), 0.0);
    std::atomic<bool> skipped{false};
    tbb::parallel_for(tbb::blocked_range2d<int>(0, h, 8, 0, w, 8), [&](const auto& r) {
      if (interrupted()) {
        skipped = true;
        return;
      }
      for (int y = r.rows().begin(); y < r.rows().end(); ++y)
        for (int x = r.cols().begin(); x < r.cols().end(); ++x) {
          size_t pix = size_t(y) * size_t(w) + size_t(x);
          double acc[3] = {0, 0, 0};
          for (int s = 0; s < count; ++s) {
            Rng rng(mixSeed(opt.seed, pix, first + uint64_t(s)));
            Vec2 off = scene.film.filter.sampleOffset(rng);
            // The lens sample (thin lens, irradiance meter) after the filter's, so that
            // pinhole images stay as they were.
            CameraRay cr = cam.generateRay(
                cam.sample({float(x) + 0.5f + off.x, float(y) + 0.5f + off.y}, rng));
            Color L = integrator.Li(scene, cr.ray, rng,
                                    pixelSampleIndex(opt.seed, pix, first + uint64_t(s)));
            if (cr.weight != 1.0f) L *= cr.weight;
            if (!L.isFinite()) {
              nonFinite.fetch_add(1, std::memory_order_relaxed);
              continue;
            }
            for (int c = 0; c < 3; ++c) acc[c] += L[c];
          }
          for (int c = 0; c < 3; ++c) roundSum[3 * pix + size_t(c)] = acc[c];
        }
    });
    return !skipped;
  };
  int64_t pass = 0, samples = 0, passesKept = 0;
  bool warned = false;
  stats.interrupted = false;
  if (timed)
    integrator.setDeadline(start + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(opt.timeLimit)));
  double secondsPerSample = 0;  // in the last round (timed renders size rounds by it)
  for (; pass < maxPasses && !stats.interrupted; ++pass) {
    if (pass > 0) {
      if (interrupted()) {
        stats.interrupted = true;
        break;
      }
      // Start another pass only if it is expected to end within the budget.
      double t = elapsed(), perPassTime = t / double(pass);
      if (timed && t + perPassTime > opt.timeLimit) break;
    }
    integrator.beginPass(scene, int(std::min<int64_t>(pass, INT32_MAX)), opt.seed);
    if (interrupted()) {  // during the pass's photon tracing
      stats.interrupted = true;
      break;
    }
    const uint64_t passFirst = uint64_t(pass) * uint64_t(perPass);
    bool passKept = false, timeUp = false;
    for (int round = 0; round < perPass;) {
      int count = std::min(kRoundSamples, perPass - round);
      if (timed) {
        // The first round takes one sample per pixel to measure the speed; later ones
        // as many as end within the budget at the last round's speed (none if even one
        // does not). The image needs no particular rounds: samples are seeded by index.
        const double left = opt.timeLimit - elapsed();
        const double fit = samples == 0 ? 1.0 : left / std::max(secondsPerSample, 1e-9);
        if (fit < 1) {
          timeUp = true;
          break;
        }
        count = int(std::min<double>(count, fit));
      }
      const double roundStart = elapsed();
      if (!renderRound(passFirst + uint64_t(round), count)) {  // drop the round
        stats.interrupted = true;
        break;
      }
      secondsPerSample = (elapsed() - roundStart) / count;
      for (size_t i = 0; i < sum.size(); ++i) sum[i] += roundSum[i];
      if (!passKept) ++passesKept;
      passKept = true;
      samples += count;
      round += count;
      const double t = elapsed();
      // Projected from the first two seconds, past the start-up's slow samples.
      if (!warned && targetSpp > 0 && t >= kProjectAfterSeconds) {
        warned = true;
        const double projected = t / double(samples) * double(targetSpp);
        if (projected > kLongRenderSeconds)
          logWarning(
              fmt::format("{} samples per pixel at this speed ({:.3g} s for the first {} "
                          "samples) take about {}; Ctrl-C stops the render and writes the "
                          "samples finished",
                          targetSpp, t, samples, duration(projected)));
      }
      if (tty) {
        if (targetSpp > 0) {
          double eta = t / double(samples) * double(targetSpp - samples);
          std::fprintf(stderr,
                       "\rrendering: pass %lld/%lld, %lld spp (%3.0f%%), %.1fs, ETA %.1fs   ",
                       (long long)(pass + 1), (long long)maxPasses, (long long)samples,
                       100.0 * double(samples) / double(targetSpp), t, eta);
        } else {
          std::fprintf(stderr, "\rrendering: pass %lld, %.1fs of %.1fs   ", (long long)(pass + 1),
                       t, opt.timeLimit);
        }
        std::fflush(stderr);
      }
    }
    if (timeUp) break;
  }
  if (tty) std::fprintf(stderr, "\n");
  stats.passes = passesKept;
  stats.spp = samples;
  stats.seconds = elapsed();
  stats.nonFiniteSamples = nonFinite.load();

  Image img;
  img.width = w;
  img.height = h;
  img.pixels.resize(size_t(w) * size_t(h));
  if (scene.film.ldr) img.toneMap = scene.film.toneMap;
  double inv = stats.spp > 0 ? 1.0 / double(stats.spp) : 0.0;
  for (size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] =
        Color(float(sum[3 * i] * inv), float(sum[3 * i + 1] * inv), float(sum[3 * i + 2] * inv));
  return img;
}

}  // namespace haze
