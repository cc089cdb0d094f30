// The photon mapper (issue 3): the density estimates on hand-placed photons, the
// ray-marched estimate against the air-light closed form, convergence to the reference
// path tracer as photons grow, and determinism.
#include "integrators/photonmapper/photonmapper.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "air_light.h"
#include "chi2.h"
#include "integrators/render.h"
#include "integrators/volpath.h"
#include "io/image_compare.h"
#include "io/scene_loader.h"
#include "photons/estimate.h"
#include "render_util.h"

namespace haze {
namespace {

// A photon mapper of the default settings with the march's volume estimate (this file's
// tests are the march's; the default, the beam estimate, has beam_estimate_test), as
// `set` changes them.
template <class F>
std::unique_ptr<PhotonMapperIntegrator> photonMapper(F&& set) {
  PhotonMapperSettings s;
  s.volumeEstimate = "march";
  set(s);
  return std::make_unique<PhotonMapperIntegrator>(s);
}

// --- the estimates on hand-placed photons ---
TEST(PhotonEstimate, VolumeEstimateIsTheFormulaOnHandPlacedPhotons) {
  std::vector<Photon> ph;
  Rng rng(21);
  for (int i = 0; i < 40; ++i) {
    Vec3 p(rng.next1D() - 0.5f, rng.next1D() - 0.5f, rng.next1D() - 0.5f);
    Vec3 d = normalize(Vec3(rng.next1D() - 0.5f, rng.next1D() - 0.5f, rng.next1D() + 0.1f));
    ph.emplace_back(p, d, Color(rng.next1D(), rng.next1D(), rng.next1D()), 0);
  }
  std::vector<Photon> copy = ph;
  PhotonMap map(std::move(copy));
  map.build();
  HenyeyGreenstein hg(0.6f);
  const Vec3 x(0.05f, -0.02f, 0.1f), wo = normalize(Vec3(0.3f, 0.2f, 1.0f));
  const int k = 9;
  // By hand: sort by distance, the 9th defines r, the 8 closer ones count.
  std::vector<std::pair<float, size_t>> byDist;
  for (size_t i = 0; i < ph.size(); ++i) byDist.push_back({lengthSquared(ph[i].p - x), i});
  std::sort(byDist.begin(), byDist.end());
  double r2 = byDist[k - 1].first, r3 = r2 * std::sqrt(r2);
  Color expected(0.0f);
  for (int i = 0; i < k - 1; ++i) {
    const Photon& p = ph[byDist[size_t(i)].second];
    expected += p.power * hg.eval(wo, p.direction());
  }
  expected = expected * float(3.0 / (4.0 * M_PI * r3));
  KnnResult scratch;
  Color got = volumeRadianceEstimate(map, hg, x, wo, k, kInfinity, scratch);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-5f * expected[c]);

  // With a maximum radius holding fewer than k photons, all inside count and the volume
  // is the maximum radius's.
  float maxR = std::sqrt(byDist[4].first) * 1.0001f;
  expected = Color(0.0f);
  for (int i = 0; i < 5; ++i) {
    const Photon& p = ph[byDist[size_t(i)].second];
    expected += p.power * hg.eval(wo, p.direction());
  }
  expected = expected * float(3.0 / (4.0 * M_PI * maxR * maxR * maxR));
  got = volumeRadianceEstimate(map, hg, x, wo, k, maxR * maxR, scratch);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-4f * expected[c]);
}

