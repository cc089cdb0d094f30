// Statistical and physical tests of the BSDFs (scene/bsdf.h) and the Fresnel equations
// (scene/fresnel.h): sampled directions against pdf() (chi-square), pdf and weight
// consistency, energy conservation, Snell's law, Fresnel splitting of delta lobes.
#include "scene/bsdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>

#include "bsdf_util.h"
#include "chi2.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "scene/fresnel.h"

namespace haze {
namespace {
using namespace bsdftest;

constexpr int kSamples = 1000000;
constexpr int kDeltaSamples = 100000;

// --- Fresnel ---

TEST(Fresnel, DielectricMatchesReference) {
  for (float eta : {1.5f, 1.33f, 2.4f, 1.0f / 1.5f})
    for (int i = -200; i <= 200; ++i) {
      float c = float(i) / 200.0f;
      float cosT = -1;
      float F = fresnelDielectric(c, eta, &cosT);
      ASSERT_NEAR(F, fresnelReference(c, eta), 2e-6) << "eta=" << eta << " cos=" << c;
      // cosThetaT is the refracted cosine: n_i sin_i = n_t sin_t.
      double ni = c >= 0 ? 1.0 : eta, nt = c >= 0 ? eta : 1.0;
      double sinT = ni / nt * std::sqrt(1.0 - double(c) * c);
      if (sinT < 1.0) {
        ASSERT_NEAR(cosT, std::sqrt(1.0 - sinT * sinT), 1e-5);
      }
    }
}

TEST(Fresnel, DielectricNormalIncidenceAndLimits) {
  for (float eta : {1.5f, 1.33f, 2.4f, 0.7f}) {
    double r0 = std::pow((eta - 1.0) / (eta + 1.0), 2.0);
    EXPECT_NEAR(fresnelDielectric(1.0f, eta), r0, 1e-6);
    EXPECT_NEAR(fresnelDielectric(-1.0f, eta), r0, 1e-6);   // same from inside
    EXPECT_NEAR(fresnelDielectric(1e-6f, eta), 1.0, 1e-4);  // grazing
  }
  EXPECT_EQ(fresnelDielectric(0.3f, 1.0f), 0.0f);  // index-matched
  // Total internal reflection beyond the critical angle, from inside.
  float eta = 1.5f, cosCrit = std::sqrt(1.0f - 1.0f / (eta * eta));
  EXPECT_EQ(fresnelDielectric(-(cosCrit - 0.01f), eta), 1.0f);
  EXPECT_LT(fresnelDielectric(-(cosCrit + 0.01f), eta), 1.0f);
  // Brewster's angle (tan = eta): the p-polarised part vanishes.
  double thB = std::atan(double(eta)), ci = std::cos(thB), ct = std::cos(M_PI / 2 - thB);
  double rs = (ci - eta * ct) / (ci + eta * ct);
  EXPECT_NEAR(fresnelDielectric(float(ci), eta), 0.5 * rs * rs, 1e-6);
}

TEST(Fresnel, TransmissionIsReciprocal) {
  // 1 - F is the same for the two directions of one refracted pair. (From cos 0.05 up:
  // nearer grazing, the float round trip through cos_t is too ill-conditioned.)
  for (float eta : {1.5f, 1.33f})
    for (int i = 5; i <= 100; ++i) {
      float ci = float(i) / 100.0f, ct = 0;
      float F = fresnelDielectric(ci, eta, &ct);
      float ciBack = 0;
      float Fback = fresnelDielectric(-ct, eta, &ciBack);
      EXPECT_NEAR(1.0f - F, 1.0f - Fback, 1e-5f) << "cos_i=" << ci;
      EXPECT_NEAR(ciBack, ci, 1e-4f);
      EXPECT_NEAR(fresnelDielectric(-ci, eta), fresnelDielectric(ci, 1.0f / eta), 1e-6f);
    }
}

TEST(Fresnel, ConductorMatchesReference) {
  const Color eta(0.143f, 0.374f, 1.442f), k(3.983f, 2.385f, 1.603f);  // gold-like
  for (int i = 0; i <= 100; ++i) {
    float c = float(i) / 100.0f;
    Color F = fresnelConductor(c, eta, k);
    for (int ch = 0; ch < 3; ++ch)
      ASSERT_NEAR(F[ch], conductorReference(c, eta[ch], k[ch]), 1e-5) << "cos=" << c;
  }
  // Normal incidence: ((eta - 1)^2 + k^2) / ((eta + 1)^2 + k^2) per channel.
  Color F0 = fresnelConductor(1.0f, eta, k);
  for (int ch = 0; ch < 3; ++ch) {
    double e = eta[ch], kk = k[ch];
    EXPECT_NEAR(F0[ch], ((e - 1) * (e - 1) + kk * kk) / ((e + 1) * (e + 1) + kk * kk), 1e-6);
  }
  // Grazing incidence reflects everything.
  expectColorNear(fresnelConductor(0.0f, eta, k), Color(1.0f), 1e-5);
  // k = 0 is a dielectric seen from the outside.
  for (int i = 1; i <= 20; ++i) {
    float c = float(i) / 20.0f;
    EXPECT_NEAR(fresnelConductor(c, Color(1.5f), Color(0.0f)).g, fresnelDielectric(c, 1.5f), 1e-5);
  }
}

TEST(Fresnel, DiffuseReflectance) {
  for (float eta : {1.5f, 1.33f}) {
    // Reference: 2 * integral F(mu) mu dmu with a fine double-precision rule.
    auto hemispherical = [](double e) {
      const int n = 200000;
      double s = 0;
      for (int i = 0; i < n; ++i) {
        double mu = (i + 0.5) / n;
        s += fresnelReference(mu, e) * mu;
      }
      return 2.0 * s / n;
    };
    double ext = hemispherical(eta), in = hemispherical(1.0 / eta);
    EXPECT_NEAR(fresnelDiffuseReflectance(eta), ext, 1e-4);
    EXPECT_NEAR(fresnelDiffuseReflectance(1.0f / eta), in, 1e-4);
    // Radiance invariance: what gets in from a uniform outside is eta^2 times what gets
    // out from a uniform inside, 1 - F_ext = eta^2 (1 - F_int).
    EXPECT_NEAR(1.0 - ext, eta * eta * (1.0 - in), 1e-4);
  }
}

// --- diffuse ---

TEST(DiffuseBSDF, SamplingMatchesPdfAndEnergy) {
  const Color R(0.8f, 0.5f, 0.2f);
  DiffuseBSDF bsdf(R);
  Vec3 wo = normalize(Vec3(0.3f, -0.2f, 0.8f));
  Rng rng(21);
  chi2::SphereTest t;
  chi2::MeanEstimate albedo[3];
  int bad = 0, failed = 0;
  for (int i = 0; i < kSamples; ++i) {
    BSDFSample s;
    if (!bsdf.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s)) {
      ++failed;
      t.addOther();
      for (auto& a : albedo) a.add(0);
      continue;
    }
    ASSERT_FALSE(s.delta);
    ASSERT_FALSE(s.transmitted);
    bad += sampleMismatches(bsdf, wo, s);
    t.add(s.wi);
    for (int c = 0; c < 3; ++c) albedo[c].add(s.weight[c]);
  }
  EXPECT_EQ(bad, 0) << "pdf or weight of sample() disagrees with pdf() / eval()";
  EXPECT_LE(failed, 10);
  t.computeExpected([&](const Vec3& w) { return bsdf.pdf(wo, w); });
  chi2::expectPassed(t.run(), "diffuse");
  EXPECT_NEAR(t.integral(), 1.0, 1e-4);
  // White furnace: the mean weight and the integral of eval are the reflectance.
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(albedo[c].mean(), R[c], 4 * albedo[c].standardError() + 1e-4);
    double I = chi2::integrateSphere(
        [&](const Vec3& w) { return bsdf.eval(wo, w, TransportMode::Radiance)[c]; });
    EXPECT_NEAR(I, R[c], 1e-4);
  }
  // One-sided, and reciprocal: f(wo, wi) = f(wi, wo).
  BSDFSample s;
  EXPECT_FALSE(bsdf.sample(flipZ(wo), {0.3f, 0.6f}, 0.5f, TransportMode::Radiance, s));
  EXPECT_TRUE(bsdf.eval(wo, Vec3(0, 0.6f, -0.8f), TransportMode::Radiance).isBlack());
  EXPECT_EQ(bsdf.pdf(flipZ(wo), Vec3(0, 0, 1)), 0.0f);
  Vec3 wi = normalize(Vec3(-0.5f, 0.1f, 0.3f));
  EXPECT_NEAR(bsdf.eval(wo, wi, TransportMode::Radiance).r / wi.z,
              bsdf.eval(wi, wo, TransportMode::Radiance).r / wo.z, 1e-6);
}

