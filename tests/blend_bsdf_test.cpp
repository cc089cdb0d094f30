// blendbsdf (scene/blend_bsdf.h): the mix's value is (1 - w) f_0 + w f_1; its sampling
// matches its pdf (chi-square) with smooth BSDFs, and with a delta one inside the mean
// sample weight is still the mixed albedo.
#include "scene/blend_bsdf.h"

#include <gtest/gtest.h>

#include "bsdf_util.h"
#include "core/sampling.h"
#include "scene/rough_bsdfs.h"

namespace haze {
namespace {
using namespace bsdftest;

TEST(BlendBSDF, MixesValuesAndSamplesItsPdf) {
  auto matte = std::make_shared<DiffuseBSDF>(Color(0.8f, 0.5f, 0.2f));
  auto metal = std::make_shared<RoughConductorBSDF>(
      MicrofacetDistribution(MicrofacetDistribution::Type::GGX, 0.3f, 0.3f), Color(0.2f),
      Color(3.0f), Color(1.0f), false);
  BlendBSDF blend(matte, metal, Color(0.3f));
  Rng rng(1801);
  for (int k = 0; k < 100; ++k) {
    Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleCosineHemisphere(rng.next2D());
    Color expect = matte->eval(a, b, TransportMode::Radiance) * 0.7f +
                   metal->eval(a, b, TransportMode::Radiance) * 0.3f;
    expectColorNear(blend.eval(a, b, TransportMode::Radiance), expect, 1e-6);
  }
  int k = 0;
  for (float cosO : {0.9f, 0.3f})
    for (unsigned lobes : {unsigned(kAllLobes), unsigned(kDiffuseLobe), unsigned(kGlossyLobe)})
      checkSampling(blend, dirFromCos(cosO, 0.5), TransportMode::Radiance, mixSeed(1803, k++),
                    fmt::format("blend cos_o={} lobes={}", cosO, lobes), true, lobes);
}

TEST(BlendBSDF, DeltaPartKeepsTheMixedAlbedo) {
  // A white diffuse (albedo 1 in the upper hemisphere) with a white mirror: every sample's
  // weight is 1 where the mirror is chosen, and the diffuse's is 1 too; the blend's mean
  // weight is 1, and the mirror is chosen with the weight's probability.
  auto matte = std::make_shared<DiffuseBSDF>(Color(1.0f));
  auto mirror = std::make_shared<ConductorBSDF>(Color(0.0f), Color(1.0f), Color(1.0f), true);
  BlendBSDF blend(matte, mirror, Color(0.25f));
  Rng rng(1805);
  const Vec3 wo = dirFromCos(0.6, 0.1);
  const int n = 100000;
  int delta = 0;
  chi2::MeanEstimate weight;
  for (int i = 0; i < n; ++i) {
    BSDFSample s;
    if (!blend.sample(wo, rng.next2D(), rng.next1D(), TransportMode::Radiance, s)) {
      weight.add(0);
      continue;
    }
    delta += s.delta;
    weight.add(s.weight.g);
  }
  EXPECT_NEAR(weight.mean(), 1.0, 4 * weight.standardError() + 1e-4);
  EXPECT_NEAR(double(delta) / n, 0.25, 4 * std::sqrt(0.25 * 0.75 / n));
}

}  // namespace
}  // namespace haze