TEST(PhotonEstimate, SurfaceEstimateIsTheFormulaOnHandPlacedPhotons) {
  // Photons on the plane z = 0, half arriving from above (counted), half from below
  // (another side of the surface: not counted). Diffuse reflectance 0.6: f_r = 0.6 / pi.
  std::vector<Photon> ph;
  Rng rng(22);
  for (int i = 0; i < 30; ++i) {
    Vec3 p(rng.next1D() - 0.5f, rng.next1D() - 0.5f, 0.0f);
    Vec3 d = normalize(Vec3(rng.next1D() - 0.5f, rng.next1D() - 0.5f, 0.5f));
    if (i % 2) d.z = -d.z;
    ph.emplace_back(p, d, Color(0.1f * float(i + 1)), 1);
  }
  std::vector<Photon> copy = ph;
  PhotonMap map(std::move(copy));
  map.build();
  DiffuseBSDF bsdf(Color(0.6f));
  Shape shape;
  shape.bsdf = &bsdf;
  SurfaceHit hit;
  hit.p = Vec3(0.02f, 0.01f, 0.0f);
  hit.ng = hit.ns = Vec3(0, 0, 1);
  hit.shape = &shape;
  Frame frame(hit.ns);
  const Vec3 wo = normalize(Vec3(0.2f, -0.1f, 1.0f));
  const int k = 11;
  std::vector<std::pair<float, size_t>> byDist;
  for (size_t i = 0; i < ph.size(); ++i) byDist.push_back({lengthSquared(ph[i].p - hit.p), i});
  std::sort(byDist.begin(), byDist.end());
  double r2 = byDist[k - 1].first, sum = 0;
  for (int i = 0; i < k - 1; ++i) {
    const Photon& p = ph[byDist[size_t(i)].second];
    if (p.direction().z > 0) sum += p.power.g * 0.6 / M_PI;
  }
  double expected = sum / (M_PI * r2);
  KnnResult scratch;
  Color got = surfaceRadianceEstimate(map, bsdf, {}, hit, frame, wo, k, kInfinity, scratch);
  EXPECT_GT(expected, 0);
  EXPECT_NEAR(got.g, expected, 1e-5 * expected);
}

// --- the march estimate against the air light's closed form ---
TEST(PhotonMapper, AirLightMarchConvergesToQuadrature) {
  // The error of the mean of four independent renders (photon maps of seeds 3 to 6): one
  // map's error swings with the few photons next to the point light, whose density is
  // singular there (0.033 to 0.071 at 256000 photons over seeds). k is fixed at Mitsuba's
  // 120, whose blur dominates at 4000 photons, so that the error falls with the photon
  // count alone. With the march's automatic k of 10 one render's error swings more (0.07
  // to 0.27 at 32000 photons over seeds 3 to 18), so these four seeds' mean need not fall
  // from 4000 to 32000; its bias is lower (the image mean over those 16 seeds: +3.7 % at
  // 32000 and -0.01 % at 256000, against +5.7 % and +1.4 % with 120).
  test::AirLight air;
  double prev = 1e30;
  for (long long n : {4000, 32000, 256000}) {
    // Single scattering: light -> one collision -> camera.
    auto pm = photonMapper([&](PhotonMapperSettings& s) {
      s.volumeLookupSize = 120;
      s.volumePhotons = n;
      s.globalPhotons = 0;
      s.causticPhotons = 0;
      s.maxDepth = 2;
    });
    auto [rel, bias] = air.errors(air.meanOfFourRenders(*pm));
    std::printf(
        "[ figures  ] air light, %6lld volume photons, mean of 4 renders: RMS relative error "
        "%.4f, image-mean relative error %+.4f\n",
        n, rel, bias);
    EXPECT_LT(rel, prev);
    prev = rel;
  }
  // Photon noise and kernel blur both fall with the radius.
  EXPECT_LT(prev, 0.05);
}

TEST(PhotonMapper, AirLightSampledSingleScatteringIsUnbiased) {
  // With volumeDirect "sampled" and single scattering only, every photon is direct and
  // left out: the march with light sampling at each step is then an unbiased estimate,
  // within its standard error of the closed form.
  test::AirLight air;
  auto pm = photonMapper([&](PhotonMapperSettings& s) {
    s.volumePhotons = 1000;
    s.globalPhotons = 0;
    s.causticPhotons = 0;
    s.maxDepth = 2;
    s.volumeDirect = "sampled";
  });
  auto img = test::renderStats(*air.scene, *pm, 1024, 4);
  EXPECT_EQ(pm->photons().maps[kVolumeMap].size(), 0u);
  int bad = 0;
  double worst = 0;
  for (int y = 0; y < air.H; ++y)
    for (int x = 0; x < air.W; ++x) {
      Color e = air.pixel(x, y);
      const auto& p = img.at(x, y);
      for (int c = 0; c < 3; ++c) {
        double z = std::abs(p.mean[c] - e[c]) / (p.stdErr[c] + 1e-3f * e[c]);
        worst = std::max(worst, z);
        if (z > 5.5 && bad++ < 5)
          ADD_FAILURE() << "pixel " << x << "," << y << " channel " << c << ": " << p.mean[c]
                        << " expected " << e[c] << " +- " << p.stdErr[c];
      }
    }
  std::printf(
      "[ figures  ] air light, sampled single scattering: worst pixel %.2f standard "
      "errors\n",
      worst);
  EXPECT_EQ(bad, 0);
}

