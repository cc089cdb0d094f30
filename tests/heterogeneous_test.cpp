// Heterogeneous media (issue 5, first part): .vol files, grid lookups, delta tracking
// and ratio tracking against closed forms, a constant grid against the homogeneous
// medium, bad volume files.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "integrators/photonmapper/photonmapper.h"
#include "integrators/render.h"
#include "integrators/volpath.h"
#include "io/image_compare.h"
#include "io/scene_loader.h"
#include "io/vol_io.h"
#include "loader_fixture.h"
#include "render_util.h"
#include "scene/medium.h"
#include "scene/smoke_sim.h"
#include "test_files.h"

namespace haze {
namespace {

GridData grid(int nx, int ny, int nz, int channels, const Bounds3& box,
              const std::function<float(int, int, int, int)>& f) {
  GridData d;
  d.nx = nx, d.ny = ny, d.nz = nz, d.channels = channels;
  d.box = box;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        for (int c = 0; c < channels; ++c) d.values.push_back(f(x, y, z, c));
  return d;
}

Bounds3 box(const Vec3& lo, const Vec3& hi) {
  Bounds3 b;
  b.expand(lo);
  b.expand(hi);
  return b;
}

class VolumeTest : public test::LoaderTest {};

TEST_F(VolumeTest, VolFileRoundTrip) {
  GridData d = grid(5, 4, 3, 3, box(Vec3(-1, 0, 2), Vec3(1, 3, 4)), [](int x, int y, int z, int c) {
    return float(x + 10 * y + 100 * z) + 0.25f * c;
  });
  std::string path = (dir_ / "g.vol").string();
  writeVol(path, d);
  GridData r = readVol(path, {"scene.xml", 7});
  EXPECT_EQ(r.nx, 5);
  EXPECT_EQ(r.ny, 4);
  EXPECT_EQ(r.nz, 3);
  EXPECT_EQ(r.channels, 3);
  EXPECT_EQ(r.box.lo, d.box.lo);
  EXPECT_EQ(r.box.hi, d.box.hi);
  ASSERT_EQ(r.values.size(), d.values.size());
  EXPECT_EQ(std::memcmp(r.values.data(), d.values.data(), 4 * d.values.size()), 0);
}

TEST_F(VolumeTest, TrilinearLookupInWorldSpace) {
  // Values linear in x, y, z are reproduced exactly by trilinear interpolation; the grid
  // is placed by toWorld; outside its box the volume is zero.
  GridData d = grid(4, 3, 5, 1, box(Vec3(0.0f), Vec3(1.0f)), [](int x, int y, int z, int) {
    return 1.0f + float(x) / 3 + 2.0f * float(y) / 2 + 3.0f * float(z) / 4;
  });
  GridVolume v(d, Transform::translate(Vec3(10, 0, 0)), "ramp");
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    Vec3 q(rng.next1D(), rng.next1D(), rng.next1D());
    float expected = 1.0f + q.x + 2.0f * q.y + 3.0f * q.z;
    EXPECT_NEAR(v.lookupFloat(q + Vec3(10, 0, 0)), expected, 1e-4f);
  }
  EXPECT_EQ(v.lookupFloat(Vec3(0.5f)), 0.0f);  // not translated: outside
  EXPECT_EQ(v.lookupFloat(Vec3(11.5f, 0.5f, 0.5f)), 0.0f);
  EXPECT_NEAR(v.maxFloat(), 7.0f, 1e-6f);
}

TEST(HeterogeneousMedium, ConstantGridDeltaTrackingIsExponential) {
  // A constant grid of density 2 (scale 1.5: sigma_t 3) over [-1, 1]^3, a ray from the
  // centre: free-flight distances below 1 follow sigma_t exp(-sigma_t t); beyond, the
  // flight leaves the grid (probability exp(-3)).
  auto density = std::make_shared<GridVolume>(
      grid(4, 4, 4, 1, box(Vec3(-1.0f), Vec3(1.0f)), [](int, int, int, int) { return 2.0f; }),
      Transform(), "const");
  HeterogeneousMedium m(density, std::make_shared<ConstVolume>(Color(0.8f, 0.6f, 0.4f)), 1.5f);
  Rng rng(7);
  const int n = 40000;
  std::vector<double> ts;
  int escaped = 0;
  for (int i = 0; i < n; ++i) {
    MediumSample s = m.sampleDistance({Vec3(0.0f), Vec3(0, 0, 1)}, kInfinity, rng);
    if (!s.scattered) {
      ++escaped;
      EXPECT_EQ(s.weight, Color(1.0f));
      continue;
    }
    EXPECT_EQ(s.weight, Color(0.8f, 0.6f, 0.4f));  // the albedo
    ts.push_back(s.t);
  }
  std::sort(ts.begin(), ts.end());
  double dmax = 0, norm = 1 - std::exp(-3.0);
  for (size_t i = 0; i < ts.size(); ++i) {
    double f = (1 - std::exp(-3.0 * ts[i])) / norm;
    dmax = std::max({dmax, f - double(i) / ts.size(), double(i + 1) / ts.size() - f});
  }
  EXPECT_LT(dmax, 1.95 / std::sqrt(double(ts.size())));
  double pEsc = std::exp(-3.0);
  EXPECT_NEAR(double(escaped) / n, pEsc, 4 * std::sqrt(pEsc * (1 - pEsc) / n));
}

class Ramp : public ::testing::TestWithParam<int> {};

TEST_P(Ramp, RatioTrackingThroughARampMatchesBeerLambert) {
  // Density rising linearly along z over [0, 1]^3 from 0 to 4: along z from z = 0 to d,
  // the optical depth is 2 d^2 (scale 1); at d = 1 the transmittance is exp(-2). With
  // one majorant for the grid and with a majorant grid of 8^3 cells.
  auto density = std::make_shared<GridVolume>(
      grid(2, 2, 9, 1, box(Vec3(0.0f), Vec3(1.0f)),
           [](int, int, int z, int) { return 4.0f * float(z) / 8.0f; }),
      Transform(), "ramp");
  HeterogeneousMedium m(density, std::make_shared<ConstVolume>(Color(1.0f)), 1.0f, GetParam());
  for (float d : {0.3f, 0.7f, 1.0f, 2.0f}) {
    Rng rng(uint64_t(d * 100));
    const int n = 20000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      double t = m.transmittance({Vec3(0.5f, 0.5f, 0.0f), Vec3(0, 0, 1)}, d, rng).g;
      sum += t;
      sum2 += t * t;
    }
    double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    float dd = std::min(d, 1.0f);
    double expected = std::exp(-2.0 * dd * dd);
    EXPECT_NEAR(mean, expected, 4 * se + 1e-6) << "d = " << d;
  }
  EXPECT_GE(m.maxSigmaT(), 4.0f);  // the majorant bounds the density
  // Delta tracking from z = 0 along z: P(no collision before 1) = exp(-2).
  Rng rng(77);
  const int n = 40000;
  int passed = 0;
  for (int i = 0; i < n; ++i)
    passed += !m.sampleDistance({Vec3(0.5f, 0.5f, 0.0f), Vec3(0, 0, 1)}, kInfinity, rng).scattered;
  double p = std::exp(-2.0);
  EXPECT_NEAR(double(passed) / n, p, 4 * std::sqrt(p * (1 - p) / n));
}
INSTANTIATE_TEST_SUITE_P(MajorantCells, Ramp, ::testing::Values(1, 8));

