// The reference path tracer against closed forms (issue 2): white furnace, slab
// transmittance, the air-light integral, and single scattering in a lit cube.
#include "integrators/volpath.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "air_light.h"
#include "integrators/render.h"
#include "render_util.h"
#include "scene_builders.h"

namespace haze {
namespace {

using test::addMedium;
using test::addMediumBox;
using test::emptyScene;

std::unique_ptr<Integrator> volpath(int maxDepth = -1, int rrDepth = 5) {
  Properties p("integrator", "volpath", {});
  p.set("maxDepth", Properties::Kind::Integer, (long long)maxDepth, {});
  p.set("rrDepth", Properties::Kind::Integer, (long long)rrDepth, {});
  return std::make_unique<VolPathIntegrator>(p);
}

// Every pixel within kPixelSigma standard errors (a bound that a correct estimator
// exceeds with probability ~1e-7 per pixel-channel), and the image mean within 4.
constexpr float kPixelSigma = 5.5f;

void expectImageEquals(const test::StatImage& img, const std::function<Color(int, int)>& expected,
                       float relFloor = 1e-4f) {
  double sumDiff[3] = {0, 0, 0}, sumVar[3] = {0, 0, 0};
  int bad = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto& p = img.at(x, y);
      Color e = expected(x, y);
      for (int c = 0; c < 3; ++c) {
        float tol = kPixelSigma * p.stdErr[c] + relFloor * std::abs(e[c]);
        if (std::abs(p.mean[c] - e[c]) > tol && bad++ < 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": " << p.mean[c]
                        << " expected " << e[c] << " +- " << tol;
        sumDiff[c] += p.mean[c] - e[c];
        sumVar[c] += double(p.stdErr[c]) * p.stdErr[c];
      }
    }
  double n = double(img.width) * img.height;
  // The figures the closing note quotes: the image-mean relative error per channel and
  // the largest per-pixel deviation in standard errors.
  double relSum = 0, expSum = 0, worstSigma = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      Color e = expected(x, y);
      for (int c = 0; c < 3; ++c) {
        const auto& p = img.at(x, y);
        relSum += p.mean[c] - e[c];
        expSum += e[c];
        if (p.stdErr[c] > 0)
          worstSigma = std::max(worstSigma, double(std::abs(p.mean[c] - e[c]) / p.stdErr[c]));
      }
    }
  std::printf("[ figures  ] image-mean relative error %+.3e, worst pixel %.2f standard errors\n",
              relSum / expSum, worstSigma);
  for (int c = 0; c < 3; ++c) {
    double meanDiff = sumDiff[c] / n, se = std::sqrt(sumVar[c]) / n;
    EXPECT_LE(std::abs(meanDiff), 4.0 * se + 1e-6) << "image mean bias, channel " << c;
  }
  EXPECT_EQ(bad, 0);
}

// --- white furnace ---
// Russian roulette divides the throughput by q <= 0.95 at each survival, so in dense
// albedo-1 media a path's weight grows as 0.95^-k: unbiased but heavy-tailed, which
// makes the sample variance an unreliable error bar. Dense cases therefore run with
// roulette off (rrDepth beyond any path), the light ones with the default rrDepth 5.
struct FurnaceCase {
  float sigmaT;
  float g;
  int rrDepth;
};
class WhiteFurnace : public ::testing::TestWithParam<FurnaceCase> {};

TEST_P(WhiteFurnace, AlbedoOneMediumRendersOne) {
  auto [sigmaT, g, rrDepth] = GetParam();
  auto s = emptyScene(12, 12);
  auto m = addMedium(*s, Color(0.0f), Color(sigmaT), g);
  Shape sphere;
  sphere.kind = Shape::Kind::Sphere;
  sphere.type = "sphere";
  sphere.radius = 1.0f;
  sphere.interior = m.get();
  s->shapes.push_back(sphere);
  auto env = std::make_shared<ConstantEnvironment>(Color(1.0f));
  s->environment = env.get();
  s->lights.push_back(env);
  s->camera.emplace(Camera::Kind::Perspective, Transform::lookAt({0, 0, 4}, {0, 0, 0}, {0, 1, 0}),
                    12, 12, 35.0f, 0.01f, 1e4f);
  s->finalize();
  auto integ = volpath(-1, rrDepth);
  auto img = test::renderStats(*s, *integ, 256);
  expectImageEquals(img, [](int, int) { return Color(1.0f); });
  // The furnace is a strong test only if the medium is actually seen: the image must
  // have variance where the sphere is (a vacuum renders exactly 1 with no variance).
  EXPECT_GT(img.at(6, 6).stdErr.r, 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Densities, WhiteFurnace,
                         ::testing::Values(FurnaceCase{0.5f, 0.0f, 5}, FurnaceCase{3.0f, 0.0f, 5},
                                           FurnaceCase{3.0f, 0.7f, 1 << 20},
                                           FurnaceCase{8.0f, -0.3f, 1 << 20}));

// --- slab transmittance ---
TEST(VolPath, SlabTransmittanceIsBeerLambertPerChannel) {
  const float d = 0.8f;
  const Color sigmaT(0.5f, 1.5f, 3.0f);
  const Color Le(2.0f, 3.0f, 4.0f);
  auto s = emptyScene(8, 8);
  // Chromatic medium, some of it scattering (maxDepth 1 counts only unscattered light).
  auto m = addMedium(*s, sigmaT * 0.4f, sigmaT * 0.6f);
  TriangleMesh slab = makeCube();
  slab.applyTransform(Transform::scale({10, 10, d / 2}));
  addMediumBox(*s, slab, m.get());
  // Emitter at z = -2 facing +z, seen by an orthographic camera looking down -z.
  Shape light;
  light.type = "rectangle";
  light.mesh = makeRectangle();
  light.mesh.applyTransform(Transform::translate({0, 0, -2}) * Transform::scale({5, 5, 1}));
  static DiffuseBSDF black(Color(0.0f));
  light.bsdf = &black;
  s->shapes.push_back(light);
  s->camera.emplace(Camera::Kind::Orthographic, Transform::lookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0}),
                    8, 8, 0.0f, 0.01f, 1e4f);
  s->finalize();
  auto area = std::make_shared<AreaLight>(&s->shapes[1], Le);
  s->shapes[1].areaLight = area.get();
  s->lights.push_back(area);
  auto integ = volpath(1);
  auto img = test::renderStats(*s, *integ, 16384);
  Color expected = Le * exp(sigmaT * -d);
  expectImageEquals(img, [&](int, int) { return expected; });
}