// --- convergence to the reference path tracer ---
TEST(PhotonMapper, ConvergesToVolPathAsPhotonsGrow) {
  // The Smoky Cornell Box (chromatic homogeneous smoke, diffuse box, area light), 24x24.
  auto scene =
      loadScene(std::string(HAZE_SOURCE_DIR) + "/scenes/smoky-cornell.xml", {{"res", "24"}});
  Properties vp("integrator", "volpath", {});
  VolPathIntegrator volpath(vp);
  Image ref = render(*scene, volpath, 4096, 1);
  // k 120 (Mitsuba's), then the march's automatic k (10): the error falls with the photon
  // count for both; with 120 so does the image-mean bias, the kernel's blur. With 10 the
  // blur is smaller, and so is that bias at every count (measured -0.0042, -0.0036,
  // -0.0028 with 120, -0.0016, -0.0019, -0.0017 with 10, where the mean bias's own
  // noise is about 0.0005).
  std::vector<double> bias120;
  for (int k : {120, 0}) {
    double prev = 1e30, prevBias = 1e30;
    size_t i = 0;
    for (long long n : {16000, 64000, 256000}) {
      auto pm = photonMapper([&](PhotonMapperSettings& s) {
        s.volumePhotons = n;
        s.globalPhotons = n;
        s.volumeLookupSize = k;
      });
      Image img = render(*scene, *pm, 64, 2);
      ImageDiff d = compareImages(img, ref, nullptr);
      std::printf(
          "[ figures  ] k %3d, %6lld photons per map: relMSE %.5f, RMSE %.5f, mean bias %+.5f\n",
          k ? k : PhotonMapperSettings::kMarchLookupSize, n, d.relMse, d.rmse, d.meanBias);
      EXPECT_LT(d.relMse, prev);
      if (k == 120) {
        EXPECT_LT(std::abs(d.meanBias), prevBias);
        bias120.push_back(std::abs(d.meanBias));
      } else {
        EXPECT_LT(std::abs(d.meanBias), bias120[i]);
      }
      prev = d.relMse;
      prevBias = std::abs(d.meanBias);
      ++i;
    }
    // Measured relMSE 0.0041, 0.0022, 0.0019 (k 120) and 0.0040, 0.0022, 0.0018 (10) at
    // 16000, 64000, 256000 photons per map; what remains at the largest count is mostly
    // the sampling noise of both images.
    EXPECT_LT(prev, 0.0025);
  }
}

// Mean of the green channel over a pixel rectangle [x0, x1) x [y0, y1).
double regionMean(const Image& img, int x0, int x1, int y0, int y1) {
  double s = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) s += img.pixels[size_t(y) * size_t(img.width) + size_t(x)].g;
  return s / ((x1 - x0) * (y1 - y0));
}

