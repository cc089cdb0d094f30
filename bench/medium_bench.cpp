// Heterogeneous media: free-flight sampling (delta tracking) and transmittance (ratio
// tracking) through a 64^3 grid holding a dense Gaussian puff in an otherwise thin box,
// with one majorant (cells = 1) and with the automatic 16^3 majorant grid (cells = 0).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "core/rng.h"
#include "core/sampling.h"
#include "scene/medium.h"

namespace haze {
namespace {

std::shared_ptr<const Volume> puff() {
  static std::shared_ptr<const Volume> v = [] {
    GridData d;
    d.nx = d.ny = d.nz = 64;
    d.box.expand(Vec3(-1.0f));
    d.box.expand(Vec3(1.0f));
    for (int z = 0; z < 64; ++z)
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          Vec3 p = Vec3(float(x), float(y), float(z)) * (2.0f / 63.0f) - Vec3(1.0f);
          d.values.push_back(20.0f * std::exp(-lengthSquared(p - Vec3(0.3f, 0.1f, 0)) / 0.02f));
        }
    return std::make_shared<GridVolume>(d, Transform(), "puff");
  }();
  return v;
}

template <bool kTransmittance>
void BM_Tracking(benchmark::State& state) {
  HeterogeneousMedium m(puff(), std::make_shared<ConstVolume>(Color(0.9f)), 1.0f,
                        int(state.range(0)));
  Rng rng(3);
  double sink = 0;
  for (auto _ : state) {
    Vec3 o = sampleUniformSphere(rng.next2D()) * 2.0f;
    Vec3 target(rng.next1D() * 2 - 1, rng.next1D() * 2 - 1, rng.next1D() * 2 - 1);
    Ray ray{o, normalize(target - o), kInfinity};
    if constexpr (kTransmittance)
      sink += m.transmittance(ray, 4.0f, rng).g;
    else
      sink += m.sampleDistance(ray, 4.0f, rng).t;
  }
  benchmark::DoNotOptimize(sink);
  state.counters["queries/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_Tracking, false)->Name("BM_DeltaTracking")->Arg(1)->Arg(0);
BENCHMARK_TEMPLATE(BM_Tracking, true)->Name("BM_RatioTracking")->Arg(1)->Arg(0);

}  // namespace
}  // namespace haze
