// The render loop's state (integrators/render.h), its exact sums (film_sum.h) and its
// checkpoint files (checkpoint.h): a render interrupted and resumed, or rendered in
// ranges of passes and merged, gives the bits of one uninterrupted render.
#include "integrators/checkpoint.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "integrators/integrator.h"
#include "integrators/render.h"
#include "io/scene_loader.h"

namespace haze {
namespace {

std::unique_ptr<Scene> smallScene() {
  return loadScene(std::string(HAZE_SOURCE_DIR) + "/tests/data/caustic.xml",
                   {{"res", "12"}, {"spp", "32"}});
}

// The photon mapper at 32 samples per pass (two rounds of 16), 2000 beam paths.
std::unique_ptr<Integrator> photonMapper() {
  Properties p("integrator", "photonmapper", {});
  p.set("volumeEstimate", Properties::Kind::String, std::string("beams"), {});
  p.set("beamPhotons", Properties::Kind::Integer, 2000LL, {});
  p.set("globalPhotons", Properties::Kind::Integer, 2000LL, {});
  p.set("causticPhotons", Properties::Kind::Integer, 2000LL, {});
  return makeIntegrator(p);
}

bool sameBits(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return false;
  return std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Color)) == 0;
}

TEST(FilmSum, OrderOfAdditionDoesNotChangeTheBits) {
  std::mt19937_64 gen(7);
  std::lognormal_distribution<double> value(0.0, 4.0);  // spans many orders of magnitude
  std::vector<std::vector<double>> rounds(200, std::vector<double>(64));
  for (auto& r : rounds)
    for (double& v : r) v = value(gen) * (gen() % 2 ? 1 : -1);
  FilmSum forward(64), backward(64), halves(64), second(64);
  for (const auto& r : rounds) forward.add(r);
  for (size_t i = rounds.size(); i-- > 0;) backward.add(rounds[i]);
  for (size_t i = 0; i < rounds.size(); ++i) (i % 2 ? second : halves).add(rounds[i]);
  halves.add(second);
  for (size_t i = 0; i < 64; ++i) {
    EXPECT_EQ(forward.value(i), backward.value(i));
    EXPECT_EQ(forward.value(i), halves.value(i));
    // And it is the sum: within the fixed point's resolution of a long-double sum.
    long double exact = 0;
    for (const auto& r : rounds) exact += r[i];
    EXPECT_NEAR(forward.value(i), double(exact), 1e-12 * std::fabs(double(exact)) + 1e-15);
  }
}

TEST(FilmSum, ClampsValuesBeyondItsRangeAndCountsThem) {
  FilmSum s(3);
  EXPECT_EQ(s.add({1e300, -1e300, 2.5}), 2u);
  EXPECT_EQ(s.value(0), FilmSum::kMaxAdd);
  EXPECT_EQ(s.value(1), -FilmSum::kMaxAdd);
  EXPECT_EQ(s.value(2), 2.5);
}

// Interrupts a render (the flag SIGINT sets) at its k-th checkpoint, keeping that state.
struct Interrupter {
  std::atomic<bool> flag{false};
  int calls = 0, at = 0;
  RenderState kept;
  void operator()(const RenderState& s) {
    if (++calls != at) return;
    kept = s;
    flag = true;
  }
};

TEST(Checkpoint, ResumedRenderHasTheBitsOfAnUninterruptedOne) {
  auto scene = smallScene();
  RenderOptions opt;
  opt.seed = 3;
  opt.passCount = 5;
  RenderStats stats;
  auto pm = photonMapper();
  const Image whole = render(*scene, *pm, opt, stats);
  ASSERT_EQ(stats.spp, 5 * 32);
  // Stopped after round k (k = 3: in the middle of the second pass; k = 4: at its end),
  // then resumed by a fresh integrator, as a new process would.
  for (int k : {3, 4}) {
    Interrupter stop;
    stop.at = k;
    RenderOptions first = opt;
    first.checkpointEvery = 0;
    first.checkpoint = [&](const RenderState& s) { stop(s); };
    first.interrupt = &stop.flag;
    auto pm1 = photonMapper();
    render(*scene, *pm1, first, stats);
    ASSERT_TRUE(stats.interrupted);
    EXPECT_EQ(stop.kept.samples, k * 16);
    EXPECT_EQ(stop.kept.nextPass, k / 2);
    EXPECT_EQ(stop.kept.nextSample, k % 2 ? 16 : 0);
    RenderOptions again = opt;
    again.resume = &stop.kept;
    auto pm2 = photonMapper();
    const Image resumed = render(*scene, *pm2, again, stats);
    EXPECT_FALSE(stats.interrupted);
    EXPECT_EQ(stats.spp, 5 * 32);
    EXPECT_TRUE(sameBits(whole, resumed)) << "interrupted after round " << k;
  }
}

