// Micro-benchmarks of the beam query (photons/disc_query.h), per structure (Embree's
// discs, haze's BVH): N photons uniform in the unit cube with the adaptive radius of
// k = 120 neighbours, r = cbrt(3k / (4 pi N)); queries (single thread) along whole rays
// crossing the cube, from a point of its surface or from outside, with the mean number of
// hits per query; and build() (all threads).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "photons/disc_query.h"

namespace haze {
namespace {

struct Structure {
  const char* name;
  std::unique_ptr<DiscQuery> (*make)();
};
const Structure kStructures[] = {{"embree", makeEmbreeDiscQuery}, {"bvh", makeBvhDiscQuery}};
constexpr float kNeighbours = 120;

struct PhotonSet {
  std::vector<Vec3> centers;
  std::vector<float> radii;
};

// n photons uniform in the unit cube (the same ones for every benchmark).
const PhotonSet& uniformPhotons(size_t n) {
  static std::map<size_t, PhotonSet> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  PhotonSet s;
  s.centers.resize(n);
  s.radii.assign(n, std::cbrt(3.0f * kNeighbours / (4.0f * kPi * float(n))));
  for (size_t i = 0; i < n; ++i) {
    Rng rng(mixSeed(7, i));
    s.centers[i] = Vec3(rng.next1D(), rng.next1D(), rng.next1D());
  }
  return cache.emplace(n, std::move(s)).first->second;
}

// Built once per (structure, N).
const DiscQuery& structure(const Structure& st, size_t n) {
  static std::map<std::pair<std::string, size_t>, std::unique_ptr<DiscQuery>> cache;
  auto key = std::make_pair(std::string(st.name), n);
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  std::unique_ptr<DiscQuery> q = st.make();
  const PhotonSet& s = uniformPhotons(n);
  q->build(s.centers, s.radii);
  return *cache.emplace(key, std::move(q)).first->second;
}

// Rays toward a random point of the cube: half from a random point of its surface, half
// from a random point of the sphere of radius 2 around its centre.
const std::vector<Ray>& crossingRays() {
  static const std::vector<Ray> rays = [] {
    std::vector<Ray> r(4096);
    for (size_t i = 0; i < r.size(); ++i) {
      Rng rng(mixSeed(9, i));
      Vec3 o;
      if (i % 2 == 0) {
        int face = int(rng.nextU32() % 6);
        o = Vec3(rng.next1D(), rng.next1D(), rng.next1D());
        o[face % 3] = float(face / 3);
      } else {
        float z = 1.0f - 2.0f * rng.next1D(), phi = 2.0f * kPi * rng.next1D();
        float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        o = Vec3(0.5f) + Vec3(s * std::cos(phi), s * std::sin(phi), z) * 2.0f;
      }
      Vec3 target(rng.next1D(), rng.next1D(), rng.next1D());
      r[i].o = o;
      r[i].d = normalize(target - o);
    }
    return r;
  }();
  return rays;
}

// Whole rays, [0, kInfinity), one thread.
void BM_DiscQuery(benchmark::State& state, const Structure& st) {
  const size_t n = size_t(state.range(0));
  const DiscQuery& q = structure(st, n);
  const std::vector<Ray>& rays = crossingRays();
  std::vector<DiscHit> out;
  size_t next = 0;
  double hits = 0;
  for (auto _ : state) {
    out.clear();
    q.query(rays[next], 0.0f, kInfinity, out);
    next = (next + 1) % rays.size();
    hits += double(out.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["queries/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["hits"] = benchmark::Counter(hits, benchmark::Counter::kAvgIterations);
  state.counters["bytes/photon"] = double(q.bytes()) / double(n);
}

// build() of N photons (all threads); freeing the previous structure is not timed.
void BM_BeamBuild(benchmark::State& state, const Structure& st) {
  const PhotonSet& s = uniformPhotons(size_t(state.range(0)));
  std::unique_ptr<DiscQuery> q;
  for (auto _ : state) {
    state.PauseTiming();
    q.reset();
    q = st.make();
    state.ResumeTiming();
    q->build(s.centers, s.radii);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

const bool kRegistered = [] {
  for (const Structure& st : kStructures) {
    benchmark::RegisterBenchmark((std::string("BM_DiscQuery/") + st.name).c_str(), BM_DiscQuery, st)
        ->Arg(100000)
        ->Arg(1000000)
        ->Arg(10000000)
        ->Unit(benchmark::kMicrosecond);
  }
  for (const Structure& st : kStructures) {
    benchmark::RegisterBenchmark((std::string("BM_BeamBuild/") + st.name).c_str(), BM_BeamBuild, st)
        ->Arg(100000)
        ->Arg(1000000)
        ->Arg(10000000)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return true;
}();

}  // namespace
}  // namespace haze
