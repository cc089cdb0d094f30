// The microfacet distributions (scene/microfacet.h): D's projected-area normalisation,
// the Smith Lambda against the visible-normal normalisation it implies, and chi-square
// tests of the visible-normal sampling of Beckmann and GGX, isotropic and anisotropic.
#include "scene/microfacet.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bsdf_util.h"
#include "chi2.h"
#include "core/rng.h"
#include "core/sampling.h"

namespace haze {
namespace {
using bsdftest::dirFromCos;
using Type = MicrofacetDistribution::Type;

struct Case {
  Type type;
  float au, av;
  std::string name() const {
    return fmt::format("{} {}x{}", type == Type::GGX ? "ggx" : "beckmann", au, av);
  }
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {{Type::Beckmann, 0.3f, 0.3f},  {Type::GGX, 0.3f, 0.3f},
                                      {Type::Beckmann, 0.15f, 0.6f}, {Type::GGX, 0.6f, 0.15f},
                                      {Type::Beckmann, 0.9f, 0.9f},  {Type::GGX, 0.08f, 0.08f}};
  return c;
}

// Polar cells of equal mass for a distribution of roughness alpha (uniform mixed in):
// fine where the normals concentrate.
std::vector<double> cosEdges(const MicrofacetDistribution& d, int n, double lo = 0.0) {
  double a = std::sqrt(double(d.alphaU()) * d.alphaV());
  auto density = [&](double c) {
    if (c <= 1e-6) return 0.0;
    double t2 = (1.0 - c * c) / (c * c);
    return std::exp(-t2 / (a * a)) / (c * c * c) + 1e-3;
  };
  return chi2::equalMassEdges(density, lo, 1.0, n, 0.7);
}

TEST(Microfacet, DistributionIsNormalisedOverProjectedArea) {
  for (const Case& c : cases()) {
    MicrofacetDistribution d(c.type, c.au, c.av);
    // integral of D(m) cos theta_m over the hemisphere = 1
    double I = chi2::integrateSphere([&](const Vec3& m) { return d.D(m) * std::max(0.0f, m.z); },
                                     Frame(), cosEdges(d, 24), 1e-7);
    EXPECT_NEAR(I, 1.0, 2e-4) << c.name();
  }
}

TEST(Microfacet, VisibleNormalsIntegrateToOne) {
  // The projected area of the visible microfacets is the projected area of the macro
  // surface: integral G1(w, m) max(0, w.m) D(m) dm = w.z. This holds only with the right
  // Lambda for the distribution.
  for (const Case& c : cases()) {
    MicrofacetDistribution d(c.type, c.au, c.av);
    for (double cosO : {1.0, 0.8, 0.4, 0.1}) {
      for (double phi : {0.0, 0.9, 2.0}) {
        Vec3 w = dirFromCos(cosO, phi);
        double I = chi2::integrateSphere([&](const Vec3& m) { return d.pdfVisible(w, m); }, Frame(),
                                         cosEdges(d, 24), 1e-7);
        EXPECT_NEAR(I, 1.0, 1e-3) << c.name() << " cos_o=" << cosO << " phi=" << phi;
      }
    }
  }
}

TEST(Microfacet, LambdaLimits) {
  for (Type t : {Type::Beckmann, Type::GGX}) {
    MicrofacetDistribution d(t, 0.5f, 0.5f);
    EXPECT_EQ(d.lambda(Vec3(0, 0, 1)), 0.0f);  // no masking at normal incidence
    // GGX's closed form: (sqrt(1 + a^2 tan^2) - 1) / 2
    Vec3 w = dirFromCos(0.5, 0.3);
    double tan2 = 3.0, s2 = 0.25 * tan2;
    if (t == Type::GGX) {
      EXPECT_NEAR(d.lambda(w), 0.5 * (std::sqrt(1.0 + s2) - 1.0), 1e-6);
    }
    // Beckmann's: (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)), a = 1 / (alpha tan)
    double a = 1.0 / std::sqrt(s2);
    if (t == Type::Beckmann) {
      EXPECT_NEAR(d.lambda(w),
                  0.5 * (std::erf(a) - 1.0) + std::exp(-a * a) / (2.0 * a * std::sqrt(M_PI)), 1e-6);
    }
    // Lambda grows toward grazing.
    EXPECT_GT(d.lambda(dirFromCos(0.05, 0)), d.lambda(dirFromCos(0.3, 0)));
    // G1 is zero on the back of a microfacet.
    EXPECT_EQ(d.G1(Vec3(0, 0, 1), normalize(Vec3(0, 0, -1))), 0.0f);
  }
}

TEST(Microfacet, VisibleNormalSamplingMatchesDensity) {
  int k = 0;
  for (const Case& c : cases()) {
    MicrofacetDistribution d(c.type, c.au, c.av);
    for (double cosO : {0.95, 0.5, 0.15}) {
      Vec3 w = dirFromCos(cosO, 0.4 + k);
      Rng rng(mixSeed(811, k++));
      chi2::SphereTest t(Frame(), cosEdges(d, 24), 36);
      int bad = 0;
      for (int i = 0; i < 400000; ++i) {
        Vec3 m = d.sampleVisible(w, rng.next2D());
        if (!(std::abs(length(m) - 1.0f) < 1e-4f) || m.z <= 0) ++bad;
        t.add(m);
      }
      EXPECT_EQ(bad, 0) << c.name() << ": normals not unit or below the surface";
      t.computeExpected([&](const Vec3& m) { return d.pdfVisible(w, m); });
      chi2::expectPassed(t.run(), fmt::format("{} visible normals, cos_o={}", c.name(), cosO));
    }
  }
}

TEST(Microfacet, ReflectAndRefract) {
  Vec3 m = normalize(Vec3(0.2f, -0.1f, 1.0f)), w = normalize(Vec3(0.5f, 0.3f, 0.8f));
  Vec3 r = reflectAbout(w, m);
  EXPECT_NEAR(dot(r, m), dot(w, m), 1e-6);
  EXPECT_NEAR(length(r), 1.0, 1e-6);
  Vec3 t;
  ASSERT_TRUE(refractThrough(w, m, 1.5f, t));
  // Snell about m: sin_t = sin_i / eta, on the other side, unit length.
  double ci = dot(w, m), ct = -dot(t, m);
  EXPECT_NEAR(std::sqrt(1 - ct * ct), std::sqrt(1 - ci * ci) / 1.5, 1e-5);
  EXPECT_GT(ct, 0);
  EXPECT_NEAR(length(t), 1.0, 1e-5);
  // Total internal reflection from the dense side at a grazing angle.
  EXPECT_FALSE(refractThrough(dirFromCos(0.2, 0), Vec3(0, 0, 1), 1.0f / 1.5f, t));
}

}  // namespace
}  // namespace haze