TEST(HeterogeneousMedium, ColouredRampTracksEveryChannel) {
  // The ramp with channel densities (1, 0.25, 0.5) times 4 z (Mitsuba 3's RGB sigma_t):
  // along z from 0 to 1 the optical depths are 2 k_c. Ratio tracking gives each
  // channel's transmittance; delta tracking by hero c passes with probability exp(-2 k_c)
  // (null collisions against the grey majorant, which bounds every channel); and the
  // one-sample MIS over heroes, f / mean(pdf) (Medium::sampleDistance), estimates every
  // channel's transmittance at once.
  const Color k(1.0f, 0.25f, 0.5f);
  auto density = std::make_shared<GridVolume>(
      grid(2, 2, 9, 3, box(Vec3(0.0f), Vec3(1.0f)),
           [&](int, int, int z, int c) { return k[c] * 4.0f * float(z) / 8.0f; }),
      Transform(), "coloured ramp");
  HeterogeneousMedium m(density, std::make_shared<ConstVolume>(Color(1.0f)), 1.0f, 4);
  const Ray ray{Vec3(0.5f, 0.5f, 0.0f), Vec3(0, 0, 1), kInfinity};
  Rng rng(5);
  const int n = 40000;
  double tr[3] = {}, tr2[3] = {}, mis[3] = {}, mis2[3] = {};
  int passed[3] = {};
  for (int i = 0; i < n; ++i) {
    Color t = m.transmittance(ray, 1.0f, rng);
    MediumSample ms = m.sampleDistance(ray, kInfinity, rng);
    Color w = ms.scattered ? Color(0.0f) : ms.weight;
    for (int c = 0; c < 3; ++c) {
      tr[c] += t[c], tr2[c] += double(t[c]) * t[c];
      mis[c] += w[c], mis2[c] += double(w[c]) * w[c];
      passed[c] += !m.sampleFlight(ray, kInfinity, c, rng).scattered;
    }
  }
  for (int c = 0; c < 3; ++c) {
    double expected = std::exp(-2.0 * k[c]);
    auto se = [&](double s, double s2) {
      return std::sqrt(std::max(0.0, s2 / n - s * s / n / n) / n);
    };
    EXPECT_NEAR(tr[c] / n, expected, 4 * se(tr[c], tr2[c]) + 1e-6) << c;
    EXPECT_NEAR(mis[c] / n, expected, 4 * se(mis[c], mis2[c]) + 1e-6) << c;
    EXPECT_NEAR(double(passed[c]) / n, expected, 4 * std::sqrt(expected * (1 - expected) / n)) << c;
  }
  EXPECT_NEAR(m.maxSigmaT(), 4.0f, 1e-5f);  // the densest channel's
}

