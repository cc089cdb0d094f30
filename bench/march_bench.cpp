// The ray-marched volume estimate at fixed quality: the Smoky Cornell Box at 64x64 with
// the photon mapper's defaults (250000 photons per map, k = 120, automatic step), 4
// samples per pixel, timed per render (photon tracing included), with its error against
// a volpath reference of 1024 samples per pixel rendered once.
#include <benchmark/benchmark.h>

#include <memory>

#include "integrators/photonmapper/photonmapper.h"
#include "referenced_scene.h"

namespace haze {
namespace {

const ReferencedScene& cornell64() {
  static ReferencedScene s(HAZE_SOURCE_DIR "/scenes/smoky-cornell.xml", 64, 1024);
  return s;
}

void BM_MarchRender(benchmark::State& state) {
  const ReferencedScene& scene = cornell64();
  Properties props("integrator", "photonmapper", {});
  props.set("volumeEstimate", Properties::Kind::String, std::string("march"), {});
  double relMse = 0, steps = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    PhotonMapperIntegrator pm(props);
    relMse += scene.relMse(pm, 4, seed++);
    steps = pm.stepSize();
  }
  state.counters["relMSE"] = relMse / double(state.iterations());
  state.counters["stepSize"] = steps;
}
BENCHMARK(BM_MarchRender)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace haze
