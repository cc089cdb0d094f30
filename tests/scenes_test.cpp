// Every shipped scene (scenes/*.xml) loads with `haze info` and renders at a tiny size
// with volpath and with both photon-mapper estimates, giving finite, non-negative images
// that are not black.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "integrators/integrator.h"
#include "integrators/render.h"
#include "io/scene_loader.h"
#include "render_util.h"
#include "test_files.h"

namespace haze {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(HAZE_SOURCE_DIR) / "scenes"))
    if (e.path().extension() == ".xml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ShippedScenes, AllSixOfTheSeedAreThere) {
  auto names = shippedScenes();
  for (const char* s : {"volume-caustic", "subsurface", "rising-smoke", "concert-stage",
                        "smoky-cornell", "foggy-street"})
    EXPECT_NE(std::find(names.begin(), names.end(), s), names.end()) << s;
}

class ShippedScene : public ::testing::TestWithParam<std::string> {};

// --strict: the shipped scenes use no parameter haze does not read.
TEST_P(ShippedScene, LoadsWithHazeInfo) {
  fs::path dir = test::processTempDir("scenes");
  fs::path scene = fs::path(HAZE_SOURCE_DIR) / "scenes" / (GetParam() + ".xml");
  auto r = test::runHazeBinary("info --strict " + scene.string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("camera:"), std::string::npos) << r.out;
}

TEST_P(ShippedScene, RendersTinyWithEveryIntegrator) {
  auto scene =
      loadScene(std::string(HAZE_SOURCE_DIR) + "/scenes/" + GetParam() + ".xml", {{"res", "12"}});
  for (const char* estimator : {"", "march", "beam"}) {
    std::string what = *estimator ? std::string("photonmapper ") + estimator : "volpath";
    auto integ = makeIntegrator(*estimator ? test::photonMapperProps(estimator, 20000, 5000, 5000)
                                           : Properties("integrator", "volpath", {}));
    RenderOptions opt;
    opt.spp = 4;
    RenderStats rs;
    Image img = render(*scene, *integ, opt, rs);
    double sum = 0;
    for (const Color& c : img.pixels) {
      ASSERT_TRUE(c.isFinite() && c.minValue() >= 0) << what;
      sum += c.r + c.g + c.b;
    }
    EXPECT_GT(sum, 0) << what;
    EXPECT_EQ(rs.nonFiniteSamples, 0u) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScene, ::testing::ValuesIn(shippedScenes()),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace haze
