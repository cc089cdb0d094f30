// Render time of scenes/rising-smoke.xml per integrator (64x64), each with its error
// against a volpath reference of 2048 spp rendered once: volpath at 64 spp, the march
// and the beam estimate at 16 spp with 50000 volume and 20000 global photons.
#include <benchmark/benchmark.h>

#include <memory>

#include "referenced_scene.h"

namespace haze {
namespace {

const ReferencedScene& smoke64() {
  static ReferencedScene s(HAZE_SOURCE_DIR "/scenes/rising-smoke.xml", 64, 2048);
  return s;
}

void BM_SmokeRender(benchmark::State& state) {
  const ReferencedScene& scene = smoke64();
  const int which = int(state.range(0));  // 0 volpath, 1 march, 2 beam
  Properties p("integrator", which == 0 ? "volpath" : "photonmapper", {});
  if (which > 0) {
    p.set("volumeEstimate", Properties::Kind::String, std::string(which == 1 ? "march" : "beam"),
          {});
    p.set("volumePhotons", Properties::Kind::Integer, 50000LL, {});
    p.set("globalPhotons", Properties::Kind::Integer, 20000LL, {});
    p.set("causticPhotons", Properties::Kind::Integer, 0LL, {});
  }
  double relMse = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    auto integ = makeIntegrator(p);
    relMse += scene.relMse(*integ, which == 0 ? 64 : 16, seed++);
  }
  state.counters["relMSE"] = relMse / double(state.iterations());
  state.SetLabel(which == 0 ? "volpath 64 spp" : (which == 1 ? "march 16 spp" : "beam 16 spp"));
}
BENCHMARK(BM_SmokeRender)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
}  // namespace haze