TEST(PhotonMapper, CausticsThroughGlassAgreeWithVolPath) {
  // A glass sphere focuses an area light onto the floor through thin fog
  // (tests/data/caustic.xml, 32x32): the caustic comes from the caustic map, the light
  // focused into the fog from volume photons that passed the glass.
  auto scene = loadScene(std::string(HAZE_SOURCE_DIR) + "/tests/data/caustic.xml", {});
  Properties vp("integrator", "volpath", {});
  VolPathIntegrator volpath(vp);
  Image ref = render(*scene, volpath, 4096, 1);
  auto pm = photonMapper([&](PhotonMapperSettings& s) {
    s.volumePhotons = 100000;
    s.globalPhotons = 100000;
    s.causticPhotons = 100000;
  });
  Image img = render(*scene, *pm, 16, 2);
  size_t deep = 0;
  for (const Photon& p : pm->photons().maps[kCausticMap].photons()) deep += p.depth >= 1;
  EXPECT_EQ(deep, pm->photons().maps[kCausticMap].size()) << "a caustic photon came directly";
  ASSERT_GE(pm->photons().maps[kCausticMap].size(), 100000u);
  auto noCaustics = photonMapper([&](PhotonMapperSettings& s) {
    s.volumePhotons = 100000;
    s.globalPhotons = 100000;
    s.causticPhotons = 0;
  });
  Image dark = render(*scene, *noCaustics, 16, 2);
  // The caustic on the floor below the sphere.
  const int x0 = 13, x1 = 19, y0 = 17, y1 = 22;
  double r = regionMean(ref, x0, x1, y0, y1), c = regionMean(img, x0, x1, y0, y1);
  double without = regionMean(dark, x0, x1, y0, y1);
  ImageDiff d = compareImages(img, ref, nullptr);
  double refMean = regionMean(ref, 0, ref.width, 0, ref.height);
  std::printf(
      "[ figures  ] caustic region: photon map %.4f, volpath %.4f (%+.2f%%), without the "
      "caustic map %.4f; image relMSE %.5f, mean bias %+.2f%%\n",
      c, r, 100 * (c / r - 1), without, d.relMse, 100 * d.meanBias / refMean);
  EXPECT_NEAR(c / r, 1.0, 0.08);
  EXPECT_LT(without, 0.5 * r);
  EXPECT_LT(std::abs(d.meanBias), 0.03 * refMean);
}

// A sphere on a floor under a spot light in fog (16x16): camera paths continue through
// the glossy lobes, photons are stored only where there is a diffuse lobe and read
// through it. The photon mapper against volpath over the image and over the pixels that
// see the sphere; `photonsOnSphere` says whether the sphere's BSDF has a diffuse lobe.
void expectSphereInFogAgrees(const std::string& file, bool photonsOnSphere, const char* label) {
  auto scene = loadScene(std::string(HAZE_SOURCE_DIR) + "/tests/data/" + file, {{"res", "16"}});
  Properties vp("integrator", "volpath", {});
  VolPathIntegrator volpath(vp);
  test::StatImage ref = test::renderStats(*scene, volpath, 16384, 1);
  auto pm = photonMapper([&](PhotonMapperSettings& s) {
    s.volumePhotons = 100000;
    s.globalPhotons = 100000;
    s.causticPhotons = 0;
    s.glossySamples = 4;
  });
  // The photon map's error is correlated over the image (one photon set per render), so
  // its standard error comes from the spread of independent renders.
  std::vector<bool> seesSphere;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      SurfaceHit hit;
      Ray r = scene->camera->generateRay({x + 0.5f, y + 0.5f});
      seesSphere.push_back(scene->intersect(r, hit) && hit.shape->type == "sphere");
    }
  struct Region {
    double ref = 0, refVar = 0;
    chi2::MeanEstimate pm;
    int n = 0;
  } all, sphere;
  for (size_t i = 0; i < ref.px.size(); ++i)
    for (Region* r : {&all, seesSphere[i] ? &sphere : nullptr}) {
      if (!r) continue;
      r->ref += ref.px[i].mean.g;
      r->refVar += double(ref.px[i].stdErr.g) * ref.px[i].stdErr.g;
      ++r->n;
    }
  const int renders = 6;
  for (int k = 0; k < renders; ++k) {
    Image img = render(*scene, *pm, 16, 2 + uint64_t(k));
    double a = 0, b = 0;
    for (size_t i = 0; i < img.pixels.size(); ++i) {
      a += img.pixels[i].g;
      if (seesSphere[i]) b += img.pixels[i].g;
    }
    all.pm.add(a);
    sphere.pm.add(b);
    if (k > 0 || photonsOnSphere) continue;
    // No photon on the sphere (its BSDF has no diffuse lobe); the floor holds them all.
    const Vec3 centre(0, 0.7f, 0);
    size_t onSphere = 0, onFloor = 0;
    for (const Photon& p : pm->photons().maps[kGlobalMap].photons()) {
      onSphere += std::abs(length(p.p - centre) - 0.7f) < 1e-3f;
      onFloor += std::abs(p.p.y) < 1e-3f;
    }
    EXPECT_EQ(onSphere, 0u);
    EXPECT_EQ(onFloor, pm->photons().maps[kGlobalMap].size());
  }
  ASSERT_GT(sphere.n, 10);
  auto rel = [](const Region& r) { return r.pm.mean() / r.ref - 1.0; };
  auto sigma = [](const Region& r) {
    double se = r.pm.standardError();
    return std::sqrt(r.refVar + se * se) / r.ref;
  };
  std::printf(
      "[ figures  ] %s: photon map vs volpath, image mean %+.2f%% (standard error "
      "%.2f%%), the sphere's %d pixels %+.2f%% (%.2f%%)\n",
      label, 100 * rel(all), 100 * sigma(all), sphere.n, 100 * rel(sphere), 100 * sigma(sphere));
  // Within 4 standard errors, plus 2% for the density estimation's blur.
  EXPECT_LT(std::abs(rel(all)), 4 * sigma(all) + 0.02);
  EXPECT_LT(std::abs(rel(sphere)), 4 * sigma(sphere) + 0.02);
}

