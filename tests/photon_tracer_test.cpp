// Photon tracing (issue 3): free-flight sampling, the number and power of photons a
// path stores, the power convention, the division by emitted paths, determinism.
#include "photons/photon_tracer.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "core/sampling.h"
#include "io/scene_loader.h"
#include "photons/estimate.h"
#include "scene_builders.h"

namespace haze {
namespace {

using test::addMedium;
using test::emptyScene;

// Kolmogorov-Smirnov statistic of samples against a CDF.
double ksStatistic(std::vector<double> xs, const std::function<double(double)>& cdf) {
  std::sort(xs.begin(), xs.end());
  double n = double(xs.size()), d = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    double f = cdf(xs[i]);
    d = std::max({d, f - double(i) / n, double(i + 1) / n - f});
  }
  return d;
}
// The KS critical value at significance 1e-3: P(sqrt(n) D > 1.95) ~ 0.001.
double ksCritical(size_t n) { return 1.95 / std::sqrt(double(n)); }

TEST(FreeFlight, GreyMediumDistancesAreExponential) {
  HomogeneousMedium m(Color(0.5f), Color(1.5f));  // sigma_t = 2
  Rng rng(11);
  std::vector<double> ts;
  for (int i = 0; i < 20000; ++i) {
    MediumSample ms = m.sampleDistance({Vec3(0.0f), Vec3(0, 0, 1)}, kInfinity, rng);
    ASSERT_TRUE(ms.scattered);
    EXPECT_NEAR(ms.weight.g, 0.75f, 1e-6f);  // the albedo
    ts.push_back(ms.t);
  }
  double d = ksStatistic(ts, [](double t) { return 1.0 - std::exp(-2.0 * t); });
  std::printf("[ figures  ] grey free flight: KS D = %.4f (critical %.4f)\n", d,
              ksCritical(ts.size()));
  EXPECT_LT(d, ksCritical(ts.size()));
  // The same test must reject a wrong rate.
  EXPECT_GT(ksStatistic(ts, [](double t) { return 1.0 - std::exp(-2.1 * t); }),
            ksCritical(ts.size()));
}

TEST(FreeFlight, ChromaticMediumSamplesTheChannelMixture) {
  const Color sigmaT(0.5f, 1.5f, 3.0f), sigmaS(0.4f, 1.0f, 2.5f);
  HomogeneousMedium m(sigmaT - sigmaS, sigmaS);
  Rng rng(12);
  std::vector<double> ts;
  double weightSum[3] = {0, 0, 0};
  const int n = 40000;
  const float tMax = 0.8f;
  int passed = 0;
  double passWeight[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    MediumSample ms = m.sampleDistance({Vec3(0.0f), Vec3(0, 0, 1)}, tMax, rng);
    if (ms.scattered) {
      ts.push_back(ms.t);
      for (int c = 0; c < 3; ++c) weightSum[c] += ms.weight[c];
    } else {
      ++passed;
      for (int c = 0; c < 3; ++c) passWeight[c] += ms.weight[c];
    }
  }
  // Uniform channel choice: the collision density is the average of the channels'.
  auto cdf = [&](double t) {
    double s = 0, norm = 0;
    for (int c = 0; c < 3; ++c) {
      s += 1.0 - std::exp(-sigmaT[c] * t);
      norm += 1.0 - std::exp(-sigmaT[c] * tMax);
    }
    return s / norm;
  };
  double d = ksStatistic(ts, cdf);
  EXPECT_LT(d, ksCritical(ts.size()));
  // E[weight at a collision] = integral of Tr sigma_s = albedo (1 - exp(-sigma_t tMax));
  // E[weight on passing] = Tr(tMax). Bounded weights: 5 standard errors from the range.
  for (int c = 0; c < 3; ++c) {
    double collide = weightSum[c] / n, pass = passWeight[c] / n;
    double eCollide = sigmaS[c] / sigmaT[c] * (1.0 - std::exp(-sigmaT[c] * tMax));
    double ePass = std::exp(-sigmaT[c] * tMax);
    EXPECT_NEAR(collide, eCollide, 5 * 3.0 / std::sqrt(double(n))) << "channel " << c;
    EXPECT_NEAR(pass, ePass, 5 * 3.0 / std::sqrt(double(n))) << "channel " << c;
  }
  (void)passed;
}

// An infinite medium around a point light: every photon path collides again and again.
std::unique_ptr<Scene> infiniteMedium(const Color& sigmaA, const Color& sigmaS, const Color& I) {
  auto s = emptyScene(4, 4);
  auto m = addMedium(*s, sigmaA, sigmaS);
  auto pl = std::make_shared<PointLight>(Vec3(0.0f), I);
  pl->medium = m.get();
  s->lights.push_back(pl);
  s->finalize();
  return s;
}

struct PathTotals {
  double count = 0, count2 = 0;
  double power[3] = {0, 0, 0}, power2[3] = {0, 0, 0};
};

PathTotals tracePaths(const Scene& scene, const PhotonTracerSettings& st, int n) {
  PhotonEmitter emitter(scene);
  PathTotals t;
  PhotonPathOutput out;
  for (int i = 0; i < n; ++i) {
    for (auto& v : out.photons) v.clear();
    emitter.tracePath(st, uint64_t(i), out);
    double c = double(out.photons[kVolumeMap].size());
    t.count += c;
    t.count2 += c * c;
    Color p(0.0f);
    for (const Photon& ph : out.photons[kVolumeMap]) p += ph.power;
    for (int k = 0; k < 3; ++k) {
      t.power[k] += p[k];
      t.power2[k] += double(p[k]) * p[k];
    }
  }
  return t;
}

void expectMean(double sum, double sum2, int n, double expected, const char* what) {
  double mean = sum / n, var = std::max(0.0, sum2 / n - mean * mean);
  double se = std::sqrt(var / n);
  std::printf("[ figures  ] %s: %.5f expected %.5f (%.2f standard errors)\n", what, mean, expected,
              (mean - expected) / se);
  EXPECT_NEAR(mean, expected, 4.0 * se) << what;
}

TEST(PhotonTracer, StoredPhotonsPerPathAreOneOverOneMinusAlbedo) {
  const float a = 0.7f;
  auto s = infiniteMedium(Color(1.0f - a), Color(a), Color(1.0f));
  PhotonTracerSettings st;
  st.wanted = {0, 0, 1};
  st.rrDepth = 1 << 20;  // no roulette beyond the albedo's
  const int n = 40000;
  PathTotals t = tracePaths(*s, st, n);
  expectMean(t.count, t.count2, n, 1.0 / (1.0 - a), "photons per path, no roulette");
  // Stored power per path: Phi a / (1 - a), Phi = 4 pi I.
  const double phi = 4.0 * M_PI;
  expectMean(t.power[1], t.power2[1], n, phi * a / (1.0 - a), "stored power per path");

  // Roulette from the first event on acts only on photons below the emitted power: the
  // albedo's survival keeps every photon at it here, so nothing changes (a roulette
  // capped below 1 would cut and reweight photons at every event, compounding).
  st.rrDepth = 1;
  PathTotals r = tracePaths(*s, st, n);
  EXPECT_EQ(r.count, t.count);
  expectMean(r.power[1], r.power2[1], n, phi * a / (1.0 - a), "stored power per path, rrDepth 1");
}

TEST(PhotonTracer, VolumePhotonsCarryTheirExtinction) {
  // A chromatic medium: each volume photon keeps the largest channel of sigma_t where it
  // scattered (to within bfloat16's 1/256), which bounds its radius in mean free paths.
  const Color sigmaS(0.5f, 0.6f, 0.35f), sigmaA(0.3f, 0.2f, 0.45f);
  auto s = infiniteMedium(sigmaA, sigmaS, Color(1.0f));
  PhotonTracerSettings st;
  st.wanted = {0, 0, 1};
  PhotonEmitter emitter(*s);
  PhotonPathOutput out;
  for (int i = 0; i < 200; ++i) emitter.tracePath(st, uint64_t(i), out);
  ASSERT_GT(out.photons[kVolumeMap].size(), 100u);
  for (const Photon& ph : out.photons[kVolumeMap]) ASSERT_NEAR(ph.extinction(), 0.8f, 0.8f / 256);
  EXPECT_EQ(Photon(Vec3(0.0f), Vec3(0, 0, 1), Color(1.0f), 0).extinction(), 0.0f);
}

TEST(PhotonTracer, ChromaticMediumStoresAlbedoSeriesPerChannel) {
  // Per channel, the expected stored power per path is Phi_c sum_n a_c^n = Phi_c a_c/(1-a_c)
  // whatever channel the free flights sample.
  const Color sigmaS(0.5f, 0.6f, 0.35f), sigmaA(0.3f, 0.2f, 0.45f), I(1.0f, 0.8f, 0.6f);
  auto s = infiniteMedium(sigmaA, sigmaS, I);
  PhotonTracerSettings st;
  st.wanted = {0, 0, 1};
  st.rrDepth = 3;
  const int n = 200000;
  PathTotals t = tracePaths(*s, st, n);
  for (int c = 0; c < 3; ++c) {
    double a = sigmaS[c] / (sigmaS[c] + sigmaA[c]);
    expectMean(t.power[c], t.power2[c], n, 4.0 * M_PI * I[c] * a / (1.0 - a),
               "chromatic stored power per path");
  }
}

TEST(PhotonTracer, ChromaticPhotonPowersAreBoundedByTheChannelCount) {
  // Spectral MIS over whole paths (issue 15): a photon's power in a channel is its path
  // value over the channels' mean path density, at most 3 times that channel's own
  // estimate, which albedos <= 1 and power-keeping survival bound by the emitted power.
  // (Per-event channel MIS let it grow by up to max sigma_s / mean sigma_t per event.)
  // In a homogeneous medium, and in a heterogeneous one of the same coloured density,
  // tracked against a grey majorant (null collisions in the thinner channels).
  const Color sigmaS(3.0f, 0.7f, 1.5f);
  for (bool heterogeneous : {false, true}) {
    auto s = infiniteMedium(sigmaS * 0.02f, sigmaS, Color(1.0f));  // albedo 0.98
    if (heterogeneous) {
      auto m = std::make_shared<HeterogeneousMedium>(
          std::make_shared<ConstVolume>(sigmaS * 1.02f),
          std::make_shared<ConstVolume>(Color(1.0f / 1.02f)), 1.0f);
      s->media.push_back(m);
      s->lights[0]->medium = m.get();
    }
    PhotonTracerSettings st;
    st.wanted = {0, 0, 200000};
    PhotonTracingResult r = tracePhotons(*s, st);
    const double phi = 4.0 * M_PI, paths = double(r.paths[kVolumeMap]);
    double worst[3] = {0, 0, 0};
    int deep = 0;
    for (const Photon& p : r.maps[kVolumeMap].photons()) {
      deep += p.depth >= 20;
      for (int c = 0; c < 3; ++c) worst[c] = std::max(worst[c], p.power[c] * paths / phi);
    }
    std::printf(
        "[ figures  ] chromatic photon powers (%s): largest %.3f, %.3f, %.3f of the emitted "
        "(bound 3); %d photons after 20 or more events\n",
        heterogeneous ? "heterogeneous" : "homogeneous", worst[0], worst[1], worst[2], deep);
    EXPECT_GT(deep, 1000);  // long paths, where per-event weights would have compounded
    for (int c = 0; c < 3; ++c) EXPECT_LE(worst[c], 3.0 * (1 + 1e-4)) << c;
  }
}

TEST(PhotonTracer, PowerIsDividedByEmittedPaths) {
  // Single scattering (maxDepth 2) in an infinite grey medium: every path stores exactly
  // one photon of power Phi a, so the map's total is Phi a whatever its size.
  const float a = 0.6f;
  auto s = infiniteMedium(Color(1.0f - a), Color(a), Color(2.0f));
  PhotonTracerSettings st;
  st.wanted = {0, 0, 5000};
  st.maxDepth = 2;
  PhotonTracingResult r = tracePhotons(*s, st);
  ASSERT_EQ(r.maps[kVolumeMap].size(), 5000u);
  EXPECT_EQ(r.paths[kVolumeMap], 5000u);
  EXPECT_TRUE(r.full[kVolumeMap]);
  double total = 0;
  for (const Photon& p : r.maps[kVolumeMap].photons()) {
    EXPECT_EQ(p.depth, 0);
    total += p.power.g;
  }
  EXPECT_NEAR(total, 4.0 * M_PI * 2.0 * a, 1e-3);
}

TEST(PhotonTracer, PowerConventionEstimatesSigmaSTimesInscatteredRadiance) {
  // Single scattering from a point light of intensity I in an infinite medium: at distance
  // d, sigma_s L_i(x, w) = sigma_s I exp(-sigma_t d) / d^2 p(w, w_light). The estimate
  // sum_p p Phi_p K3 from the photons must converge to it as photons grow. Averaged over
  // 64 points on the sphere of radius d (the closed form is the same at each).
  const Color sigmaS(0.6f), sigmaA(0.4f), I(1.0f);
  auto s = infiniteMedium(sigmaA, sigmaS, I);
  IsotropicPhase iso;
  const float d = 1.0f;
  const double expected = 0.6 * std::exp(-1.0 * d) / (d * d) / (4.0 * M_PI);
  double prevErr = 1e30;
  for (uint64_t n : {10000u, 100000u, 1000000u}) {
    PhotonTracerSettings st;
    st.wanted = {0, 0, n};
    st.maxDepth = 2;
    st.seed = 5;
    PhotonTracingResult r = tracePhotons(*s, st);
    KnnResult scratch;
    double sum = 0;
    Rng rng(3);
    const int points = 64;
    for (int i = 0; i < points; ++i) {
      Vec3 x = sampleUniformSphere(rng.next2D()) * d;
      sum +=
          volumeRadianceEstimate(r.maps[kVolumeMap], iso, x, Vec3(0, 0, 1), 120, kInfinity, scratch)
              .g;
    }
    double est = sum / points, err = std::abs(est / expected - 1.0);
    std::printf("[ figures  ] %7llu photons: sigma_s L_i = %.5f, closed form %.5f, error %.2f%%\n",
                (unsigned long long)n, est, expected, 100 * err);
    EXPECT_LT(err, prevErr * 1.2 + 0.005);
    prevErr = err;
  }
  // At 1e6 photons the kernel radius is ~0.1: the curvature bias of exp(-d)/d^2 is about
  // 1% and the noise of 64 estimates of 119 photons ~1.2%.
  EXPECT_LT(prevErr, 0.04);
}

TEST(PhotonTracer, SampledDirectLeavesOutExactlyTheUnscatteredPhotons) {
  auto loaded = loadScene(std::string(HAZE_SOURCE_DIR) + "/scenes/smoky-cornell.xml", {});
  const Scene& scene = *loaded;
  PhotonEmitter emitter(scene);
  PhotonTracerSettings all, skip;
  all.wanted = skip.wanted = {1, 1, 1};
  skip.skipDirectVolume = true;
  size_t kept = 0, dropped = 0;
  PhotonPathOutput a, b;
  for (uint64_t i = 0; i < 3000; ++i) {
    for (auto& v : a.photons) v.clear();
    for (auto& v : b.photons) v.clear();
    emitter.tracePath(all, i, a);
    emitter.tracePath(skip, i, b);
    std::vector<Photon> expect;
    for (const Photon& p : a.photons[kVolumeMap])
      (p.depth > 0 ? expect : a.photons[0]).push_back(p);
    ASSERT_EQ(expect.size(), b.photons[kVolumeMap].size()) << "path " << i;
    for (size_t j = 0; j < expect.size(); ++j)
      ASSERT_EQ(std::memcmp(&expect[j], &b.photons[kVolumeMap][j], sizeof(Photon)), 0);
    kept += expect.size();
    dropped += a.photons[kVolumeMap].size() - expect.size();
  }
  EXPECT_GT(kept, 100u);
  EXPECT_GT(dropped, 100u);
}

// Every map of a and b holds the same photons, byte for byte, from as many paths.
void expectSameMaps(const PhotonTracingResult& a, const PhotonTracingResult& b) {
  for (int m = 0; m < kMapKinds; ++m) {
    ASSERT_EQ(a.maps[m].size(), b.maps[m].size()) << mapName(m);
    ASSERT_EQ(a.paths[m], b.paths[m]) << mapName(m);
    if (a.maps[m].empty()) continue;
    EXPECT_EQ(
        std::memcmp(a.maps[m].photons().data(), b.maps[m].photons().data(), a.maps[m].bytes()), 0)
        << mapName(m);
  }
}

// A scene of the repository (path from its root), loaded with its defaults.
std::unique_ptr<Scene> repositoryScene(const char* path) {
  return loadScene(std::string(HAZE_SOURCE_DIR) + path, {});
}

// Tracer settings of the photons wanted in each map (global, caustic, volume) and a seed.
PhotonTracerSettings wantedAndSeed(std::array<uint64_t, kMapKinds> wanted, uint64_t seed) {
  PhotonTracerSettings st;
  st.wanted = wanted;
  st.seed = seed;
  return st;
}

TEST(PhotonTracer, MapsAreIdenticalForAnyThreadCount) {
  auto loaded = repositoryScene("/scenes/smoky-cornell.xml");
  const Scene& scene = *loaded;
  const PhotonTracerSettings st = wantedAndSeed({20000, 1000, 30000}, 9);
  PhotonTracingResult a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = tracePhotons(scene, st);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    b = tracePhotons(scene, st);
  }
  expectSameMaps(a, b);
  EXPECT_GE(a.maps[kGlobalMap].size(), 20000u);
  EXPECT_GE(a.maps[kVolumeMap].size(), 30000u);
  // The Cornell box has no specular surface: the caustic map stays empty and tracing
  // gives up on it rather than running to the cap.
  EXPECT_EQ(a.maps[kCausticMap].size(), 0u);
  EXPECT_TRUE(a.capped);
  EXPECT_LT(a.emittedPaths, 200000u);
}