TEST(HeterogeneousMedium, MajorantGridNeverUnderestimates) {
  // A random coloured density grid placed by a rotation and a scale: at random points in
  // its bounds no channel's density exceeds the majorant of the cell holding the point.
  Rng rng(91);
  auto density = std::make_shared<GridVolume>(
      grid(17, 9, 12, 3, box(Vec3(-1, -0.5f, 0), Vec3(1, 0.5f, 2)),
           [&](int, int, int, int) { return rng.next1D() < 0.3f ? 0.0f : 5.0f * rng.next1D(); }),
      Transform::rotate(Vec3(1, 1, 0), 30.0f) * Transform::scale(Vec3(1.5f, 1, 0.7f)), "random");
  HeterogeneousMedium m(density, std::make_shared<ConstVolume>(Color(1.0f)), 2.0f, 6);
  Bounds3 b = density->bounds();
  int below = 0, inside = 0;
  double sumRatio = 0, sumGlobal = 0;
  for (int i = 0; i < 200000; ++i) {
    Vec3 p = b.lo + (b.hi - b.lo) * Vec3(rng.next1D(), rng.next1D(), rng.next1D());
    float st = m.sigmaT(p).maxValue(), maj = m.majorantAt(p);
    below += st > maj * (1 + 1e-5f) + 1e-6f;
    if (st > 0) {
      ++inside;
      sumRatio += st / maj;
      sumGlobal += st / m.maxSigmaT();
    }
  }
  EXPECT_EQ(below, 0);
  EXPECT_GT(inside, 1000);
  std::printf(
      "[ figures  ] majorant grid 6^3: mean sigma_t / majorant inside %.3f (global "
      "majorant: %.3f)\n",
      sumRatio / inside, sumGlobal / inside);
}

class ConstantGrid : public VolumeTest, public ::testing::WithParamInterface<Color> {};