TEST(Checkpoint, RangesOfPassesAddUpToTheWholeRender) {
  auto scene = smallScene();
  auto pm = photonMapper();
  RenderOptions opt;
  opt.seed = 9;
  opt.passCount = 4;
  RenderState whole, a, b;
  opt.checkpoint = [&](const RenderState& s) { whole = s; };
  RenderStats stats;
  const Image image = render(*scene, *pm, opt, stats);
  opt.passCount = 1;
  opt.checkpoint = [&](const RenderState& s) { a = s; };
  render(*scene, *pm, opt, stats);
  opt.firstPass = 1;
  opt.passCount = 3;
  opt.checkpoint = [&](const RenderState& s) { b = s; };
  render(*scene, *pm, opt, stats);
  EXPECT_EQ(b.nextPass, 4);
  a.sum.add(b.sum);
  a.samples += b.samples;
  EXPECT_EQ(a.samples, whole.samples);
  EXPECT_TRUE(sameBits(image, imageOf(*scene, a)));
}

TEST(Checkpoint, FileKeepsTheStateAndRefusesDamage) {
  auto scene = smallScene();
  auto pm = photonMapper();
  RenderOptions opt;
  opt.passCount = 1;
  RenderState st;
  opt.checkpoint = [&](const RenderState& s) { st = s; };
  RenderStats stats;
  render(*scene, *pm, opt, stats);
  const Fingerprint fp = renderFingerprint(*scene, *pm, opt, {{"res", "12"}});
  const std::string path = testing::TempDir() + "haze_checkpoint_test.ckpt";
  writeCheckpoint(path, fp, 12, 12, st);
  Checkpoint c = readCheckpoint(path);
  EXPECT_EQ(c.fingerprint.items, fp.items);
  EXPECT_EQ(c.width, 12);
  EXPECT_EQ(c.state.samples, st.samples);
  EXPECT_EQ(c.state.nextPass, 1);
  EXPECT_TRUE(sameBits(imageOf(*scene, c.state), imageOf(*scene, st)));

  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto refused = [&](const std::string& content, const std::string& why) {
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << content;
    }
    try {
      readCheckpoint(path);
      ADD_FAILURE() << "accepted a checkpoint that is " << why;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused(bytes.substr(0, bytes.size() / 2), "truncated");
  refused(bytes.substr(0, bytes.size() - 1), "truncated");
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 1;
  refused(flipped, "corrupt");
  refused("PNG and more", "not a haze checkpoint");
  std::filesystem::remove(path);
}

TEST(Checkpoint, FingerprintNamesWhatDiffers) {
  auto scene = smallScene();
  auto pm = photonMapper();
  RenderOptions opt;
  const Fingerprint a = renderFingerprint(*scene, *pm, opt, {});
  opt.seed = 4;
  EXPECT_EQ(a.difference(renderFingerprint(*scene, *pm, opt, {})), "seed is '0' there, '4' here");
  opt.seed = 0;
  Properties p("integrator", "photonmapper", {});
  p.set("volumeEstimate", Properties::Kind::String, std::string("beam"), {});
  p.set("beamPhotons", Properties::Kind::Integer, 2000LL, {});
  p.set("globalPhotons", Properties::Kind::Integer, 2000LL, {});
  p.set("causticPhotons", Properties::Kind::Integer, 2000LL, {});
  auto other = makeIntegrator(p);
  EXPECT_EQ(a.difference(renderFingerprint(*scene, *other, opt, {})),
            "integrator volumeEstimate is 'beams' there, 'beam' here");
  EXPECT_EQ(a.difference(renderFingerprint(*scene, *pm, opt, {})), "");
  // Another scene file's contents.
  auto fog = loadScene(std::string(HAZE_SOURCE_DIR) + "/tests/data/fog_spot.xml");
  EXPECT_EQ(a.difference(renderFingerprint(*fog, *pm, opt, {})).rfind("scene is", 0), 0u);
}

}  // namespace
}  // namespace haze
