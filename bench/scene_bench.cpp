// Micro-benchmarks on the default scene: Embree closest-hit rays per second (one thread
// and two) and volpath camera samples per second (one thread).
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "core/sampling.h"
#include "integrators/volpath.h"
#include "io/scene_loader.h"

namespace haze {
namespace {

const Scene& defaultScene() {
  static std::unique_ptr<Scene> s = loadScene(HAZE_SOURCE_DIR "/scenes/smoky-cornell.xml");
  return *s;
}

// Random rays from points inside the box in uniform directions.
void BM_EmbreeClosestHit(benchmark::State& state) {
  const Scene& s = defaultScene();
  Rng rng(1 + uint64_t(state.thread_index()));
  Vec3 lo = s.bounds.lo, ext = s.bounds.hi - s.bounds.lo;
  uint64_t hits = 0;
  for (auto _ : state) {
    Vec2 a = rng.next2D();
    Vec3 o = lo + ext * Vec3(0.1f + 0.8f * a.x, 0.1f + 0.8f * a.y, 0.1f + 0.8f * rng.next1D());
    Ray r{o, sampleUniformSphere(rng.next2D()), kInfinity};
    SurfaceHit hit;
    hits += s.intersect(r, hit);
    benchmark::DoNotOptimize(hit.t);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hit_fraction"] = double(hits) / double(state.iterations());
}
// One thread, and 2 (the rate summed over both): the raw rate photon tracing compares with.
BENCHMARK(BM_EmbreeClosestHit)->Threads(1)->Threads(2)->UseRealTime();

void BM_VolpathCameraSample(benchmark::State& state) {
  const Scene& s = defaultScene();
  VolPathIntegrator integ(s.integrator);
  const Camera& cam = *s.camera;
  uint64_t i = 0;
  for (auto _ : state) {
    Rng rng(mixSeed(2, i++));
    Vec2 p{rng.next1D() * float(cam.width()), rng.next1D() * float(cam.height())};
    Color L = integ.Li(s, cam.generateRay(p), rng, i);
    benchmark::DoNotOptimize(L);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VolpathCameraSample);

}  // namespace
}  // namespace haze

BENCHMARK_MAIN();
