// The rough BSDFs (scene/rough_bsdfs.h): each sampling routine against its pdf()
// (chi-square over the whole sphere), sample weights against eval() / pdf(), energy
// (white furnace: the albedo never exceeds 1 and reaches the smooth limit), reciprocity
// (and the adjoint relation of radiance and importance for refraction), lobe masks.
#include "scene/rough_bsdfs.h"

#include <gtest/gtest.h>

#include <memory>

#include "bsdf_util.h"
#include "chi2.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "scene/fresnel.h"
#include "scene/mask_bsdf.h"

namespace haze {
namespace {
using namespace bsdftest;
using Type = MicrofacetDistribution::Type;

const Color kEta(0.2f, 0.92f, 1.1f), kK(3.9f, 2.45f, 2.14f);

TEST(RoughConductorBSDF, SamplingEnergyReciprocity) {
  int k = 0;
  for (Type type : {Type::Beckmann, Type::GGX})
    for (auto [au, av] : {std::pair{0.2f, 0.2f}, std::pair{0.1f, 0.5f}}) {
      MicrofacetDistribution d(type, au, av);
      RoughConductorBSDF metal(d, kEta, kK, Color(1.0f), false),
          white(d, {}, {}, Color(1.0f), true);
      for (float cosO : {0.8f, 0.15f}) {
        std::string what = fmt::format("roughconductor {} cos_o={}", d.describe(), cosO);
        Vec3 wo = dirFromCos(cosO, 0.3 + k);
        Stats st = checkSampling(metal, wo, TransportMode::Radiance, mixSeed(901, k++), what);
        // Furnace: with F = 1 the albedo is the unmasked fraction, at most 1, and near 1
        // when smooth and steep.
        Stats w = checkSampling(white, wo, TransportMode::Radiance, mixSeed(902, k),
                                what + " white", false);
        EXPECT_LE(w.albedo[0].mean(), 1.0 + 4 * w.albedo[0].standardError()) << what;
        // (GGX's long tails send several percent below the horizon even at alpha = 0.2.)
        if (type == Type::Beckmann && au <= 0.2f && av <= 0.2f && cosO > 0.3f) {
          EXPECT_GT(w.albedo[0].mean(), 0.97) << what;
        }
        for (int c = 0; c < 3; ++c) EXPECT_LE(st.albedo[c].mean(), w.albedo[c].mean() + 1e-3);
      }
      Rng rng(903);
      for (int i = 0; i < 200; ++i) {
        Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleCosineHemisphere(rng.next2D());
        Color fab = metal.eval(a, b, TransportMode::Radiance) / b.z;
        Color fba = metal.eval(b, a, TransportMode::Radiance) / a.z;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(fab[c], fba[c], 1e-4 * (1 + fab[c]));
      }
      // One-sided, and the glossy lobe is all it has.
      BSDFSample s;
      EXPECT_FALSE(metal.sample(Vec3(0, 0.6f, -0.8f), {0.5f, 0.5f}, 0.5f, {}, s));
      BSDFContext diffuseOnly(TransportMode::Radiance, kDiffuseLobe);
      EXPECT_TRUE(metal.eval(Vec3(0, 0, 1), Vec3(0, 0, 1), diffuseOnly).isBlack());
      EXPECT_FALSE(metal.sample(Vec3(0, 0, 1), {0.5f, 0.5f}, 0.5f, diffuseOnly, s));
    }
}

TEST(RoughDielectricBSDF, SamplingEnergyAdjoint) {
  int k = 0;
  for (Type type : {Type::Beckmann, Type::GGX})
    for (auto [au, av] : {std::pair{0.15f, 0.15f}, std::pair{0.1f, 0.4f}}) {
      MicrofacetDistribution d(type, au, av);
      RoughDielectricBSDF glass(d, 1.5f, Color(1.0f), Color(1.0f));
      for (float side : {1.0f, -1.0f})
        for (float cosO : {0.9f, 0.35f}) {
          std::string what =
              fmt::format("roughdielectric {} side={} cos_o={}", d.describe(), side, cosO);
          Vec3 wo = dirFromCos(cosO, 0.7 + k);
          wo.z *= side;
          for (TransportMode mode : {TransportMode::Importance, TransportMode::Radiance}) {
            // The sampling is the same in both modes: one chi-square test.
            Stats st = checkSampling(glass, wo, mode, mixSeed(911, k++, int(mode)), what,
                                     mode == TransportMode::Importance);
            // Importance is flux: at most what arrives, near all of it when smooth.
            if (mode == TransportMode::Importance) {
              EXPECT_LE(st.albedo[0].mean(), 1.0 + 4 * st.albedo[0].standardError()) << what;
              if (type == Type::Beckmann && av <= 0.15f && cosO > 0.5f) {
                EXPECT_GT(st.albedo[0].mean(), 0.97) << what;
              }
            }
          }
        }
      // The adjoint: importance f*(wo, wi) is radiance f(wi, wo), on either side.
      expectAdjoint(glass, 913);
    }
}

TEST(RoughDielectricBSDF, SmoothLimitSplitsByFresnel) {
  // At alpha = 0.001 the interface is nearly smooth: the fraction transmitted is 1 - F.
  MicrofacetDistribution d(Type::GGX, 1e-3f, 1e-3f);
  RoughDielectricBSDF glass(d, 1.5f, Color(1.0f), Color(1.0f));
  for (float cosO : {0.95f, 0.5f, -0.8f}) {
    Vec3 wo = dirFromCos(std::abs(cosO), 0.2);
    if (cosO < 0) wo.z = -wo.z;
    Rng rng(921);
    int n = 100000, t = 0;
    for (int i = 0; i < n; ++i) {
      BSDFSample s;
      if (glass.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Importance, s))
        t += s.transmitted;
    }
    double T = 1.0 - fresnelReference(wo.z, 1.5);
    EXPECT_NEAR(double(t) / n, T, 4 * std::sqrt(T * (1 - T) / n) + 2e-3) << "cos_o=" << cosO;
  }
}

TEST(RoughPlasticBSDF, SamplingEnergyReciprocity) {
  int k = 0;
  for (Type type : {Type::Beckmann, Type::GGX})
    for (float alpha : {0.05f, 0.3f}) {
      MicrofacetDistribution d(type, alpha, alpha);
      RoughPlasticBSDF plastic(d, 1.49f, Color(0.8f, 0.4f, 0.1f), Color(1.0f), false);
      RoughPlasticBSDF white(d, 1.5f, Color(1.0f), Color(1.0f), false);
      for (float cosO : {0.9f, 0.4f}) {
        std::string what = fmt::format("roughplastic {} cos_o={}", d.describe(), cosO);
        Vec3 wo = dirFromCos(cosO, 1.3 + k);
        checkSampling(plastic, wo, TransportMode::Radiance, mixSeed(931, k++), what);
        Stats w = checkSampling(white, wo, TransportMode::Radiance, mixSeed(932, k),
                                what + " white", false);
        EXPECT_LE(w.albedo[1].mean(), 1.0 + 4 * w.albedo[1].standardError()) << what;
        // A nearly smooth white plastic loses little (the smooth one loses nothing).
        if (alpha < 0.1f) {
          EXPECT_GT(w.albedo[1].mean(), 0.95) << what;
        }
        // Each lobe alone: sampled within its mask, consistent with its own pdf.
        for (unsigned lobe : {unsigned(kDiffuseLobe), unsigned(kGlossyLobe)}) {
          BSDFContext only(TransportMode::Radiance, lobe);
          Rng rng(mixSeed(933, k, lobe));
          int bad = 0;
          for (int i = 0; i < 2000; ++i) {
            BSDFSample s;
            if (!plastic.sample(wo, rng.next2D(), rng.next1D(), only, s)) continue;
            if (s.lobe != lobe) ++bad;
            bad += sampleMismatches(plastic, wo, s, only);
          }
          EXPECT_EQ(bad, 0) << what << " lobe " << lobe;
        }
        // The lobes add up to the whole.
        Vec3 wi = dirFromCos(0.6, 2.0);
        Color sum = plastic.eval(wo, wi, {TransportMode::Radiance, kDiffuseLobe}) +
                    plastic.eval(wo, wi, {TransportMode::Radiance, kGlossyLobe});
        expectColorNear(sum, plastic.eval(wo, wi, {}), 1e-6);
      }
      Rng rng(934);
      for (int i = 0; i < 200; ++i) {
        Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleCosineHemisphere(rng.next2D());
        float fab = plastic.eval(a, b, {}).r / b.z, fba = plastic.eval(b, a, {}).r / a.z;
        EXPECT_NEAR(fab, fba, 1e-4 * (1 + fab));
      }
    }
}

TEST(RoughPlasticBSDF, TransmittanceHasTheSmoothLimit) {
  // A nearly smooth coating transmits 1 - F, and its diffuse average is 1 - F_dr.
  MicrofacetDistribution d(Type::Beckmann, 1e-3f, 1e-3f);
  for (float eta : {1.5f, 1.0f / 1.5f}) {
    RoughTransmittance t(d, eta);
    for (float mu : {1.0f, 0.7f, 0.3f})
      EXPECT_NEAR(t.eval(mu), 1.0 - fresnelReference(mu, eta), 3e-3) << "eta=" << eta;
    EXPECT_NEAR(t.diffuse(), 1.0 - fresnelDiffuseReflectance(eta), 5e-3) << "eta=" << eta;
  }
  // Rougher coatings transmit less at grazing angles than a masked-free interface would
  // suggest, never more than the energy arriving.
  RoughTransmittance rough(MicrofacetDistribution(Type::GGX, 0.5f, 0.5f), 1.5f);
  for (float mu = 0.05f; mu <= 1.0f; mu += 0.05f) {
    EXPECT_GE(rough.eval(mu), 0.0f);
    EXPECT_LE(rough.eval(mu), 1.0f);
  }
}

TEST(RoughDiffuseBSDF, SamplingEnergyAndClosedForms) {
  int k = 0;
  for (bool fast : {true, false})
    for (float alpha : {0.0f, 0.3f, 0.8f}) {
      const Color R(0.8f, 0.5f, 0.2f);
      RoughDiffuseBSDF bsdf(R, alpha, fast);
      std::string what = fmt::format("roughdiffuse alpha={} fast={}", alpha, fast);
      for (float cosO : {0.9f, 0.3f}) {
        Stats st = checkSampling(bsdf, dirFromCos(cosO, 0.5), TransportMode::Radiance,
                                 mixSeed(941, k++), what);
        for (int c = 0; c < 3; ++c) EXPECT_LE(st.albedo[c].mean(), 1.0) << what;
      }
      // alpha = 0 is Lambert.
      Vec3 wo = dirFromCos(0.6, 0.2), wi = dirFromCos(0.3, 2.5);
      if (alpha == 0) expectColorNear(bsdf.eval(wo, wi, {}), R * (wi.z * kInvPi), 1e-6, what);
      // At normal viewing beta = 0: f = rho / pi (C1 + [full model] rho 0.17 s2 / (s2 + 0.13)).
      double s2 = alpha * alpha / 2.0, C1 = 1.0 - 0.5 * s2 / (s2 + 0.33);
      double inter = fast ? 0.0 : 0.17 * s2 / (s2 + 0.13);
      Color f = bsdf.eval(Vec3(0, 0, 1), wi, {}) / wi.z;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(f[c], R[c] * (C1 + R[c] * inter) / M_PI, 1e-5) << what;
      // Reciprocal.
      Rng rng(942);
      for (int i = 0; i < 200; ++i) {
        Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleCosineHemisphere(rng.next2D());
        float fab = bsdf.eval(a, b, {}).r / b.z, fba = bsdf.eval(b, a, {}).r / a.z;
        EXPECT_NEAR(fab, fba, 1e-5 * (1 + fab)) << what;
      }
    }
}

}  // namespace
}  // namespace haze

