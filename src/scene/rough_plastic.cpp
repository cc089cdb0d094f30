// Rough plastic: a rough dielectric coating's reflection (Walter et al. 2007, eq. 20) over
// a diffuse base seen through the coating, whose internal reflections are summed as in
// Weidlich & Wilkie 2007 (the smooth plastic's model, with the rough coating's
// transmittance in place of 1 - F, as Mitsuba's roughplastic).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/sampling.h"
#include "scene/fresnel.h"
#include "scene/rough_bsdfs.h"

namespace haze {

RoughTransmittance::RoughTransmittance(const MicrofacetDistribution& dist, float eta) {
  // T(mu) = E over the normals visible from o of (1 - F(o.m)) G1(i, m), i the refraction
  // of o through m: the integral of the transmission lobe (Walter eq. 21) over the lower
  // hemisphere, computed by a midpoint rule over the visible-normal warp's square.
  constexpr int kSide = 24;
  for (int j = 0; j <= kSize; ++j) {
    float mu = std::max(float(j) / kSize, 1e-3f);
    Vec3 o(std::sqrt(1.0f - mu * mu), 0.0f, mu);
    double sum = 0;
    for (int a = 0; a < kSide; ++a)
      for (int b = 0; b < kSide; ++b) {
        Vec3 m = dist.sampleVisible(o, {(a + 0.5f) / kSide, (b + 0.5f) / kSide});
        float om = dot(o, m);
        Vec3 i;
        if (om <= 0 || !refractThrough(o, m, eta, i) || i.z >= 0) continue;
        sum += (1.0f - fresnelDielectric(om, eta)) * dist.G1(i, m);
      }
    table_[size_t(j)] = float(sum / (kSide * kSide));
  }
  // Cosine-weighted average 2 integral T(mu) mu dmu, by the trapezoid rule on the table.
  double d = 0;
  for (int j = 0; j < kSize; ++j) {
    double m0 = double(j) / kSize, m1 = double(j + 1) / kSize;
    d += (table_[size_t(j)] * m0 + table_[size_t(j) + 1] * m1) * 0.5 * (m1 - m0);
  }
  diffuse_ = float(2.0 * d);
}

float RoughTransmittance::eval(float mu) const {
  float x = std::clamp(mu, 0.0f, 1.0f) * kSize;
  int j = std::min(int(x), kSize - 1);
  float t = x - float(j);
  return table_[size_t(j)] * (1.0f - t) + table_[size_t(j) + 1] * t;
}

RoughPlasticBSDF::RoughPlasticBSDF(const MicrofacetDistribution& dist, float eta,
                                   const SpectrumParam& diffuse, const SpectrumParam& specular,
                                   bool nonlinear)
    : dist_(dist),
      eta_(eta),
      diffuse_(diffuse),
      specular_(specular),
      nonlinear_(nonlinear),
      external_(dist, eta) {
  // The fraction of the base's diffuse light the coating sends back down: 1 - the
  // internal interface's diffuse transmittance (Weidlich & Wilkie 2007, section 3).
  fdrInt_ = 1.0f - RoughTransmittance(dist, 1.0f / eta).diffuse();
  specWeight_ = plasticSpecularWeight(specular_, diffuse_);
}

float RoughPlasticBSDF::glossyProbability(float cosThetaO) const {
  float s = (1.0f - external_.eval(cosThetaO)) * specWeight_;
  float d = external_.eval(cosThetaO) * (1.0f - specWeight_);
  return s + d > 0 ? s / (s + d) : 0.0f;
}

Color RoughPlasticBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0) return Color(0.0f);
  Color f(0.0f);
  if (ctx.wants(kGlossyLobe)) {
    Vec3 m = normalize(wo + wi);
    float F = fresnelDielectric(dot(wo, m), eta_);
    f += specular_.at(ctx.uv) *
         (F * dist_.D(m) * dist_.G(wo, wi, m) / (4.0f * wo.z));  // Walter eq. 20
  }
  if (ctx.wants(kDiffuseLobe)) {
    // The base's light leaves through the coating: T(wi) T(wo) / eta^2 (the radiance
    // spreads over the larger outside solid angle).
    float t = external_.eval(wi.z) * external_.eval(wo.z) / (eta_ * eta_);
    f += plasticBase(diffuse_.at(ctx.uv), fdrInt_, nonlinear_) * (kInvPi * wi.z * t);
  }
  return f;
}

float RoughPlasticBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0) return 0.0f;
  const bool g = ctx.wants(kGlossyLobe), d = ctx.wants(kDiffuseLobe);
  if (!g && !d) return 0.0f;
  float pG = !d ? 1.0f : g ? glossyProbability(wo.z) : 0.0f;
  float p = (1.0f - pG) * cosineHemispherePdf(wi.z);
  if (pG > 0) {
    Vec3 m = normalize(wo + wi);
    float c = dot(wo, m);
    if (c > 0) p += pG * dist_.pdfVisible(wo, m) / (4.0f * c);
  }
  return p;
}

bool RoughPlasticBSDF::sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                              BSDFSample& out) const {
  const bool g = ctx.wants(kGlossyLobe), d = ctx.wants(kDiffuseLobe);
  if (wo.z <= 0 || (!g && !d)) return false;
  float pG = !d ? 1.0f : g ? glossyProbability(wo.z) : 0.0f;
  if (uLobe < pG) {
    out.wi = reflectAbout(wo, dist_.sampleVisible(wo, u));
    out.lobe = kGlossyLobe;
  } else {
    out.wi = sampleCosineHemisphere(u);
    out.lobe = kDiffuseLobe;
  }
  if (out.wi.z <= 0) return false;
  // One sample of the lobe mixture: the weight is the whole BSDF over the whole density.
  out.pdf = pdf(wo, out.wi, ctx);
  if (!(out.pdf > 0)) return false;
  out.weight = eval(wo, out.wi, ctx) / out.pdf;
  out.delta = false;
  out.transmitted = false;
  return true;
}

std::string RoughPlasticBSDF::describe() const {
  return fmt::format("roughplastic {} eta={} diffuseReflectance={}", dist_.describe(), eta_,
                     diffuse_.describe());
}

}  // namespace haze