// Once only the caustic map is filling, paths end at their first diffuse or medium
// scattering (endUselessPaths): the maps are the same photon for photon, from fewer rays.
TEST(PhotonTracer, EndingUselessPathsLeavesTheMapsAsTheyWere) {
  auto loaded = repositoryScene("/tests/data/caustic.xml");
  const Scene& scene = *loaded;
  PhotonTracerSettings st = wantedAndSeed({300, 3000, 300}, 4);
  PhotonTracingResult res[2];
  uint64_t rays[2];
  for (int end = 0; end < 2; ++end) {
    st.endUselessPaths = end == 1;
    const uint64_t before = scene.accel.raysTraced();
    res[end] = tracePhotons(scene, st);
    rays[end] = scene.accel.raysTraced() - before;
  }
  const PhotonTracingResult &a = res[0], &b = res[1];
  expectSameMaps(a, b);
  for (int m = 0; m < kMapKinds; ++m) EXPECT_GE(a.maps[m].size(), st.wanted[m]) << mapName(m);
  EXPECT_EQ(a.emittedPaths, b.emittedPaths);
  // The glass sphere's map fills last, from many more paths than the others: a third of
  // the rays are saved (seed 4: 95810 against 141263).
  EXPECT_GT(a.paths[kCausticMap], 4 * std::max(a.paths[kGlobalMap], a.paths[kVolumeMap]));
  EXPECT_LT(double(rays[1]), 0.8 * double(rays[0])) << rays[1] << " of " << rays[0];
}