// --- plastic ---

struct PlasticStats {
  double deltaFraction = 0, pdfIntegral = 0;
  chi2::MeanEstimate albedo[3];
  Color evalIntegral, deltaWeight;
};

// Samples the plastic from wo: the delta (specular) samples go to the "other" cell, so
// the chi-square test also checks that the specular probability and the pdf of the
// diffuse lobe add up to one.
PlasticStats testPlastic(const PlasticBSDF& bsdf, const Vec3& wo, uint64_t seed, int n,
                         bool chiSquare) {
  PlasticStats st;
  Rng rng(seed);
  chi2::SphereTest t(Frame(), chi2::uniformEdges(-1, 1, 20), 40);
  int bad = 0, deltas = 0, failed = 0, badMirror = 0;
  for (int i = 0; i < n; ++i) {
    BSDFSample s;
    if (!bsdf.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s)) {
      ++failed;
      t.addOther();
      for (auto& a : st.albedo) a.add(0);
      continue;
    }
    EXPECT_FALSE(s.transmitted);
    for (int c = 0; c < 3; ++c) st.albedo[c].add(s.weight[c]);
    if (s.delta) {
      ++deltas;
      if (length(s.wi - mirror(wo)) > 1e-6f) ++badMirror;
      st.deltaWeight = s.weight;
      t.addOther();
      continue;
    }
    bad += sampleMismatches(bsdf, wo, s);
    t.add(s.wi);
  }
  EXPECT_EQ(bad, 0) << "pdf or weight of sample() disagrees with pdf() / eval()";
  EXPECT_EQ(badMirror, 0) << "specular sample not in the mirror direction";
  EXPECT_LE(failed, 10);
  st.deltaFraction = double(deltas) / n;
  auto pdf = [&](const Vec3& w) { return bsdf.pdf(wo, w); };
  st.pdfIntegral = chi2::integrateSphere(pdf);
  for (int c = 0; c < 3; ++c)
    st.evalIntegral[c] = float(chi2::integrateSphere(
        [&](const Vec3& w) { return bsdf.eval(wo, w, TransportMode::Radiance)[c]; }));
  if (chiSquare) {
    t.computeExpected(pdf);
    chi2::expectPassed(t.run(), "plastic");
  }
  return st;
}

