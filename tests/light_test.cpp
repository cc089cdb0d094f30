// Spot, point, environment and directional emitters (scene/light.h): emitted rays
// (origins, directions, weights) against their densities, and the flux against
// power().
#include "scene/light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "chi2.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "core/transform.h"
#include "geometry/mesh.h"
#include "geometry/shape.h"
#include "reference_geometry.h"

namespace haze {
namespace {

using namespace reftest;

constexpr int kSamples = 1000000;

TEST(SpotLight, FalloffIsLinearInAngle) {
  SpotLight spot(Transform(), Color(1.0f), 30.0f, 20.0f);
  auto fall = [&](double deg) { return spot.falloff(float(std::cos(deg * M_PI / 180.0))); };
  EXPECT_EQ(fall(0), 1.0f);
  EXPECT_EQ(fall(10), 1.0f);
  EXPECT_EQ(fall(19.9), 1.0f);
  EXPECT_NEAR(fall(22), 0.8, 1e-4);
  EXPECT_NEAR(fall(25), 0.5, 1e-4);
  EXPECT_NEAR(fall(29), 0.1, 1e-4);
  EXPECT_EQ(fall(30.1), 0.0f);
  EXPECT_EQ(fall(90), 0.0f);
  EXPECT_EQ(fall(180), 0.0f);
  EXPECT_NEAR(spot.cosCutoff(), std::cos(M_PI / 6), 1e-6);
}

TEST(SpotLight, EmissionMatchesConeAndPower) {
  const Color I(1.0f, 2.0f, 0.5f);
  const float cutoffDeg = 30, beamDeg = 20;
  Transform toWorld = Transform::translate({1, 2, 3}) * Transform::rotate({1, 1, 0}, 40.0f);
  SpotLight spot(toWorld, I, cutoffDeg, beamDeg);
  Vec3 p = toWorld.point({0, 0, 0}), axis = normalize(toWorld.vector({0, 0, 1}));
  double cosCut = spot.cosCutoff();
  // Closed form: 2 pi I [1 - (sin c - sin b) / (c - b)] for the linear falloff.
  double c = cutoffDeg * M_PI / 180, b = beamDeg * M_PI / 180;
  double closed = 2 * M_PI * (1 - (std::sin(c) - std::sin(b)) / (c - b));
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(spot.power()[ch], I[ch] * closed, 1e-4 * closed);

  Rng rng(101);
  chi2::SphereTest t(Frame(axis), chi2::uniformEdges(cosCut, 1.0, 12), 30);
  chi2::MeanEstimate flux[3];
  int badOrigin = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = spot.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    if (length(e.ray.o - p) > 1e-5f) ++badOrigin;
    t.add(e.ray.d);
    for (int ch = 0; ch < 3; ++ch) flux[ch].add(e.weight[ch]);
  }
  EXPECT_EQ(badOrigin, 0);
  double pdf = 1.0 / (2 * M_PI * (1 - cosCut));
  t.computeExpectedLocal([&](double cosT, double) { return cosT >= cosCut ? pdf : 0.0; });
  chi2::expectPassed(t.run(), "spot emission directions");
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(flux[ch].mean(), spot.power()[ch], 4 * flux[ch].standardError());

