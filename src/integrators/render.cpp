#include "integrators/render.h"

#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>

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

int samplesPerPass(const Scene& scene, const Integrator& integrator, const RenderOptions& opt) {
  return std::max(1, integrator.samplesPerPass(scene, opt.spp > 0 ? opt.spp : scene.sampleCount,
                                               opt.timeLimit >= 0));
}

int64_t plannedPasses(const Scene& scene, const Integrator& integrator, const RenderOptions& opt) {
  if (opt.passCount >= 0) return opt.passCount;
  const int perPass = samplesPerPass(scene, integrator, opt);
  const int64_t targetSpp = opt.spp > 0 ? opt.spp : (opt.timeLimit >= 0 ? -1 : scene.sampleCount);
  return targetSpp > 0 ? std::max<int64_t>(1, (targetSpp + perPass - 1) / perPass) : -1;
}

Image imageOf(const Scene& scene, const RenderState& state) {
  Image img = imageOf(scene.camera->width(), scene.camera->height(), state);
  if (scene.film.ldr) img.toneMap = scene.film.toneMap;
  return img;
}

Image imageOf(int width, int height, const RenderState& state) {
  Image img;
  img.width = width;
  img.height = height;
  img.pixels.resize(size_t(img.width) * size_t(img.height));
  double inv = state.samples > 0 ? 1.0 / double(state.samples) : 0.0;
  for (size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] =
        Color(float(state.sum.value(3 * i) * inv), float(state.sum.value(3 * i + 1) * inv),
              float(state.sum.value(3 * i + 2) * inv));
  return img;
}