TEST(PlasticBSDF, SamplingMatchesPdf) {
  const float eta = 1.49f;
  const Color kd(0.5f, 0.8f, 0.2f), ks(1.0f);
  for (bool nonlinear : {false, true}) {
    PlasticBSDF bsdf(eta, kd, ks, nonlinear);
    int k = 0;
    for (float cosO : {0.95f, 0.6f, 0.2f}) {
      SCOPED_TRACE(fmt::format("nonlinear={} cos_o={}", nonlinear, cosO));
      Vec3 wo = dirFromCos(cosO, 0.7 + k);
      // Chi-square for the linear variant (the sampling does not depend on it).
      PlasticStats st = testPlastic(bsdf, wo, mixSeed(31, k++, nonlinear), kSamples, !nonlinear);
      // Total probability: the delta fraction and the diffuse pdf's mass add to one.
      double p = 1.0 - st.pdfIntegral;
      EXPECT_NEAR(st.deltaFraction, p, 4 * std::sqrt(p * (1 - p) / kSamples) + 1e-5);
      // The specular weight times its probability is the Fresnel reflectance.
      double Fo = fresnelReference(cosO, eta);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(st.deltaWeight[c] * p, ks[c] * Fo, 2e-4);
      for (int c = 0; c < 3; ++c) {
        // E[weight] = specular Fresnel part + integral of the diffuse part.
        double expected = ks[c] * Fo + st.evalIntegral[c];
        EXPECT_NEAR(st.albedo[c].mean(), expected, 4 * st.albedo[c].standardError() + 1e-4);
        // Energy conservation.
        EXPECT_LE(st.albedo[c].mean(), 1.0 + 4 * st.albedo[c].standardError());
      }
    }
  }
}