  // sampleLi: intensity times falloff over distance squared, toward the light.
  for (double deg : {0.0, 15.0, 25.0, 35.0}) {
    Frame f(axis);
    double th = deg * M_PI / 180;
    Vec3 dir = f.toWorld(Vec3(float(std::sin(th)), 0.0f, float(std::cos(th))));
    Vec3 ref = p + dir * 2.5f;
    LightSample s = spot.sampleLi(ref, rng.next2D(), rng.next1D());
    EXPECT_TRUE(s.delta);
    EXPECT_NEAR(s.dist, 2.5, 1e-5);
    EXPECT_LT(length(s.wi + dir), 1e-5f);
    double expected = I.g * spot.falloff(float(std::cos(th))) / (2.5 * 2.5);
    EXPECT_NEAR(s.Li.g, expected, 1e-5);
  }
}

// --- point light ---

TEST(PointLight, EmissionIsUniformAndCarriesThePower) {
  const Color I(2.0f, 1.0f, 0.5f);
  const Vec3 p(0.5f, -1, 2);
  PointLight light(p, I);
  Rng rng(111);
  chi2::SphereTest t;
  chi2::MeanEstimate flux;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = light.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    ASSERT_TRUE(e.ray.o == p);
    t.add(e.ray.d);
    flux.add(e.weight.r);
  }
  t.computeExpected([](const Vec3&) { return 1.0 / (4.0 * M_PI); });
  chi2::expectPassed(t.run(), "point emission directions");
  // N photons carry the power between them.
  EXPECT_NEAR(flux.mean() * kSamples, light.power().r * kSamples,
              1e-4 * light.power().r * kSamples);
  EXPECT_NEAR(light.power().r, 4 * M_PI * 2.0, 1e-5);
  Vec3 ref(1.5f, 1, 2);
  LightSample s = light.sampleLi(ref, {0.3f, 0.4f}, 0.5f);
  EXPECT_TRUE(s.delta);
  EXPECT_NEAR(s.dist, std::sqrt(5.0), 1e-5);
  EXPECT_NEAR(s.Li.r, 2.0 / 5.0, 1e-6);
  EXPECT_LT(length(s.wi - normalize(p - ref)), 1e-6f);
}

// --- infinite lights ---

Bounds3 testBounds() {
  Bounds3 b;
  b.expand(Vec3(-1, -2, 0));
  b.expand(Vec3(3, 1, 2));
  return b;
}

// Fraction of rays that hit a sphere (inside the scene bounds), in double precision.
bool hitsSphere(const Ray& ray, const D3& c, double rho) {
  return intersectSphere(c, rho, D3(ray.o), normalize(D3(ray.d))).has_value();
}

TEST(ConstantEnvironment, SampleLiIsUniform) {
  ConstantEnvironment env(Color(0.5f, 1.0f, 2.0f));
  env.preprocess(testBounds());
  Rng rng(121);
  chi2::SphereTest t;
  Vec3 ref(0.2f, 0.1f, 0.3f);
  for (int i = 0; i < kSamples; ++i) {
    LightSample s = env.sampleLi(ref, rng.next2D(), rng.next1D());
    ASSERT_NEAR(s.pdf, 1.0 / (4 * M_PI), 1e-7);
    ASSERT_NEAR(env.pdfLi(ref, s.wi, Vec3(), Vec3()), s.pdf, 1e-7);
    ASSERT_TRUE(s.Li == Color(0.5f, 1.0f, 2.0f));
    ASSERT_FALSE(s.delta);
    ASSERT_GE(s.dist, 1e20f);
    t.add(s.wi);
  }
  t.computeExpected([&](const Vec3& w) { return env.pdfLi(ref, w, Vec3(), Vec3()); });
  chi2::expectPassed(t.run(), "environment sampleLi");
  EXPECT_NEAR(t.integral(), 1.0, 1e-5);
}