TEST_P(ConstantGrid, RendersLikeTheHomogeneousMedium) {
  // The Smoky Cornell Box's smoke as a grid of constant density (0.5 grey, or coloured:
  // a 3-channel grid, null collisions for the thinner channels) and albedo (0.84, 0.8,
  // 0.74) filling the box, against the homogeneous medium of the same coefficients: the
  // image means agree within their standard errors. Light sampling, phase sampling and
  // their MIS all meet the medium.
  const Color st = GetParam();
  const bool grey = st.r == st.g && st.g == st.b;
  std::string vol = (dir_ / "const.vol").string();
  writeVol(vol, grid(3, 3, 3, grey ? 1 : 3, box(Vec3(-1.0f), Vec3(1.0f)),
                     [&](int, int, int, int c) { return grey ? st.r : st[c]; }));
  auto sceneWith = [&](const std::string& medium) {
    return std::string(R"(<medium id="smoke" )") + medium + R"(</medium>
<sensor type="perspective"><float name="fov" value="39.3"/>
  <transform name="toWorld"><lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/></transform>
  <sampler type="independent"><integer name="sampleCount" value="256"/></sampler>
  <film type="hdrfilm"><integer name="width" value="12"/><integer name="height" value="12"/>
  <rfilter type="box"/></film></sensor>
<shape type="rectangle"><transform name="toWorld"><rotate x="1" angle="-90"/><translate y="-1"/></transform>
  <bsdf type="diffuse"/></shape>
<shape type="rectangle"><transform name="toWorld"><scale value="0.3"/><rotate x="1" angle="90"/><translate y="0.99"/></transform>
  <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>
<shape type="cube"><transform name="toWorld"><scale value="0.998"/></transform><ref name="interior" id="smoke"/></shape>)";
  };
  std::string het = scene(sceneWith(R"(type="heterogeneous">
  <volume type="gridvolume" name="density"><string name="filename" value="const.vol"/></volume>
  <volume type="constvolume" name="albedo"><rgb name="value" value="0.84, 0.8, 0.74"/></volume>)"),
                          "het.xml");
  std::string hom = scene(sceneWith(fmt::format(R"(type="homogeneous">
  <rgb name="sigmaT" value="{}, {}, {}"/><rgb name="albedo" value="0.84, 0.8, 0.74"/>)",
                                                st.r, st.g, st.b)),
                          "hom.xml");
  VolPathIntegrator vp(Properties("integrator", "volpath", {}));
  test::PixelStats avg[2];
  int k = 0;
  for (const std::string& path : {het, hom}) {
    auto s = loadScene(path, {});
    avg[k] = test::renderStats(*s, vp, 4096, 11 + uint64_t(k)).average();
    ++k;
  }
  double mean[2][3] = {};
  for (int c = 0; c < 3; ++c) {
    mean[0][c] = avg[0].mean[c], mean[1][c] = avg[1].mean[c];
    EXPECT_NEAR(avg[0].mean[c], avg[1].mean[c], 4 * std::hypot(avg[0].stdErr[c], avg[1].stdErr[c]))
        << "channel " << c;
  }
  for (int c = 0; c < 3; ++c)
    std::printf("[ figures  ] constant grid %.5f +- %.5f, homogeneous %.5f +- %.5f (channel %d)\n",
                mean[0][c], avg[0].stdErr[c], mean[1][c], avg[1].stdErr[c], c);
}
INSTANTIATE_TEST_SUITE_P(Density, ConstantGrid,
                         ::testing::Values(Color(0.5f), Color(0.9f, 0.3f, 1.6f)),
                         [](const auto& info) { return info.index == 0 ? "Grey" : "Coloured"; });

TEST_F(VolumeTest, ColouredGridFurnaceRendersOne) {
  // A white furnace of a varying coloured density (up to 8 in red, 1 in green), albedo
  // 1, in a sphere under a constant environment of 1: every channel renders 1.
  std::string vol = (dir_ / "colour.vol").string();
  writeVol(vol, grid(9, 9, 9, 3, box(Vec3(-1.0f), Vec3(1.0f)), [](int x, int y, int z, int c) {
             float v = float((x * 7 + y * 3 + z * 5) % 9) / 8.0f;
             return (c == 0 ? 8.0f : c == 1 ? 1.0f : 3.0f) * v;
           }));
  auto s = loadScene(scene(test::furnaceXml(R"(<medium type="heterogeneous" id="m">
  <volume type="gridvolume" name="density"><string name="filename" value="colour.vol"/></volume>
  <phase type="hg"><float name="g" value="0.4"/></phase></medium>)",
                                            8)),
                     {});
  VolPathIntegrator vp(Properties("integrator", "volpath", {}));
  test::PixelStats avg = test::renderStats(*s, vp, 256, 21).average();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(avg.mean[c], 1.0, 4 * avg.stdErr[c]) << c;
  std::printf("[ figures  ] coloured grid furnace: %.4f %.4f %.4f (se %.4f %.4f %.4f)\n",
              avg.mean[0], avg.mean[1], avg.mean[2], avg.stdErr[0], avg.stdErr[1], avg.stdErr[2]);
}