namespace haze {
namespace {

TEST(MaskBSDF, ScattersWhereOpaqueAndPassesElsewhere) {
  const Color opacity(0.6f, 0.3f, 0.9f);
  auto inner = std::make_shared<RoughPlasticBSDF>(MicrofacetDistribution(Type::GGX, 0.3f, 0.3f),
                                                  1.5f, Color(0.5f), Color(1.0f), false);
  MaskBSDF mask(inner, opacity);
  const float p = opacity.luminance();
  Vec3 wo = bsdftest::dirFromCos(0.7, 0.4);
  EXPECT_EQ(mask.lobes(), unsigned(kDiffuseLobe | kGlossyLobe | kDeltaLobe));
  // eval is the opacity times the nested BSDF.
  Vec3 wi = bsdftest::dirFromCos(0.5, 2.0);
  bsdftest::expectColorNear(mask.eval(wo, wi, {}), inner->eval(wo, wi, {}) * opacity, 1e-7);
  Rng rng(951);
  const int n = 200000;
  int through = 0, bad = 0;
  chi2::MeanEstimate throughWeight[3];
  for (int i = 0; i < n; ++i) {
    BSDFSample s;
    if (!mask.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s)) continue;
    if (s.delta) {
      ++through;
      if (!(s.wi == -wo) || !s.transmitted) ++bad;
      for (int c = 0; c < 3; ++c) throughWeight[c].add(s.weight[c]);
      continue;
    }
    bad += bsdftest::sampleMismatches(mask, wo, s);
  }
  EXPECT_EQ(bad, 0);
  // Light passes with probability 1 - luminance(opacity), each channel weighted so
  // that the pass-through's expectation is 1 - opacity.
  double q = 1.0 - p;
  EXPECT_NEAR(double(through) / n, q, 4 * std::sqrt(q * (1 - q) / n));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(throughWeight[c].mean() * q, 1.0 - opacity[c], 1e-5);
  // Asked for the pass-through alone, every sample passes with weight 1 - opacity.
  BSDFSample s;
  ASSERT_TRUE(mask.sample(wo, {0.3f, 0.3f}, 0.2f, {TransportMode::Radiance, kDeltaLobe}, s));
  EXPECT_TRUE(s.delta);
  bsdftest::expectColorNear(s.weight, Color(1.0f) - opacity, 1e-6);
}

}  // namespace
}  // namespace haze