TEST(ConstantEnvironment, EmissionCoversTheSceneWithThePower) {
  const Color L(0.5f, 1.0f, 2.0f);
  ConstantEnvironment env(L);
  Bounds3 b = testBounds();
  env.preprocess(b);
  D3 center(b.center());
  double R = b.boundingRadius();
  Rng rng(122);
  chi2::SphereTest t;
  chi2::MeanEstimate flux, hit;
  const D3 probe(0.5, -0.5, 1.2);
  const double rho = 0.4;
  double radius = 0;
  int badOrigin = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = env.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    t.add(e.ray.d);
    flux.add(e.weight.g);
    // Origins on a disk of the bounding sphere's radius, behind the scene, facing it.
    D3 o(e.ray.o), d = normalize(D3(e.ray.d));
    double along = dot(o - center, d);
    D3 lateral = (o - center) - d * along;
    if (i == 0) radius = -along;
    if (std::abs(along + radius) > 1e-4 * radius || length(lateral) > radius * (1 + 1e-5))
      ++badOrigin;
    hit.add(hitsSphere(e.ray, probe, rho) ? 1.0 : 0.0);
  }
  EXPECT_EQ(badOrigin, 0);
  EXPECT_GE(radius, R);
  t.computeExpected([](const Vec3&) { return 1.0 / (4 * M_PI); });
  chi2::expectPassed(t.run(), "environment emission directions");
  EXPECT_NEAR(flux.mean(), env.power().g, 1e-5 * env.power().g);
  EXPECT_NEAR(env.power().g, L.g * 4 * M_PI * M_PI * radius * radius, 1e-4 * env.power().g);
  // Flux into a sphere in uniform radiance L is pi L times its area.
  double expected = M_PI * L.g * 4 * M_PI * rho * rho;
  EXPECT_NEAR(hit.mean() * env.power().g, expected, 4 * hit.standardError() * env.power().g);
}

TEST(DirectionalLight, EmissionIsAParallelBeamOverTheScene) {
  const Vec3 dir = normalize(Vec3(1, -1, -2));
  const Color E(2.0f, 1.0f, 3.0f);
  DirectionalLight light(dir, E);
  Bounds3 b = testBounds();
  light.preprocess(b);
  D3 center(b.center()), d(dir);
  Frame f(dir);
  Rng rng(131);
  chi2::Grid disk(chi2::uniformEdges(-1, 1, 16), chi2::uniformEdges(-1, 1, 16));
  chi2::MeanEstimate hit;
  const D3 probe(2.0, -1.0, 0.5);
  const double rho = 0.5;
  double radius = 0;
  int bad = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = light.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    if (length(e.ray.d - dir) > 1e-6f) ++bad;
    D3 o(e.ray.o);
    double along = dot(o - center, d);
    if (i == 0) radius = -along;
    if (std::abs(along + radius) > 1e-4 * radius) ++bad;
    D3 lateral = (o - center) - d * along;
    disk.add(dot(lateral, D3(f.s)) / radius, dot(lateral, D3(f.t)) / radius);
    if (chi2::relDiff(e.weight.b, E.b * M_PI * radius * radius) > 1e-5) ++bad;
    hit.add(hitsSphere(e.ray, probe, rho) ? 1.0 : 0.0);
  }
  EXPECT_EQ(bad, 0) << "direction, origin plane or weight wrong";
  // The disk covers the bounds: every corner projects into it.
  EXPECT_GE(radius, b.boundingRadius());
  for (int k = 0; k < 8; ++k) {
    D3 corner(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z);
    D3 rel = corner - center;
    EXPECT_LE(length(rel - d * dot(rel, d)), radius);
  }
  disk.computeExpected([](double x, double y) { return x * x + y * y <= 1 ? 1 / M_PI : 0.0; });
  chi2::expectPassed(disk.run(), "directional emission origins");
  EXPECT_NEAR(light.power().b, E.b * M_PI * radius * radius, 1e-4 * light.power().b);
  // Flux through a sphere in a parallel beam of irradiance E is E times its cross-section.
  double expected = E.g * M_PI * rho * rho;
  EXPECT_NEAR(hit.mean() * light.power().g, expected, 4 * hit.standardError() * light.power().g);
  LightSample s = light.sampleLi(Vec3(0.1f), {0.5f, 0.5f}, 0.5f);
  EXPECT_TRUE(s.delta);
  EXPECT_LT(length(s.wi + dir), 1e-6f);
  EXPECT_TRUE(s.Li == E);
}

}  // namespace
}  // namespace haze