TEST(PlasticBSDF, WhitePlasticConservesEnergyExactly) {
  // With a white base and a white coating nothing is absorbed: light the coating does
  // not reflect is scattered by the base until it leaves (Weidlich & Wilkie's model).
  for (bool nonlinear : {false, true}) {
    PlasticBSDF bsdf(1.5f, Color(1.0f), Color(1.0f), nonlinear);
    int k = 0;
    for (float cosO : {1.0f, 0.7f, 0.3f, 0.05f}) {
      SCOPED_TRACE(fmt::format("nonlinear={} cos_o={}", nonlinear, cosO));
      Vec3 wo = dirFromCos(cosO, 2.0 + k);
      PlasticStats st = testPlastic(bsdf, wo, mixSeed(32, k++, nonlinear), 200000, false);
      double Fo = fresnelReference(cosO, 1.5);
      EXPECT_NEAR(Fo + st.evalIntegral.g, 1.0, 2e-3);
      EXPECT_LE(st.albedo[1].mean(), 1.0 + 4 * st.albedo[1].standardError());
      EXPECT_NEAR(st.albedo[1].mean(), 1.0, 4 * st.albedo[1].standardError() + 2e-3);
    }
  }
}

TEST(PlasticBSDF, OneSidedAndReciprocal) {
  PlasticBSDF bsdf(1.5f, Color(0.5f), Color(1.0f), false);
  Vec3 wo = normalize(Vec3(0.3f, 0.1f, 0.6f)), wi = normalize(Vec3(-0.4f, 0.5f, 0.2f));
  BSDFSample s;
  EXPECT_FALSE(bsdf.sample(flipZ(wo), {0.2f, 0.3f}, 0.9f, TransportMode::Radiance, s));
  EXPECT_TRUE(bsdf.eval(wo, flipZ(wi), TransportMode::Radiance).isBlack());
  EXPECT_NEAR(bsdf.eval(wo, wi, TransportMode::Radiance).r / wi.z,
              bsdf.eval(wi, wo, TransportMode::Radiance).r / wo.z, 1e-6);
}

// --- smooth dielectric ---

TEST(DielectricBSDF, FresnelSplitSnellAndTotalInternalReflection) {
  const float eta = 1.5f;
  DielectricBSDF bsdf(eta, Color(1.0f), Color(1.0f));
  int k = 0;
  for (float side : {1.0f, -1.0f})
    for (float cosO : {1.0f, 0.9f, 0.6f, 0.3f, 0.1f, 0.02f}) {
      SCOPED_TRACE(fmt::format("side={} cos_o={}", side, cosO));
      Vec3 wo = dirFromCos(cosO, 0.4 + k);
      wo.z *= side;
      double F = fresnelReference(wo.z, eta);
      double ni = side > 0 ? 1.0 : eta, nt = side > 0 ? eta : 1.0;
      Rng rng(mixSeed(41, k++));
      int reflected = 0, badR = 0, badT = 0;
      chi2::MeanEstimate energy;
      for (int i = 0; i < kDeltaSamples; ++i) {
        BSDFSample s;
        ASSERT_TRUE(bsdf.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Importance, s));
        ASSERT_TRUE(s.delta);
        energy.add(s.weight.g);
        if (!s.transmitted) {
          ++reflected;
          if (length(s.wi - mirror(wo)) > 1e-6f || s.weight.g != 1.0f) ++badR;
          continue;
        }
        // Snell's law, the other side, a unit vector, in the plane of incidence.
        bool ok = std::abs(ni * sinTheta(wo) - nt * sinTheta(s.wi)) < 1e-5 && s.wi.z * wo.z < 0 &&
                  std::abs(length(s.wi) - 1.0f) < 1e-5f &&
                  std::abs(double(wo.x) * s.wi.y - double(wo.y) * s.wi.x) < 1e-6 &&
                  double(wo.x) * s.wi.x + double(wo.y) * s.wi.y <= 0;
        if (!ok) ++badT;
      }
      EXPECT_EQ(badR, 0) << "reflected direction or weight wrong";
      EXPECT_EQ(badT, 0) << "refracted direction violates Snell's law";
      double frac = double(reflected) / kDeltaSamples;
      EXPECT_NEAR(frac, F, 4 * std::sqrt(F * (1 - F) / kDeltaSamples) + 1e-5);
      // Importance (photons) passes through a clear interface without loss or gain.
      EXPECT_NEAR(energy.mean(), 1.0, 1e-6);
    }
  // Beyond the critical angle from inside, everything reflects.
  float cosCrit = std::sqrt(1.0f - 1.0f / (eta * eta));
  for (float cosO : {cosCrit * 0.98f, 0.5f, 0.1f}) {
    Vec3 wo = dirFromCos(cosO, 1.1);
    wo.z = -wo.z;
    Rng rng(42);
    for (int i = 0; i < 10000; ++i) {
      BSDFSample s;
      ASSERT_TRUE(bsdf.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s));
      ASSERT_FALSE(s.transmitted) << "refraction beyond the critical angle, cos=" << cosO;
      ASSERT_LT(length(s.wi - mirror(wo)), 1e-6f);
    }
  }
}

