// The ray-marched volume estimate at fixed quality: the Smoky Cornell Box at 64x64 with
// the photon mapper's defaults (250000 photons per map, k = 120, automatic step), 4
// samples per pixel, timed per render (photon tracing included), with its error against
// a volpath reference of 1024 samples per pixel rendered once.
#include <benchmark/benchmark.h>

#include <memory>

#include "integrators/photonmapper.h"
#include "integrators/render.h"
#include "integrators/volpath.h"
#include "io/image_compare.h"
#include "io/scene_loader.h"

namespace haze {
namespace {

const Scene& cornell64() {
  static std::unique_ptr<Scene> s =
      loadScene(HAZE_SOURCE_DIR "/scenes/smoky-cornell.xml", {{"res", "64"}});
  return *s;
}

Image renderWith(Integrator& integ, int spp, uint64_t seed) {
  RenderOptions opt;
  opt.spp = spp;
  opt.seed = seed;
  RenderStats st;
  return render(cornell64(), integ, opt, st);
}

const Image& reference() {
  static Image ref = [] {
    VolPathIntegrator vp(Properties("integrator", "volpath", {}));
    return renderWith(vp, 1024, 99);
  }();
  return ref;
}

void BM_MarchRender(benchmark::State& state) {
  const Image& ref = reference();
  Properties props("integrator", "photonmapper", {});
  double relMse = 0, steps = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    PhotonMapperIntegrator pm(props);
    Image img = renderWith(pm, 4, seed++);
    relMse += compareImages(img, ref, nullptr).relMse;
    steps = pm.stepSize();
  }
  state.counters["relMSE"] = relMse / double(state.iterations());
  state.counters["stepSize"] = steps;
}
BENCHMARK(BM_MarchRender)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace haze
