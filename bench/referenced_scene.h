// A scene at a given resolution with a volpath reference rendered once, for benchmarks
// that report an estimator's error beside its time.
#pragma once
#include <memory>
#include <string>

#include "integrators/integrator.h"
#include "integrators/render.h"
#include "io/image_compare.h"
#include "io/scene_loader.h"

namespace haze {

class ReferencedScene {
 public:
  ReferencedScene(const std::string& path, int res, int referenceSpp)
      : scene_(loadScene(path, {{"res", std::to_string(res)}})) {
    auto volpath = makeIntegrator(Properties("integrator", "volpath", {}));
    reference_ = render(*scene_, *volpath, referenceSpp, 99);
  }
  // relMSE against the reference of a render with spp samples per pixel.
  double relMse(Integrator& integrator, int spp, uint64_t seed) const {
    return compareImages(render(*scene_, integrator, spp, seed), reference_, nullptr).relMse;
  }

 private:
  std::unique_ptr<Scene> scene_;
  Image reference_;
};

}  // namespace haze
