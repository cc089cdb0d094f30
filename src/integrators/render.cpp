#include "integrators/render.h"

#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace haze {

Image render(const Scene& scene, Integrator& integrator, const RenderOptions& opt,
             RenderStats& stats) {
  using Clock = std::chrono::steady_clock;
  const Camera& cam = *scene.camera;
  const int w = cam.width(), h = cam.height();
  bool timed = opt.timeLimit >= 0;
  const int askedSpp = opt.spp > 0 ? opt.spp : scene.sampleCount;
  const int perPass = std::max(1, integrator.samplesPerPass(scene, askedSpp));
  int targetSpp = opt.spp > 0 ? opt.spp : (timed ? -1 : scene.sampleCount);
  int maxPasses = targetSpp > 0 ? std::max(1, (targetSpp + perPass - 1) / perPass) : 1 << 30;

  std::vector<double> sum(size_t(w) * size_t(h) * 3, 0.0);
  // A pass adds into its own buffer, which joins `sum` only if the pass was not
  // interrupted: the image is always that of whole passes.
  std::vector<double> passSum(sum.size(), 0.0);
  integrator.setInterrupt(opt.interrupt);
  auto interrupted = [&] { return opt.interrupt && opt.interrupt->load(); };
  std::atomic<uint64_t> nonFinite{0};
  auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  bool tty = opt.progress && isatty(fileno(stderr));
  int pass = 0;
  for (; pass < maxPasses; ++pass) {
    if (pass > 0) {
      if (interrupted()) {
        stats.interrupted = true;
        break;
      }
      // Start another pass only if it is expected to end within the budget.
      double t = elapsed(), perPassTime = t / pass;
      if (timed && t + perPassTime > opt.timeLimit) break;
    }
    integrator.beginPass(scene, pass, opt.seed);
    if (interrupted()) {  // during the pass's photon tracing
      stats.interrupted = true;
      break;
    }
    const int firstSample = pass * perPass;
    std::fill(passSum.begin(), passSum.end(), 0.0);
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
          for (int s = 0; s < perPass; ++s) {
            Rng rng(mixSeed(opt.seed, pix, uint64_t(firstSample + s)));
            Vec2 off = scene.film.filter.sampleOffset(rng);
            Ray ray = cam.generateRay({float(x) + 0.5f + off.x, float(y) + 0.5f + off.y});
            Color L = integrator.Li(scene, ray, rng);
            if (!L.isFinite()) {
              nonFinite.fetch_add(1, std::memory_order_relaxed);
              continue;
            }
            for (int c = 0; c < 3; ++c) acc[c] += L[c];
          }
          for (int c = 0; c < 3; ++c) passSum[3 * pix + size_t(c)] = acc[c];
        }
    });
    if (skipped) {  // some tiles were left out: drop the pass
      stats.interrupted = true;
      break;
    }
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += passSum[i];
    if (tty) {
      double t = elapsed();
      int done = pass + 1;
      if (targetSpp > 0) {
        double eta = t / done * (maxPasses - done);
        std::fprintf(stderr, "\rrendering: pass %d/%d (%3.0f%%), %.1fs, ETA %.1fs   ", done,
                     maxPasses, 100.0 * done / maxPasses, t, eta);
      } else {
        std::fprintf(stderr, "\rrendering: pass %d, %.1fs of %.1fs   ", done, t, opt.timeLimit);
      }
      std::fflush(stderr);
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  stats.passes = pass;
  stats.spp = pass * perPass;
  stats.seconds = elapsed();
  stats.nonFiniteSamples = nonFinite.load();

  Image img;
  img.width = w;
  img.height = h;
  img.pixels.resize(size_t(w) * size_t(h));
  double inv = stats.spp > 0 ? 1.0 / stats.spp : 0.0;
  for (size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] =
        Color(float(sum[3 * i] * inv), float(sum[3 * i + 1] * inv), float(sum[3 * i + 2] * inv));
  return img;
}

}  // namespace haze