TEST_F(VolumeTest, ConstantDensityRendersLikeHomogeneousWithEveryPhotonEstimate) {
  // The Smoky Cornell Box with its smoke as a heterogeneous medium of constant density
  // against the homogeneous original (grey sigma_t 0.5, the same albedo), with the march,
  // the beam estimate and photon beams. Without a bias, E[relMSE(het, hom)] is the sum of the two
  // images' variances, which half the relMSE between two renders of each (different
  // seeds) estimates; the heterogeneous images are noisier (ratio tracking's
  // transmittance estimates are 0 or 1 at constant density). Margin 1.5 on the means of
  // three groups.
  std::string src = test::slurp(std::string(HAZE_SOURCE_DIR) + "/scenes/smoky-cornell.xml");
  std::string hom = src;
  auto replace = [](std::string& s, const std::string& a, const std::string& b) {
    size_t pos = s.find(a);
    ASSERT_NE(pos, std::string::npos) << a;
    s.replace(pos, a.size(), b);
  };
  replace(hom, R"(<rgb name="sigmaS" value="0.42, 0.40, 0.37"/>)",
          R"(<rgb name="sigmaT" value="0.5"/>)");
  replace(hom, R"(<rgb name="sigmaA" value="0.08, 0.10, 0.12"/>)",
          R"(<rgb name="albedo" value="0.84, 0.8, 0.74"/>)");
  std::string het = src;
  replace(het, R"(<medium type="homogeneous" id="smoke">
    <rgb name="sigmaS" value="0.42, 0.40, 0.37"/>
    <rgb name="sigmaA" value="0.08, 0.10, 0.12"/>)",
          R"(<medium type="heterogeneous" id="smoke">
    <volume type="constvolume" name="density"><float name="value" value="0.5"/></volume>
    <volume type="constvolume" name="albedo"><rgb name="value" value="0.84, 0.8, 0.74"/></volume>)");
  std::string homPath = write("hom.xml", hom), hetPath = write("het.xml", het);
  auto homScene = loadScene(homPath, {{"res", "20"}});
  auto hetScene = loadScene(hetPath, {{"res", "20"}});
  for (const char* estimate : {"march", "beam", "beams"}) {
    PhotonMapperSettings p;
    p.volumeEstimate = estimate;
    p.volumePhotons = p.globalPhotons = 50000;
    p.beamPhotons = 5000;  // photon beams: the beams' transmittance by ratio tracking
    auto renderWith = [&](const Scene& s, uint64_t seed) {
      PhotonMapperIntegrator pm(p);
      return render(s, pm, 32, seed);
    };
    // Three groups of four renders, pooled: one group's ratio of the two swings with the
    // few pixels that dominate a relMSE (0.63 to 1.78 over three groups for the march with
    // k 10, 0.79 to 1.04 with k 120).
    double diff = 0, expected = 0;
    for (uint64_t group : {0, 10, 20}) {
      Image a = renderWith(*homScene, group + 1), b = renderWith(*homScene, group + 2);
      Image h = renderWith(*hetScene, group + 3), h2 = renderWith(*hetScene, group + 4);
      double noiseHom = compareImages(a, b, nullptr).relMse;
      double noiseHet = compareImages(h, h2, nullptr).relMse;
      diff += compareImages(h, a, nullptr).relMse / 3;
      expected += 0.5 * (noiseHom + noiseHet) / 3;
    }
    std::printf(
        "[ figures  ] %s: relMSE heterogeneous vs homogeneous %.5f, expected from the "
        "noise alone %.5f\n",
        estimate, diff, expected);
    EXPECT_LT(diff, 1.5 * expected) << estimate;
  }
}