TEST(PhotonMapper, GlossySurfacesInFogAgreeWithVolPath) {
  // A rough gold sphere (GGX, alpha 0.2) on a rough plastic floor (tests/data/glossy_fog.xml).
  expectSphereInFogAgrees("glossy_fog.xml", false, "glossy fog");
}

TEST(PhotonMapper, PrincipledSurfacesInFogAgreeWithVolPath) {
  // Mitsuba 3's principled BSDF: a metallic, clearcoated, sheened sphere on a rough floor
  // (tests/data/principled_fog.xml); both have diffuse and glossy lobes.
  expectSphereInFogAgrees("principled_fog.xml", true, "principled fog");
}

// The samples a pass (passSamples): all those asked for (--spp, else the sampleCount) in
// one pass unless timed, 4 a pass under --time; both cut to the largest divisor of the
// samples asked for, so the passes render exactly those.
TEST(PhotonMapper, PassSamplesFollowTheBudgetAndDivideTheSamplesAskedFor) {
  auto scene =
      loadScene(std::string(HAZE_SOURCE_DIR) + "/scenes/smoky-cornell.xml", {{"spp", "64"}});
  auto perPass = [&](int passSamples, int spp, double time) {
    auto pm = photonMapper([&](PhotonMapperSettings& s) { s.passSamples = passSamples; });
    RenderOptions opt;
    opt.spp = spp;
    opt.timeLimit = time;
    return std::pair{samplesPerPass(*scene, *pm, opt), plannedPasses(*scene, *pm, opt)};
  };
  using P = std::pair<int, int64_t>;
  EXPECT_EQ(perPass(0, -1, -1), P(64, 1));  // the scene's sampleCount, one pass
  EXPECT_EQ(perPass(0, 6, -1), P(6, 1));    // --spp 6, one pass
  EXPECT_EQ(perPass(0, -1, 60), P(PhotonMapperSettings::kTimedPassSamples, -1));
  EXPECT_EQ(perPass(0, 6, 60), P(3, 2));  // timed, at most 6: 4 does not divide 6
  EXPECT_EQ(perPass(0, 1, 60), P(1, 1));  // (as a scene of sampleCount 1 under --time)
  EXPECT_EQ(perPass(4, -1, -1), P(4, 16));
  EXPECT_EQ(perPass(4, 7, -1), P(1, 7));
  EXPECT_EQ(perPass(100, 6, -1), P(6, 1));
  EXPECT_EQ(perPass(16, -1, 60), P(16, -1));
  EXPECT_EQ(perPass(3, -1, 60), P(2, -1));  // the largest divisor of 64 up to 3
}

TEST(PhotonMapper, ImageIsIdenticalForAnyThreadCount) {
  auto scene =
      loadScene(std::string(HAZE_SOURCE_DIR) + "/scenes/smoky-cornell.xml", {{"res", "16"}});
  auto pm = photonMapper([&](PhotonMapperSettings& s) {
    s.volumePhotons = 20000;
    s.globalPhotons = 20000;
  });
  Image a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = render(*scene, *pm, 4, 5);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    b = render(*scene, *pm, 4, 5);
  }
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << i;
}

}  // namespace
}  // namespace haze