Image render(const Scene& scene, Integrator& integrator, const RenderOptions& opt,
             RenderStats& stats) {
  using Clock = std::chrono::steady_clock;
  const Camera& cam = *scene.camera;
  const int w = cam.width(), h = cam.height();
  bool timed = opt.timeLimit >= 0;
  const int perPass = samplesPerPass(scene, integrator, opt);
  const int64_t targetSpp = opt.passCount >= 0 ? opt.passCount * perPass
                            : opt.spp > 0      ? opt.spp
                                               : (timed ? -1 : scene.sampleCount);
  const int64_t planned = plannedPasses(scene, integrator, opt);
  const int64_t endPass = planned >= 0 ? opt.firstPass + planned : int64_t(1) << 40;
  const int members = opt.group ? opt.group->size() : 1;
  const int me = opt.group ? opt.group->rank() : 0;
  const bool share = members > 1 && opt.sharePhotons;
  if (share) integrator.setPhotonExchange(opt.group->photonExchange());

  RenderState st;
  if (opt.resume) {
    st = *opt.resume;
    if (st.sum.size() != size_t(w) * size_t(h) * 3)
      throw std::logic_error("render: the state to resume is for another film size");
    if (me != 0) {  // member 0 carries the resumed sums; the others add their own passes
      st.sum.clear();
      st.passes = st.samples = 0;
      st.nonFinite = 0;
    }
  } else {
    st.nextPass = opt.firstPass;
    st.sum = FilmSum(size_t(w) * size_t(h) * 3);
  }
  const double before = st.seconds;  // earlier sessions of this render
  const double budget = timed ? opt.timeLimit - before : -1;
  // A round adds into its own buffer, which joins the sums only if the round was not
  // interrupted: the image is always that of whole rounds. With a group, a pass joins
  // only once every member has finished its own: the sums always hold whole steps.
  FilmSum roundSum(st.sum.size());
  FilmSum passSum(members > 1 ? st.sum.size() : 0);
  integrator.setInterrupt(opt.interrupt);
  auto interrupted = [&] { return opt.interrupt && opt.interrupt->load(); };
  std::atomic<uint64_t> nonFinite{st.nonFinite};
  auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  bool tty = opt.progress && isatty(fileno(stderr)) && me == 0;
  // Samples [first, first + count) of every pixel into roundSum; false if interrupted
  // (some tiles were left out).
  auto renderRound = [&](uint64_t first, int count) {
    roundSum.clear();
    std::atomic<bool> skipped{false};
    tbb::parallel_for(tbb::blocked_range2d<int>(0, h, 8, 0, w, 8), [&](const auto& r) {
      if (interrupted()) {
        skipped = true;
        return;
      }
      for (int y = r.rows().begin(); y < r.rows().end(); ++y) {
        if (share && y % members != me) continue;  // another member's row
        for (int x = r.cols().begin(); x < r.cols().end(); ++x) {
          size_t pix = size_t(y) * size_t(w) + size_t(x);
          // Each sample in fixed point: the sums are exact, whatever rounds, passes or
          // ranks the samples are grouped in.
          Int128 acc[3] = {0, 0, 0};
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
            if (!L.isFinite() || !(L.maxValue() <= FilmSum::kMaxAdd) ||
                !(-L.minValue() <= FilmSum::kMaxAdd)) {
              nonFinite.fetch_add(1, std::memory_order_relaxed);
              continue;
            }
            for (int c = 0; c < 3; ++c) acc[c] += FilmSum::toFixed(L[c]);
          }
          for (int c = 0; c < 3; ++c) roundSum.data()[3 * pix + size_t(c)] = acc[c];
        }
      }
    });
    return !skipped;
  };
  bool warned = false;
  stats = RenderStats();
  if (timed)
    integrator.setDeadline(start + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(std::max(0.0, budget))));
  double secondsPerSample = 0;  // in the last round (timed renders size rounds by it)
  double lastCheckpoint = 0;
  double agreedT = 0;  // with a group: the slowest member's time after the last step
  int64_t steps = 0, sessionSamples = 0;
  // Hands the whole render's state to opt.checkpoint when the interval has passed (with a
  // group, every member calls it: the state is reduced onto member 0).
  auto maybeCheckpoint = [&](double t) {
    if (!opt.checkpoint || opt.checkpointEvery < 0 || t - lastCheckpoint < opt.checkpointEvery)
      return;
    st.seconds = before + t;
    st.nonFinite = nonFinite.load();
    if (!opt.group) {
      opt.checkpoint(st);
    } else {
      RenderState whole = opt.group->reduce(st);
      if (me == 0) opt.checkpoint(whole);
    }
    lastCheckpoint = t;
  };
  while (st.nextPass < endPass && !stats.interrupted) {
    if (timed && budget <= 0) break;
    if (steps > 0) {
      if (interrupted() && members == 1) {
        stats.interrupted = true;
        break;
      }
      // Start another pass only if it is expected to end within the budget.
      double t = members > 1 ? agreedT : elapsed(), perStep = t / double(steps);
      if (timed && t + perStep > budget) break;
    }
    // A member's pass: its own, or with shared photons the one all render together.
    const int64_t pass = share ? st.nextPass : st.nextPass + me;
    int round = me == 0 || share ? st.nextSample : 0;
    const int firstRound = round;
    bool timeUp = false, stop = false, passStarted = round > 0;
    if (members > 1) passSum.clear();
    if (pass < endPass) {
      integrator.beginPass(scene, int(std::min<int64_t>(pass, INT32_MAX)), opt.seed);
      stop = interrupted();  // during the pass's photon tracing
    }
    const uint64_t passFirst = uint64_t(pass) * uint64_t(perPass);
    while (pass < endPass && !stop && round < perPass) {
      int count = std::min(kRoundSamples, perPass - round);
      if (timed && members == 1) {
        // The first round takes one sample per pixel to measure the speed; later ones
        // as many as end within the budget at the last round's speed (none if even one
        // does not). The image needs no particular rounds: samples are seeded by index.
        // (A group renders whole passes: its members' sums must be whole steps.)
        const double left = budget - elapsed();
        const double fit = sessionSamples == 0 ? 1.0 : left / std::max(secondsPerSample, 1e-9);
        if (fit < 1) {
          timeUp = true;
          break;
        }
        count = int(std::min<double>(count, fit));
      }
      const double roundStart = elapsed();
      if (!renderRound(passFirst + uint64_t(round), count)) {  // drop the round
        stop = true;
        break;
      }
      secondsPerSample = (elapsed() - roundStart) / count;
      (members > 1 ? passSum : st.sum).add(roundSum);
      if (members == 1) {
        if (!passStarted) ++st.passes;
        st.samples += count;
      }
      passStarted = true;
      sessionSamples += count;
      round += count;
      const double t = elapsed();
      if (members == 1) {
        st.nextSample = round;
        if (round == perPass) ++st.nextPass, st.nextSample = 0;
        maybeCheckpoint(t);
      }
      // Projected from the first two seconds, past the start-up's slow samples.
      if (!warned && targetSpp > 0 && t >= kProjectAfterSeconds) {
        warned = true;
        const double projected = t / double(sessionSamples) * double(targetSpp - st.samples);
        if (projected > kLongRenderSeconds)
          logWarning(
              fmt::format("{} samples per pixel at this speed ({:.3g} s for the first {} "
                          "samples) take about {}; Ctrl-C stops the render and writes the "
                          "samples finished",
                          targetSpp, t, sessionSamples, duration(projected)));
      }
      if (tty) {
        if (targetSpp > 0) {
          const int64_t done = members == 1 ? st.samples : (st.nextPass - opt.firstPass) * perPass;
          double eta = t / double(sessionSamples) * double(targetSpp - done) / double(members);
          std::fprintf(stderr,
                       "\rrendering: pass %lld/%lld, %lld spp (%3.0f%%), %.1fs, ETA %.1fs   ",
                       (long long)(pass + 1), (long long)endPass, (long long)done,
                       100.0 * double(done) / double(targetSpp), before + t, eta);
        } else {
          std::fprintf(stderr, "\rrendering: pass %lld, %.1fs of %.1fs   ", (long long)(pass + 1),
                       before + t, opt.timeLimit);
        }
        std::fflush(stderr);
      }
    }
    ++steps;
    if (members == 1) {
      if (stop) stats.interrupted = true;
      if (timeUp) break;
      continue;
    }
    // A group: the step's passes join the sums only if no member was interrupted.
    double t = elapsed();
    bool anyStopped = stop;
    opt.group->agree(t, anyStopped);
    agreedT = t;
    if (anyStopped) {
      stats.interrupted = true;
      break;
    }
    if (pass < endPass) {
      st.sum.add(passSum);
      if (!share || me == 0) {  // with shared photons, member 0 counts the pass
        if (firstRound == 0) ++st.passes;
        st.samples += perPass - firstRound;
      }
    }
    st.nextPass = std::min(endPass, st.nextPass + (share ? 1 : members));
    st.nextSample = 0;
    maybeCheckpoint(t);
  }
  if (tty) std::fprintf(stderr, "\n");
  double t = elapsed();
  if (opt.group) {
    bool any = stats.interrupted;
    opt.group->agree(t, any);
    stats.interrupted = any;
  }
  st.seconds = before + t;
  st.nonFinite = nonFinite.load();
  RenderState whole = opt.group ? opt.group->reduce(st) : std::move(st);
  if (opt.checkpoint && me == 0) opt.checkpoint(whole);
  stats.passes = whole.passes;
  stats.spp = whole.samples;
  stats.seconds = t;
  stats.nonFiniteSamples = whole.nonFinite;
  return imageOf(scene, whole);
}

}  // namespace haze