// A map that cannot fill within the cap while another goes on filling: it stops at a
// fiftieth of its count (the floor), and its power is divided by the paths it took its
// photons from, not by every path traced (which would darken it by their ratio).
TEST(PhotonTracer, AMapThatCannotFillKeepsTheFloorAndItsOwnPaths) {
  auto loaded = repositoryScene("/tests/data/caustic.xml");
  const Scene& scene = *loaded;
  PhotonTracerSettings st = wantedAndSeed({0, 100000, 40000}, 5);
  st.maxPaths = 300000;
  const PhotonTracingResult r = tracePhotons(scene, st);
  const PhotonMap& caustic = r.maps[kCausticMap];
  std::printf(
      "[ figures  ] caustic map %zu photons from %llu paths, volume %zu from %llu, "
      "%llu paths traced\n",
      caustic.size(), (unsigned long long)r.paths[kCausticMap], r.maps[kVolumeMap].size(),
      (unsigned long long)r.paths[kVolumeMap], (unsigned long long)r.emittedPaths);
  EXPECT_FALSE(r.full[kCausticMap]);
  EXPECT_TRUE(r.full[kVolumeMap]);
  EXPECT_TRUE(r.capped);
  EXPECT_GE(caustic.size(), 2000u);  // the floor, 100000 / 50
  EXPECT_LT(caustic.size(), 2200u);  // taken by whole paths: only the last one's extra
  EXPECT_LT(2 * r.paths[kCausticMap], r.emittedPaths);  // the volume map went on filling
  // The map is exactly the photons of paths [0, paths): the same paths traced one by one.
  PhotonEmitter emitter(scene);
  PhotonPathOutput out;
  double raw = 0, stored = 0;
  size_t count = 0;
  for (uint64_t i = 0; i < r.paths[kCausticMap]; ++i) {
    for (auto& v : out.photons) v.clear();
    emitter.tracePath(st, i, out);
    for (const Photon& p : out.photons[kCausticMap]) raw += p.power.g;
    count += out.photons[kCausticMap].size();
  }
  for (const Photon& p : caustic.photons()) stored += p.power.g;
  EXPECT_EQ(count, caustic.size());
  EXPECT_NEAR(stored * double(r.paths[kCausticMap]) / raw, 1.0, 1e-4);
}

}  // namespace
}  // namespace haze
