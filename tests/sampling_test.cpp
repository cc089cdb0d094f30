// Statistical tests of the sampling warps (core/sampling.h) and the phase functions
// (scene/phase.h): chi-square goodness of fit of the samples against the densities,
// normalisation, moments and the direction convention.
#include "core/sampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "chi2.h"
#include "core/rng.h"
#include "scene/phase.h"

namespace haze {
namespace {

constexpr int kSamples = 1000000;

// Henyey-Greenstein in the cosine between the directions of travel, written out here
// independently of scene/phase.cpp.
double hgReference(double cosTravel, double g) {
  double d = 1.0 + g * g - 2.0 * g * cosTravel;
  return (1.0 - g * g) / (4.0 * M_PI * d * std::sqrt(d));
}

// --- the chi-square helper itself ---

TEST(Chi2Helper, GammaQMatchesClosedForms) {
  for (double x : {0.01, 0.5, 1.0, 2.5, 7.0, 30.0}) {
    EXPECT_NEAR(chi2::gammaQ(1.0, x), std::exp(-x), 1e-12 + 1e-10 * std::exp(-x));
    EXPECT_NEAR(chi2::gammaQ(0.5, x), std::erfc(std::sqrt(x)), 1e-12);
    EXPECT_NEAR(chi2::gammaQ(3.0, x), std::exp(-x) * (1 + x + 0.5 * x * x), 1e-12);
  }
  // Chi-square with 2 degrees of freedom: p = exp(-stat / 2).
  EXPECT_NEAR(chi2::pValue(9.21034, 2), 0.01, 1e-6);
  // Large dof: the statistic at its mean has p close to 1/2 (slightly less).
  double p = chi2::pValue(800, 800);
  EXPECT_GT(p, 0.45);
  EXPECT_LT(p, 0.5);
  // Known quantile: chi2(0.99; dof = 10) = 23.2093.
  EXPECT_NEAR(chi2::pValue(23.2093, 10), 0.01, 1e-5);
}

TEST(Chi2Helper, CubatureIntegratesSmoothAndDiscontinuousFunctions) {
  double smooth = chi2::integrate2D([](double x, double y) { return std::exp(x) * std::cos(y); }, 0,
                                    1, 0, 1, 1e-12);
  EXPECT_NEAR(smooth, (std::exp(1.0) - 1.0) * std::sin(1.0), 1e-10);
  double disk =
      chi2::integrate2D([](double x, double y) { return x * x + y * y <= 1.0 ? 1.0 : 0.0; }, -1, 1,
                        -1, 1, 1e-6, 2, 16);
  EXPECT_NEAR(disk, M_PI, 1e-5);
}

// The test has teeth: slightly wrong densities are rejected.
TEST(Chi2Helper, RejectsWrongDensities) {
  Rng rng(7);
  chi2::SphereTest cosine;
  for (int i = 0; i < kSamples; ++i) cosine.add(sampleCosineHemisphere(rng.next2D()));
  cosine.computeExpected([](const Vec3& w) { return w.z > 0 ? 1.0 / (2.0 * M_PI) : 0.0; });
  EXPECT_FALSE(cosine.run().passed()) << "cosine samples accepted as uniform";

  HenyeyGreenstein hg(0.3f);
  Vec3 wo(0, 0, 1);
  chi2::SphereTest t(20, 40, Frame(-wo));
  for (int i = 0; i < kSamples; ++i) t.add(hg.sample(wo, rng.next2D()).wi);
  t.computeExpected([&](const Vec3& w) { return hgReference(-dot(w, wo), 0.32); });
  EXPECT_FALSE(t.run().passed()) << "HG(0.3) samples accepted as HG(0.32)";
}

// --- warps ---

TEST(Sampling, UniformSphere) {
  Rng rng(1);
  chi2::SphereTest t;
  for (int i = 0; i < kSamples; ++i) {
    Vec3 w = sampleUniformSphere(rng.next2D());
    ASSERT_NEAR(length(w), 1.0f, 1e-5f);
    t.add(w);
  }
  EXPECT_FLOAT_EQ(uniformSpherePdf(), float(1.0 / (4.0 * M_PI)));
  t.computeExpected([](const Vec3&) { return 1.0 / (4.0 * M_PI); });
  EXPECT_NEAR(t.integral(), 1.0, 1e-6);
  chi2::expectPassed(t.run(), "uniform sphere");
}

TEST(Sampling, CosineHemisphere) {
  Rng rng(2);
  chi2::SphereTest t;
  for (int i = 0; i < kSamples; ++i) {
    Vec3 w = sampleCosineHemisphere(rng.next2D());
    ASSERT_NEAR(length(w), 1.0f, 1e-5f);
    ASSERT_GE(w.z, 0.0f);
    ASSERT_NEAR(cosineHemispherePdf(w.z), w.z / M_PI, 1e-6);
    t.add(w);
  }
  EXPECT_EQ(cosineHemispherePdf(-0.5f), 0.0f);
  t.computeExpected([](const Vec3& w) { return std::max(0.0, double(w.z)) / M_PI; });
  EXPECT_NEAR(t.integral(), 1.0, 1e-5);
  chi2::expectPassed(t.run(), "cosine hemisphere");
}

TEST(Sampling, UniformCone) {
  for (float cosMax : {0.95f, 0.5f, 0.0f, -0.5f}) {
    Rng rng(mixSeed(3, uint64_t(cosMax * 100 + 100)));
    double pdf = 1.0 / (2.0 * M_PI * (1.0 - double(cosMax)));
    EXPECT_NEAR(uniformConePdf(cosMax), pdf, 1e-5 * pdf);
    chi2::SphereTest t(Frame(), chi2::uniformEdges(cosMax, 1.0, 12), 30);
    for (int i = 0; i < kSamples; ++i) {
      Vec3 w = sampleUniformCone(rng.next2D(), cosMax);
      ASSERT_NEAR(length(w), 1.0f, 1e-5f);
      t.add(w);
    }
    t.computeExpected([&](const Vec3& w) { return w.z >= cosMax ? pdf : 0.0; });
    EXPECT_NEAR(t.integral(), 1.0, 1e-5);
    chi2::expectPassed(t.run(), "uniform cone cosMax=" + std::to_string(cosMax));
  }
}

TEST(Sampling, ConcentricDisk) {
  Rng rng(4);
  chi2::Grid g(chi2::uniformEdges(-1, 1, 20), chi2::uniformEdges(-1, 1, 20));
  for (int i = 0; i < kSamples; ++i) {
    Vec2 p = sampleConcentricDisk(rng.next2D());
    ASSERT_LE(p.x * p.x + p.y * p.y, 1.0f + 1e-5f);
    g.add(p.x, p.y);
  }
  g.computeExpected([](double x, double y) { return x * x + y * y <= 1.0 ? 1.0 / M_PI : 0.0; });
  EXPECT_NEAR(g.integral(), 1.0, 1e-4);
  chi2::expectPassed(g.run(), "concentric disk");
  // The centre and the corners of the square map to the centre and the rim.
  Vec2 c = sampleConcentricDisk({0.5f, 0.5f});
  EXPECT_EQ(c.x, 0.0f);
  EXPECT_EQ(c.y, 0.0f);
  Vec2 r = sampleConcentricDisk({1.0f, 0.5f});
  EXPECT_NEAR(r.x, 1.0f, 1e-6f);
  EXPECT_NEAR(r.y, 0.0f, 1e-6f);
}

TEST(Sampling, UniformTriangle) {
  Rng rng(5);
  chi2::Grid g(chi2::uniformEdges(0, 1, 20), chi2::uniformEdges(0, 1, 20));
  const Vec3 a(0.3f, -1, 2), b(2, 0.5f, -1), c(-1, 1, 0.5f);
  chi2::MeanEstimate mx, my, mz;
  for (int i = 0; i < kSamples; ++i) {
    Vec2 bc = sampleUniformTriangle(rng.next2D());
    ASSERT_GE(bc.x, 0.0f);
    ASSERT_GE(bc.y, 0.0f);
    ASSERT_LE(bc.x + bc.y, 1.0f + 1e-6f);
    g.add(bc.x, bc.y);
    Vec3 p = a * bc.x + b * bc.y + c * (1.0f - bc.x - bc.y);
    mx.add(p.x);
    my.add(p.y);
    mz.add(p.z);
  }
  g.computeExpected([](double x, double y) { return x + y <= 1.0 ? 2.0 : 0.0; });
  EXPECT_NEAR(g.integral(), 1.0, 1e-4);
  chi2::expectPassed(g.run(), "uniform triangle barycentrics");
  // Uniform points on the triangle have the centroid as their mean.
  Vec3 centroid = (a + b + c) / 3.0f;
  EXPECT_NEAR(mx.mean(), centroid.x, 4 * mx.standardError());
  EXPECT_NEAR(my.mean(), centroid.y, 4 * my.standardError());
  EXPECT_NEAR(mz.mean(), centroid.z, 4 * mz.standardError());
}

// --- phase functions ---

TEST(Phase, Isotropic) {
  IsotropicPhase phase;
  Rng rng(6);
  Vec3 wo = normalize(Vec3(0.3f, -0.5f, 0.8f));
  chi2::SphereTest t;
  for (int i = 0; i < kSamples; ++i) {
    PhaseSample s = phase.sample(wo, rng.next2D());
    ASSERT_NEAR(length(s.wi), 1.0f, 1e-5f);
    ASSERT_NEAR(s.pdf, phase.eval(wo, s.wi), 1e-4 * s.pdf);
    t.add(s.wi);
  }
  t.computeExpected([&](const Vec3& w) { return phase.eval(wo, w); });
  chi2::expectPassed(t.run(), "isotropic phase");
  EXPECT_NEAR(phase.eval(wo, wo), 1.0 / (4.0 * M_PI), 1e-7);
}

TEST(Phase, HenyeyGreensteinMatchesItsFormula) {
  for (float g : {-0.7f, 0.0f, 0.3f, 0.9f}) {
    HenyeyGreenstein phase(g);
    Vec3 wo = normalize(Vec3(1, -2, 0.5f));
    Rng rng(11);
    for (int i = 0; i < 1000; ++i) {
      Vec3 wi = sampleUniformSphere(rng.next2D());
      double ref = hgReference(-dot(wi, wo), g);
      ASSERT_NEAR(phase.eval(wo, wi), ref, 1e-4 * ref) << "g=" << g;
    }
  }
}

struct HgCase {
  float g;
  Vec3 wo;
};

TEST(Phase, HenyeyGreensteinSampling) {
  const std::vector<Vec3> wos = {normalize(Vec3(1, -2, 0.5f)), normalize(Vec3(-0.2f, 0.1f, -1))};
  int caseIndex = 0;
  for (float g : {-0.7f, 0.0f, 0.3f, 0.9f})
    for (const Vec3& wo : wos) {
      SCOPED_TRACE(fmt::format("g={} wo=({:.3f}, {:.3f}, {:.3f})", g, wo.x, wo.y, wo.z));
      HenyeyGreenstein phase(g);
      Rng rng(mixSeed(12, uint64_t(caseIndex++)));
      // Cells about the forward direction of travel (wi = -wo), finer where HG peaks.
      auto marginal = [&](double c) { return hgReference(c, g); };
      Frame frame(-wo);
      chi2::SphereTest t(frame, chi2::equalMassEdges(marginal, -1.0, 1.0, 24), 36, chi2::CosWarp{});
      chi2::MeanEstimate meanCos;
      int forward = 0, badPdf = 0;
      for (int i = 0; i < kSamples; ++i) {
        PhaseSample s = phase.sample(wo, rng.next2D());
        ASSERT_NEAR(length(s.wi), 1.0f, 1e-5f);
        float e = phase.eval(wo, s.wi);
        if (std::abs(s.pdf - e) > 1e-4f * e) ++badPdf;
        t.add(s.wi);
        meanCos.add(-dot(s.wi, wo));
        if (dot(s.wi, wo) < 0) ++forward;
      }
      EXPECT_EQ(badPdf, 0) << "sample().pdf differs from eval() for the sampled direction";
      t.computeExpected([&](const Vec3& w) { return phase.eval(wo, w); });
      chi2::expectPassed(t.run(), fmt::format("HG g={}", g));
      // The mean cosine between the directions of travel is g.
      EXPECT_NEAR(meanCos.mean(), g, 4 * meanCos.standardError());
      // Normalised over the sphere.
      double integral = chi2::integrateSphere([&](const Vec3& w) { return phase.eval(wo, w); },
                                              frame, chi2::equalMassEdges(marginal, -1, 1, 16));
      EXPECT_NEAR(integral, 1.0, 1e-3);
      // Sign convention: forward scattering (g > 0) keeps light going, so wi (toward
      // where light came from) lies opposite wo.
      double fracForward = double(forward) / kSamples;
      if (g == 0.9f) {
        EXPECT_GT(fracForward, 0.9);
      } else if (g == -0.7f) {
        EXPECT_LT(fracForward, 0.2);
      } else if (g == 0.0f) {
        EXPECT_NEAR(fracForward, 0.5, 4 * std::sqrt(0.25 / kSamples));
      }
    }
}

TEST(Phase, HenyeyGreensteinPeakDirection) {
  // The density peaks at wi = -wo for forward scattering, at wi = wo for back scattering.
  Vec3 wo = normalize(Vec3(0.2f, 0.4f, -0.9f));
  HenyeyGreenstein fwd(0.9f), back(-0.7f);
  EXPECT_GT(fwd.eval(wo, -wo), 100 * fwd.eval(wo, wo));
  EXPECT_GT(back.eval(wo, wo), 100 * back.eval(wo, -wo));
  EXPECT_NEAR(fwd.eval(wo, -wo), hgReference(1.0, 0.9), 1e-3 * hgReference(1.0, 0.9));
}

}  // namespace
}  // namespace haze
