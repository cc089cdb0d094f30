// Micro-benchmarks of the photon layer: photon tracing on the default scene (all
// threads, so wall-clock rates), a pass's photon work part by part on 1 and 2 threads,
// kd-tree build (all threads) and k-nearest queries (single thread) on photons uniform
// in the unit cube.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <chrono>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "io/scene_loader.h"
#include "photons/disc_query.h"
#include "photons/estimate.h"
#include "photons/photon_map.h"
#include "photons/photon_tracer.h"
#include "scene/photon_mapper_settings.h"

namespace haze {
namespace {

const Scene& smokyCornell() {
  static std::unique_ptr<Scene> s = loadScene(HAZE_SOURCE_DIR "/scenes/smoky-cornell.xml");
  return *s;
}

// 250k global and 250k volume photons on the default scene, traced and built, on
// state.range(0) threads; rays/s counts the closest-hit rays of the tracing alone
// (against bench/scene_bench.cpp's BM_EmbreeClosestHit on the same scene: issue 19).
void BM_PhotonTracing(benchmark::State& state) {
  const Scene& scene = smokyCornell();
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  PhotonTracerSettings settings;
  settings.wanted = {250000, 0, 250000};
  double paths = 0, stored = 0, bytes = 0, traceS = 0, buildS = 0, rays = 0;
  uint64_t seed = 0;
  for (auto _ : state) {
    settings.seed = seed++;
    const uint64_t rays0 = scene.accel.raysTraced();
    PhotonTracingResult r = tracePhotons(scene, settings);
    rays += double(scene.accel.raysTraced() - rays0);
    paths += double(r.emittedPaths);
    for (const PhotonMap& m : r.maps) {
      stored += double(m.size());
      bytes += double(m.bytes());
    }
    traceS += r.traceSeconds;
    buildS += r.buildSeconds;
    benchmark::DoNotOptimize(r.maps[kVolumeMap].photons().data());
  }
  state.counters["paths/s"] = benchmark::Counter(paths, benchmark::Counter::kIsRate);
  state.counters["photons/s"] = benchmark::Counter(stored, benchmark::Counter::kIsRate);
  state.counters["bytes/photon"] = stored > 0 ? bytes / stored : 0.0;
  state.counters["trace_s"] = benchmark::Counter(traceS, benchmark::Counter::kAvgIterations);
  state.counters["build_s"] = benchmark::Counter(buildS, benchmark::Counter::kAvgIterations);
  state.counters["rays/s"] = traceS > 0 ? rays / traceS : 0.0;
}
BENCHMARK(BM_PhotonTracing)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The photon work of one pass of the default render (the beam radiance estimate) on the
// default scene, on state.range(0) threads, part by part: tracing (250k global, caustic
// and volume photons wanted; the caustic map stays empty), the maps' kd-trees, the
// adaptive radii (k 120, scale 0.7, groups of 16: the defaults) and the disc BVH. Each
// part's seconds a pass, so that 1 and 2 threads compare part by part (issue 19).
void BM_PassParts(benchmark::State& state) {
  const Scene& scene = smokyCornell();
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  PhotonTracerSettings settings;
  settings.wanted = {250000, 250000, 250000};
  settings.skipDirectVolume = true;
  double traceS = 0, kdS = 0, radiiS = 0, bvhS = 0;
  const PhotonMapperSettings defaults;  // the beam estimate's k, radius scale and group
  uint64_t seed = 100;
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  for (auto _ : state) {
    settings.seed = seed++;
    PhotonTracingResult r = tracePhotons(scene, settings);
    traceS += r.traceSeconds;
    kdS += r.buildSeconds;
    const PhotonMap& map = r.maps[kVolumeMap];
    const auto t0 = Clock::now();
    std::vector<float> radii = adaptiveRadii(map, defaults.volumeK(), kInfinity,
                                             defaults.radiusScale, defaults.radiusGroup);
    const auto t1 = Clock::now();
    std::vector<Vec3> centers(map.size());
    for (size_t i = 0; i < map.size(); ++i) centers[i] = map[i].p;
    std::unique_ptr<DiscQuery> q = makeBvhDiscQuery();
    q->build(centers, radii);
    const auto t2 = Clock::now();
    radiiS += seconds(t0, t1);
    bvhS += seconds(t1, t2);
    benchmark::DoNotOptimize(q->order().data());
  }
  for (auto [name, v] :
       {std::pair{"trace_s", traceS}, {"kd_s", kdS}, {"radii_s", radiiS}, {"bvh_s", bvhS}})
    state.counters[name] = benchmark::Counter(v, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PassParts)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// n photons uniform in the unit cube (the same ones for every benchmark).
const std::vector<Photon>& uniformPhotons(size_t n) {
  static std::map<size_t, std::vector<Photon>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  std::vector<Photon> ph(n);
  for (size_t i = 0; i < n; ++i) {
    Rng rng(mixSeed(7, i));
    Vec3 p(rng.next1D(), rng.next1D(), rng.next1D());
    ph[i] = Photon(p, Vec3(0, 0, 1), Color(1.0f / float(n)), 1);
  }
  return cache.emplace(n, std::move(ph)).first->second;
}

const PhotonMap& uniformMap(size_t n) {
  static std::map<size_t, PhotonMap> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  PhotonMap map(uniformPhotons(n));
  map.build();
  return cache.emplace(n, std::move(map)).first->second;
}

// k nearest with an unbounded radius at random points in the cube, one thread.
void BM_KnnQuery(benchmark::State& state) {
  const PhotonMap& map = uniformMap(size_t(state.range(0)));
  const int k = int(state.range(1));
  const float unbounded = kInfinity * kInfinity;
  Rng rng(3);
  KnnResult res;
  double found = 0;
  for (auto _ : state) {
    Vec3 x(rng.next1D(), rng.next1D(), rng.next1D());
    map.knn(x, k, unbounded, res);
    found += double(res.neighbors.size());
    benchmark::DoNotOptimize(res.radius2);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["neighbors"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_KnnQuery)
    ->ArgNames({"N", "k"})
    ->ArgsProduct({{100000, 1000000, 10000000}, {120, 50}})
    ->Unit(benchmark::kMicrosecond);

// The beam radiance estimate's adaptive radii (each photon's distance to its k-th
// nearest, k 120, the default volumeLookupSize) of the default scene's 250k volume
// photons, one thread; the argument is radiusGroup (one search for each run of that many).
void BM_AdaptiveRadii(benchmark::State& state) {
  static const PhotonTracingResult traced = [] {
    PhotonTracerSettings settings;
    settings.wanted = {0, 0, 250000};
    settings.seed = 1;
    return tracePhotons(smokyCornell(), settings);
  }();
  const PhotonMap& map = traced.maps[kVolumeMap];
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  for (auto _ : state) {
    std::vector<float> radii = adaptiveRadii(map, 120, kInfinity, 1.0f, int(state.range(0)));
    benchmark::DoNotOptimize(radii.data());
  }
  state.SetItemsProcessed(state.iterations() * int64_t(map.size()));
}
BENCHMARK(BM_AdaptiveRadii)
    ->ArgName("group")
    ->Arg(1)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// build() of n uniform photons (all threads); the copy of the input is not timed.
void BM_KdBuild(benchmark::State& state) {
  const std::vector<Photon>& input = uniformPhotons(size_t(state.range(0)));
  std::unique_ptr<PhotonMap> map;
  for (auto _ : state) {
    state.PauseTiming();
    map.reset();
    map = std::make_unique<PhotonMap>(input);
    state.ResumeTiming();
    map->build();
    benchmark::DoNotOptimize(map->photons().data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_KdBuild)
    ->ArgName("N")
    ->Arg(100000)
    ->Arg(1000000)
    ->Arg(10000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace haze