TEST(DielectricBSDF, RadianceAndImportanceDifferByEtaSquared) {
  const float eta = 1.33f;
  DielectricBSDF bsdf(eta, Color(0.9f, 0.8f, 0.7f), Color(0.5f, 0.6f, 0.7f));
  for (float side : {1.0f, -1.0f}) {
    Vec3 wo = dirFromCos(0.8 * side, 0.3);
    BSDFSample r, m;
    // uLobe = 0.999: refraction (F is small at this angle).
    ASSERT_TRUE(bsdf.sample(wo, {0.5f, 0.5f}, 0.999f, TransportMode::Radiance, r));
    ASSERT_TRUE(bsdf.sample(wo, {0.5f, 0.5f}, 0.999f, TransportMode::Importance, m));
    ASSERT_TRUE(r.transmitted && m.transmitted);
    double ni = side > 0 ? 1.0 : eta, nt = side > 0 ? eta : 1.0;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(m.weight[c], Color(0.5f, 0.6f, 0.7f)[c], 1e-6);
      EXPECT_NEAR(r.weight[c] / m.weight[c], (ni / nt) * (ni / nt), 1e-5) << "side " << side;
    }
    // Reflection: no factor.
    ASSERT_TRUE(bsdf.sample(wo, {0.5f, 0.5f}, 0.0f, TransportMode::Radiance, r));
    ASSERT_TRUE(bsdf.sample(wo, {0.5f, 0.5f}, 0.0f, TransportMode::Importance, m));
    ASSERT_FALSE(r.transmitted);
    expectColorNear(r.weight, m.weight, 0);
    expectColorNear(r.weight, Color(0.9f, 0.8f, 0.7f), 1e-6);
  }
  EXPECT_TRUE(bsdf.isDelta());
  EXPECT_EQ(bsdf.pdf(Vec3(0, 0, 1), Vec3(0, 0, 1)), 0.0f);
}

// --- thin dielectric ---

TEST(ThinDielectricBSDF, PassesStraightThroughAndSumsInterreflections) {
  const float eta = 1.5f;
  ThinDielectricBSDF bsdf(eta, Color(1.0f), Color(1.0f));
  int k = 0;
  for (float side : {1.0f, -1.0f})
    for (float cosO : {1.0f, 0.7f, 0.3f, 0.05f}) {
      SCOPED_TRACE(fmt::format("side={} cos_o={}", side, cosO));
      Vec3 wo = dirFromCos(cosO * side, 0.9 + k);
      double F = fresnelReference(cosO, eta), R = 2 * F / (1 + F);
      Rng rng(mixSeed(51, k++));
      int reflected = 0, bad = 0;
      for (int i = 0; i < kDeltaSamples; ++i) {
        BSDFSample s;
        ASSERT_TRUE(bsdf.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s));
        ASSERT_TRUE(s.delta);
        if (s.transmitted) {
          if (!(s.wi == -wo)) ++bad;
        } else {
          ++reflected;
          if (length(s.wi - mirror(wo)) > 1e-6f) ++bad;
        }
      }
      EXPECT_EQ(bad, 0);
      double frac = double(reflected) / kDeltaSamples;
      EXPECT_NEAR(frac, R, 4 * std::sqrt(R * (1 - R) / kDeltaSamples) + 1e-5);
    }
}

// --- conductor ---

