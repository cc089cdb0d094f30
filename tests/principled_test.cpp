// Mitsuba 3's principled BSDFs (scene/principled.h): the sampling routines against
// pdf() (chi-square over the sphere, for all lobes and for the diffuse and glossy ones
// alone), sample weights against eval() / pdf(), closed forms at normal incidence
// computed here from the papers' formulas, reciprocity and the adjoint relation, the
// thin sheet's symmetry.
#include "scene/principled.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "bsdf_util.h"
#include "core/sampling.h"

namespace haze {
namespace {
using namespace bsdftest;

PrincipledInputs inputs(const std::function<void(PrincipledInputs&)>& set) {
  PrincipledInputs in;
  set(in);
  return in;
}

// A plain default material, a metallic, tinted, sheened, clearcoated anisotropic one,
// and a refracting one with flatness.
const PrincipledInputs kDefault = inputs([](PrincipledInputs&) {});
const PrincipledInputs kLayered = inputs([](PrincipledInputs& in) {
  in.baseColor = Color(0.8f, 0.3f, 0.2f);
  in.roughness = Color(0.3f);
  in.anisotropic = Color(0.6f);
  in.metallic = Color(0.6f);
  in.specTint = Color(0.5f);
  in.sheen = Color(0.8f);
  in.sheenTint = Color(0.5f);
  in.clearcoat = Color(0.7f);
  in.clearcoatGloss = Color(0.5f);
});
const PrincipledInputs kRefracting = inputs([](PrincipledInputs& in) {
  in.baseColor = Color(0.9f, 0.7f, 0.5f);
  in.roughness = Color(0.35f);
  in.specTrans = Color(0.7f);
  in.flatness = Color(0.5f);
  in.eta = 1.33f;
});

TEST(PrincipledBSDF, SamplingMatchesPdfAndEval) {
  int k = 0;
  struct Case {
    const char* name;
    PrincipledInputs in;
    bool backSide;
  };
  for (const Case& c : {Case{"default", kDefault, false}, Case{"layered", kLayered, false},
                        Case{"refracting", kRefracting, true}}) {
    PrincipledBSDF bsdf(c.in);
    for (float side : {1.0f, -1.0f}) {
      if (side < 0 && !c.backSide) continue;
      for (float cosO : {0.85f, 0.3f}) {
        Vec3 wo = dirFromCos(cosO, 0.4 + k);
        wo.z *= side;
        // The lobes alone at one angle; both transport modes where the lobe refracts.
        for (unsigned lobes :
             {unsigned(kAllLobes), unsigned(kDiffuseLobe), unsigned(kGlossyLobe)}) {
          if ((lobes != kAllLobes && cosO < 0.5f) || (side < 0 && lobes == kDiffuseLobe)) continue;
          std::string what =
              fmt::format("principled {} side={} cos_o={} lobes={}", c.name, side, cosO, lobes);
          checkSampling(bsdf, wo, TransportMode::Radiance, mixSeed(1701, k++), what, true, lobes);
          if (c.backSide && lobes == kAllLobes)
            checkSampling(bsdf, wo, TransportMode::Importance, mixSeed(1701, k++),
                          what + " importance", false, lobes);
        }
      }
    }
  }
}

TEST(PrincipledBSDF, ClosedFormsAtNormalIncidence) {
  const Vec3 n(0, 0, 1);
  const double alpha = 0.25, dGGX = 1.0 / (M_PI * alpha * alpha);
  const double f0 = std::pow((1.5 - 1.0) / (1.5 + 1.0), 2);  // 0.04
  Color plain = PrincipledBSDF(kDefault).eval(n, n, TransportMode::Radiance);
  expectColorNear(plain, Color(float(0.5 / M_PI + f0 * dGGX / 4)), 1e-5, "default");

  const Color gold(0.9f, 0.6f, 0.3f);
  Color metal = PrincipledBSDF(inputs([&](PrincipledInputs& in) {
                  in.baseColor = gold;
                  in.metallic = Color(1.0f);
                })).eval(n, n, TransportMode::Radiance);
  expectColorNear(metal, gold * float(dGGX / 4), 1e-5, "metal");

  auto coat = [&](float clearcoat) {
    return PrincipledBSDF(inputs([&](PrincipledInputs& in) { in.clearcoat = Color(clearcoat); }))
        .eval(n, n, TransportMode::Radiance);
  };
  const double a2 = 0.01, dGTR1 = (a2 - 1) / (M_PI * std::log(a2) * a2);
  expectColorNear(coat(1.0f) - coat(0.0f), Color(float(0.25 * 0.04 * dGTR1)), 1e-5, "clearcoat");

  // Transmission only (spec_trans 1): no diffuse, and straight through at normal
  // incidence the GGX lobe gives (1 - F) D G eta^2 (o.h)(i.h) / (o.h + eta i.h)^2 with
  // h = n, o.h = 1, i.h = -1 (radiance: no eta^2).
  PrincipledBSDF glass(inputs([](PrincipledInputs& in) {
    in.baseColor = Color(0.64f);
    in.specTrans = Color(1.0f);
  }));
  Color t = glass.eval(n, Vec3(0, 0, -1), TransportMode::Radiance);
  double expected = 0.8 * (1 - f0) * dGGX / std::pow(1.0 - 1.5, 2);
  EXPECT_NEAR(t.g, expected, 2e-3 * expected);
}

TEST(PrincipledBSDF, ReciprocalAndAdjoint) {
  Rng rng(1703);
  PrincipledBSDF layered(kLayered), glass(kRefracting);
  for (int k = 0; k < 400; ++k) {
    Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleCosineHemisphere(rng.next2D());
    // Reflection on the front: f(a, b) = f(b, a).
    Color fab = layered.eval(a, b, TransportMode::Radiance) / b.z;
    Color fba = layered.eval(b, a, TransportMode::Radiance) / a.z;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(fab[c], fba[c], 2e-4 * (1 + fab[c]));
  }
  // With refraction, on either side: importance f*(a, b) is radiance f(b, a).
  expectAdjoint(glass, 1704);
}

TEST(PrincipledBSDF, LobesSplitTheValue) {
  Rng rng(1705);
  for (const PrincipledInputs& in : {kLayered, kRefracting}) {
    PrincipledBSDF bsdf(in);
    for (int k = 0; k < 200; ++k) {
      Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleUniformSphere(rng.next2D());
      BSDFContext d(TransportMode::Radiance, kDiffuseLobe), g(TransportMode::Radiance, kGlossyLobe);
      Color all = bsdf.eval(a, b, TransportMode::Radiance);
      Color sum = bsdf.eval(a, b, d) + bsdf.eval(a, b, g);
      expectColorNear(all, sum, 1e-5 * (1 + all.maxValue()));
      if (b.z < 0) {
        EXPECT_TRUE(bsdf.eval(a, b, d).isBlack());  // no diffuse transmission
      }
    }
  }
}

const PrincipledInputs kThin = inputs([](PrincipledInputs& in) {
  in.baseColor = Color(0.7f, 0.5f, 0.3f);
  in.roughness = Color(0.4f);
  in.specTrans = Color(0.6f);
  in.diffTrans = Color(0.8f);
  in.etaThin = Color(1.4f);
  in.sheen = Color(0.5f);
  in.specTint = Color(0.3f);
  in.flatness = Color(0.3f);
});

TEST(PrincipledThinBSDF, SamplingMatchesPdfAndEval) {
  int k = 0;
  for (const PrincipledInputs& in : {kDefault, kThin}) {
    PrincipledThinBSDF bsdf(in);
    for (float side : {1.0f, -1.0f})
      for (float cosO : {0.85f, 0.3f})
        for (unsigned lobes :
             {unsigned(kAllLobes), unsigned(kDiffuseLobe), unsigned(kGlossyLobe)}) {
          if (lobes != kAllLobes && (cosO < 0.5f || in.specTrans.average().r == 0)) continue;
          Vec3 wo = dirFromCos(cosO, 1.1 + k);
          wo.z *= side;
          std::string what =
              fmt::format("principledthin #{} side={} cos_o={} lobes={}", k, side, cosO, lobes);
          checkSampling(bsdf, wo, TransportMode::Radiance, mixSeed(1707, k++), what, true, lobes);
        }
  }
}

TEST(PrincipledThinBSDF, SymmetricSheetAndClosedForms) {
  Rng rng(1709);
  PrincipledThinBSDF thin(kThin);
  for (int k = 0; k < 200; ++k) {
    Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleUniformSphere(rng.next2D());
    expectColorNear(thin.eval(a, b, TransportMode::Radiance),
                    thin.eval(-1.0f * a, -1.0f * b, TransportMode::Radiance), 1e-6, "symmetry");
  }
  // diff_trans 2 with no specular: all the light goes through, Lambertian, base / pi.
  const Color base(0.6f, 0.4f, 0.2f);
  PrincipledThinBSDF through(inputs([&](PrincipledInputs& in) {
    in.baseColor = base;
    in.diffTrans = Color(2.0f);
  }));
  Vec3 o = dirFromCos(0.7, 0.3), below = flipZ(dirFromCos(0.4, 2.0));
  expectColorNear(through.eval(o, below, TransportMode::Radiance) / 0.4f, base / kPi, 1e-5);
  EXPECT_TRUE(through.eval(o, dirFromCos(0.4, 2.0), TransportMode::Radiance).isBlack());
  // diff_trans 0: the Disney diffuse at normal incidence, base / pi.
  PrincipledThinBSDF matte(inputs([&](PrincipledInputs& in) { in.baseColor = base; }));
  expectColorNear(matte.eval(Vec3(0, 0, 1), Vec3(0, 0, 1), TransportMode::Radiance), base / kPi,
                  1e-5);
}

}  // namespace
}  // namespace haze
