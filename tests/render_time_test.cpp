// --time on scenes as people write them (sampleCount in the thousands, or --spp in the
// millions): the render loop stops within the budget whatever the integrator, keeping
// whole rounds, and the photon mapper cuts its photon tracing short when the photons
// asked for would not fit.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <string>

#include "io/image_io.h"
#include "test_files.h"

namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  static fs::path dir = haze::test::processTempDir("render_time_test");
  return dir;
}

double statOf(const std::string& json, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + name + "\": ([0-9.e+-]+)"))) return -1;
  return std::stod(m[1]);
}

struct TimedRun {
  int status = -1;
  double wall = 0;  // seconds, the whole process
  std::string err, stats;
  haze::Image image;
};

TimedRun timedRender(const std::string& name, const std::string& args) {
  fs::path scene = fs::path(HAZE_SOURCE_DIR) / "scenes" / "spotlight-fog.xml";
  fs::path out = tempDir() / (name + ".exr"), stats = tempDir() / (name + ".json");
  auto t0 = std::chrono::steady_clock::now();
  haze::test::RunResult r =
      haze::test::runHazeBinary("render " + scene.string() + " -D res=48 " + args + " -o " +
                                    out.string() + " --stats " + stats.string(),
                                tempDir());
  TimedRun t;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.status = r.status;
  t.err = r.err;
  t.stats = haze::test::slurp(stats);
  if (r.status == 0) t.image = haze::readImage(out.string());
  return t;
}

double meanValue(const haze::Image& img) {
  double s = 0;
  for (const auto& p : img.pixels) s += p.average();
  return img.pixels.empty() ? 0 : s / double(img.pixels.size());
}

constexpr double kBudget = 4.0;
// What a render may take past --time ("a few seconds", the issue asks). Rounds are
// sized to end within the budget at the last round's speed, but the first pass's fixed
// work always runs: photon tracing (cut at half the budget), the maps' build, the beam
// estimate's radii and BVH, and one sample per pixel. On a loaded 2-core machine that
// is up to 3.5 s for the default 250000 photons a map.
constexpr double kOverrun = 2.0;

struct Case {
  const char* name;
  const char* args;
};

class TimeBudget : public ::testing::TestWithParam<Case> {};

TEST_P(TimeBudget, EndsWithinTheBudgetWithWholeRounds) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "sanitizers change the time this test measures";
#endif
  const Case& c = GetParam();
  TimedRun t = timedRender(c.name, std::string(c.args) + " --time " + std::to_string(kBudget));
  ASSERT_EQ(t.status, 0) << t.err;
  double seconds = statOf(t.stats, "render_seconds");
  EXPECT_LE(seconds, kBudget + kOverrun) << t.stats;
  // The whole process: loading, the render and writing the image.
  EXPECT_LE(t.wall, kBudget + kOverrun + 2.0) << t.stats;
  // It used the budget (did not stop at the first round) and kept whole samples.
  EXPECT_GE(seconds, 0.5 * kBudget) << t.stats;
  EXPECT_GE(statOf(t.stats, "spp"), 1) << t.stats;
  EXPECT_NE(t.stats.find("\"interrupted\": false"), std::string::npos) << t.stats;
  EXPECT_GT(meanValue(t.image), 0.0);
}

// The scene's sampleCount (4096, as real scenes carry) or --spp in the millions, which
// the photon mapper renders as one pass.
INSTANTIATE_TEST_SUITE_P(
    RealSampleCounts, TimeBudget,
    ::testing::Values(Case{"volpath_scene_spp", "-D spp=4096"},
                      Case{"volpath_huge_spp", "--spp 1000000"},
                      Case{"photonmapper_scene_spp", "-D spp=4096 --integrator photonmapper"},
                      Case{"photonmapper_huge_spp", "--spp 1000000 --integrator photonmapper"},
                      Case{"beam_huge_spp",
                           "--spp 1000000 --integrator photonmapper -P volumeEstimate=beam"}),
    [](const auto& info) { return std::string(info.param.name); });

// 5e7 volume photons take far longer than the budget to trace: the tracing is cut, the
// pass renders with the photons traced (their power divided by the paths traced, so
// the image is as bright as with all of them), and the render ends in time.
TEST(TimeBudget, PhotonTracingIsCutAtTheBudget) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "sanitizers change the time this test measures";
#endif
  TimedRun cut = timedRender("pm_cut",
                             "-D spp=16 --integrator photonmapper -P volumePhotons=50000000 "
                             "--time " +
                                 std::to_string(kBudget));
  ASSERT_EQ(cut.status, 0) << cut.err;
  EXPECT_LE(statOf(cut.stats, "render_seconds"), kBudget + kOverrun) << cut.stats;
  EXPECT_NE(cut.err.find("--time ran out while tracing"), std::string::npos) << cut.err;
  double photons = statOf(cut.stats, "volumePhotons");
  EXPECT_GT(photons, 0) << cut.stats;
  EXPECT_LT(photons, 5e7) << cut.stats;
  // The same scene with a count that traces in full, untimed: the same brightness
  // within the noise of a 48x48 image (the mean over 2304 pixels).
  TimedRun full =
      timedRender("pm_full", "-D spp=16 --integrator photonmapper -P volumePhotons=200000");
  ASSERT_EQ(full.status, 0) << full.err;
  double a = meanValue(cut.image), b = meanValue(full.image);
  EXPECT_NEAR(a, b, 0.1 * b) << "cut " << a << " full " << b;
}

}  // namespace