TEST(ConductorBSDF, WeightIsFresnelReflectance) {
  const Color eta(0.2f, 0.92f, 1.1f), k(3.9f, 2.45f, 2.14f), specR(0.9f, 1.0f, 0.8f);
  ConductorBSDF metal(eta, k, specR, false), mirrorBsdf(eta, k, specR, true);
  Rng rng(61);
  for (int i = 0; i < 1000; ++i) {
    Vec3 wo = sampleCosineHemisphere(rng.next2D());
    if (wo.z <= 0) continue;
    BSDFSample s;
    ASSERT_TRUE(metal.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s));
    ASSERT_TRUE(s.delta);
    ASSERT_FALSE(s.transmitted);
    ASSERT_LT(length(s.wi - mirror(wo)), 1e-6f);
    Color F = fresnelConductor(wo.z, eta, k);
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(s.weight[c], specR[c] * F[c], 1e-6);
      ASSERT_NEAR(s.weight[c], specR[c] * conductorReference(wo.z, eta[c], k[c]), 1e-5);
    }
    ASSERT_TRUE(mirrorBsdf.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s));
    expectColorNear(s.weight, specR, 0);
    ASSERT_LT(length(s.wi - mirror(wo)), 1e-6f);
  }
  BSDFSample s;
  EXPECT_FALSE(metal.sample(Vec3(0, 0.6f, -0.8f), {0.5f, 0.5f}, 0.5f, TransportMode::Radiance, s));
}

// --- two-sided ---

TEST(TwoSidedBSDF, BackSideIsTheMirroredFront) {
  auto diffuse = std::make_shared<DiffuseBSDF>(Color(0.7f, 0.4f, 0.3f));
  auto plastic = std::make_shared<PlasticBSDF>(1.5f, Color(0.6f), Color(1.0f), true);
  auto metal = std::make_shared<ConductorBSDF>(Color(0.2f), Color(3.9f), Color(1.0f), false);
  Rng rng(71);
  for (std::shared_ptr<const BSDF> inner :
       std::vector<std::shared_ptr<const BSDF>>{diffuse, plastic, metal}) {
    TwoSidedBSDF two(inner);
    SCOPED_TRACE(inner->describe());
    for (int i = 0; i < 500; ++i) {
      Vec3 wo = sampleCosineHemisphere(rng.next2D()), wi = sampleCosineHemisphere(rng.next2D());
      Vec3 woB = flipZ(wo), wiB = flipZ(wi);
      for (auto mode : {TransportMode::Radiance, TransportMode::Importance}) {
        expectColorNear(two.eval(woB, wiB, mode), inner->eval(wo, wi, mode), 0);
        expectColorNear(two.eval(wo, wi, mode), inner->eval(wo, wi, mode), 0);
      }
      EXPECT_EQ(two.pdf(woB, wiB), inner->pdf(wo, wi));
      EXPECT_EQ(two.pdf(wo, wi), inner->pdf(wo, wi));
      Vec2 u = rng.next2D();
      float uLobe = rng.next1D();
      BSDFSample front, back;
      bool okF = inner->sample(wo, u, uLobe, TransportMode::Radiance, front);
      bool okB = two.sample(woB, u, uLobe, TransportMode::Radiance, back);
      ASSERT_EQ(okF, okB);
      if (!okF) continue;
      EXPECT_TRUE(back.wi == flipZ(front.wi));
      expectColorNear(back.weight, front.weight, 0);
      EXPECT_EQ(back.pdf, front.pdf);
      EXPECT_EQ(back.delta, front.delta);
      EXPECT_EQ(back.transmitted, front.transmitted);
    }
  }
  // Chi-square of the back side of a two-sided diffuse surface.
  TwoSidedBSDF two(diffuse);
  Vec3 wo = normalize(Vec3(-0.2f, 0.5f, -0.7f));
  chi2::SphereTest t;
  for (int i = 0; i < kSamples; ++i) {
    BSDFSample s;
    if (!two.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s)) {
      t.addOther();
      continue;
    }
    ASSERT_LT(s.wi.z, 0.0f);
    t.add(s.wi);
  }
  t.computeExpected([&](const Vec3& w) { return two.pdf(wo, w); });
  chi2::expectPassed(t.run(), "two-sided diffuse, back side");
}

}  // namespace
}  // namespace haze