// --- air light: point light in an infinite medium, single scattering (air_light.h) ---
TEST(VolPath, AirLightMatchesQuadrature) {
  test::AirLight air;
  auto integ = volpath(2);
  auto img = test::renderStats(*air.scene, *integ, 4096);
  expectImageEquals(
      img, [&](int x, int y) { return air.pixel(x, y); }, 2e-3f);
}

// --- single scattering in a cube lit from above ---
// Cube [-1,1]^3 of medium, directional light of irradiance E travelling along -y,
// orthographic camera on the +z axis looking along -z, so every camera ray crosses the
// cube along z at height y and sees light scattered by exactly 90 degrees. The light
// reaching (x, y, z) has crossed 1 - y of medium; the camera sees the point through
// 1 - z of it. Single scattering:
//   L(y) = integral_{-1}^{1} sigma_s p(90) E exp(-sigma_t (1 - y)) exp(-sigma_t (1 - z)) dz
//        = E sigma_s p(90) exp(-sigma_t (1 - y)) (1 - exp(-2 sigma_t)) / sigma_t.
// A pixel averages exp(-sigma_t (1 - y)) over its rows [y0, y1] (box filter):
//   (exp(-sigma_t (1 - y1)) - exp(-sigma_t (1 - y0))) / (sigma_t (y1 - y0)).
class OrthoCube : public ::testing::TestWithParam<float> {};

TEST_P(OrthoCube, SingleScatteringMatchesClosedForm) {
  const float g = GetParam();
  const Color sigmaS(0.8f, 0.5f, 0.3f), sigmaA(0.2f, 0.4f, 0.9f);
  const Color E(3.0f, 2.0f, 1.5f);
  const int N = 16;
  auto s = emptyScene(N, N);
  auto m = addMedium(*s, sigmaA, sigmaS, g);
  addMediumBox(*s, makeCube(), m.get());
  auto dl = std::make_shared<DirectionalLight>(Vec3(0, -1, 0), E);
  s->lights.push_back(dl);
  s->camera.emplace(Camera::Kind::Orthographic, Transform::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}),
                    N, N, 0.0f, 0.01f, 1e4f);
  s->finalize();
  auto integ = volpath(2);
  auto img = test::renderStats(*s, *integ, 512);
  const Color sigmaT = sigmaS + sigmaA;
  const float p90 = henyeyGreenstein(0.0f, g);
  expectImageEquals(
      img,
      [&](int, int y) {
        // Pixel row y covers world heights [y1, y0] from the top of the image down.
        double y0 = 1.0 - 2.0 * y / N, y1 = 1.0 - 2.0 * (y + 1) / N;
        Color L;
        for (int c = 0; c < 3; ++c) {
          double st = sigmaT[c];
          double avg = (std::exp(-st * (1 - y0)) - std::exp(-st * (1 - y1))) / (st * (y0 - y1));
          L[c] = float(E[c] * sigmaS[c] * p90 * avg * (1 - std::exp(-2 * st)) / st);
        }
        return L;
      },
      1e-3f);
}

INSTANTIATE_TEST_SUITE_P(Phase, OrthoCube, ::testing::Values(0.0f, 0.5f));

// --- determinism across thread counts ---
TEST(VolPath, ImageIsIdenticalForAnyThreadCount) {
  auto s = emptyScene(24, 16);
  auto m = addMedium(*s, Color(0.1f, 0.2f, 0.3f), Color(0.5f, 0.4f, 0.3f), 0.3f);
  addMediumBox(*s, makeCube(), m.get());
  auto pl = std::make_shared<PointLight>(Vec3(0.2f, 0.5f, 0.1f), Color(2.0f));
  pl->medium = m.get();
  s->lights.push_back(pl);
  s->camera.emplace(Camera::Kind::Perspective, Transform::lookAt({0, 0, 4}, {0, 0, 0}, {0, 1, 0}),
                    24, 16, 40.0f, 0.01f, 1e4f);
  s->finalize();
  auto integ = volpath();
  RenderOptions opt;
  opt.spp = 4;
  opt.seed = 7;
  Image a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    RenderStats st;
    a = render(*s, *integ, opt, st);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    RenderStats st;
    b = render(*s, *integ, opt, st);
  }
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  bool nonzero = false;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
    nonzero |= !a.pixels[i].isBlack();
  }
  EXPECT_TRUE(nonzero);
}

}  // namespace
}  // namespace haze