TEST(Smoke, PlumeRisesAndIsTheSameForAnyThreadCount) {
  SmokeSettings st;
  st.nx = st.nz = 16;
  st.ny = 24;
  st.steps = 30;
  GridData a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = simulateSmoke(st);
  }
  b = simulateSmoke(st);
  ASSERT_EQ(a.values.size(), size_t(16 * 24 * 16));
  EXPECT_EQ(std::memcmp(a.values.data(), b.values.data(), 4 * a.values.size()), 0);
  // Density is finite, >= 0, and its centre of mass rises with time.
  auto heightOfMass = [](const GridData& g) {
    double m = 0, my = 0;
    for (int z = 0; z < g.nz; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x) {
          float v = g.values[(size_t(z) * size_t(g.ny) + size_t(y)) * size_t(g.nx) + size_t(x)];
          EXPECT_TRUE(std::isfinite(v) && v >= 0);
          m += v;
          my += v * y;
        }
    return my / m;
  };
  st.steps = 10;
  double early = heightOfMass(simulateSmoke(st));
  double late = heightOfMass(a);
  std::printf("[ figures  ] smoke centre of mass: cell %.2f after 10 steps, %.2f after 30\n", early,
              late);
  EXPECT_GT(late, early + 1.0);
}

TEST(Smoke, PhotonMappedSmokeConvergesToVolPath) {
  // The rising smoke at 16x16: the march and the beam estimate approach a volpath
  // reference (4096 spp) as photons grow x4, x16.
  auto scene =
      loadScene(std::string(HAZE_SOURCE_DIR) + "/scenes/rising-smoke.xml", {{"res", "16"}});
  VolPathIntegrator vp(Properties("integrator", "volpath", {}));
  Image ref = render(*scene, vp, 4096, 1);
  for (const char* estimate : {"march", "beam"}) {
    double prev = 1e30;
    for (long long n : {8000LL, 32000LL, 128000LL}) {
      PhotonMapperSettings p;
      p.volumeEstimate = estimate;
      p.volumePhotons = p.globalPhotons = uint64_t(n);
      p.causticPhotons = 0;
      PhotonMapperIntegrator pm(p);
      ImageDiff d = compareImages(render(*scene, pm, 64, 2), ref, nullptr);
      std::printf(
          "[ figures  ] rising smoke, %s, %6lld photons per map: relMSE %.5f, mean bias "
          "%+.5f\n",
          estimate, n, d.relMse, d.meanBias);
      EXPECT_LT(d.relMse, prev) << estimate << " " << n;
      prev = d.relMse;
    }
  }
}

TEST_F(VolumeTest, BadVolFilesAreOneLineErrors) {
  auto volScene = [&](const std::string& file) { return densityFileScene("gridvolume", file); };
  GridData good =
      grid(2, 2, 2, 1, box(Vec3(0.0f), Vec3(1.0f)), [](int, int, int, int) { return 1.0f; });
  std::string path = (dir_ / "good.vol").string();
  writeVol(path, good);
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  auto variant = [&](const std::string& name, std::string b) {
    write(name, b);
    return name;
  };
  std::string magic = bytes, version = bytes, encoding = bytes, nan = bytes;
  magic[0] = 'X';
  version[3] = 2;
  encoding[4] = 2;
  float q = std::nanf("");
  std::memcpy(&nan[48 + 4], &q, 4);
  struct Case {
    std::string file, needle;
  } cases[] = {
      {variant("magic.vol", magic), "does not start with \"VOL\""},
      {variant("version.vol", version), "version 2"},
      {variant("encoding.vol", encoding), "encoding 2"},
      {variant("short.vol", bytes.substr(0, bytes.size() - 4)), "bytes, but its header"},
      {variant("header.vol", bytes.substr(0, 20)), "shorter than the 48-byte header"},
      {variant("nan.vol", nan), "is not finite"},
      {"missing.vol", "not found"},
  };
  for (const Case& c : cases) {
    std::string sc = volScene(c.file);
    expectError(sc, lineOf("filename"), {c.file, c.needle});
  }
  GridData negative = good;
  negative.values[3] = -0.5f;
  writeVol((dir_ / "negative.vol").string(), negative);
  std::string sc = volScene("negative.vol");
  expectError(sc, lineOf("heterogeneous"), {"density", "-0.5"});
}

}  // namespace
}  // namespace haze
