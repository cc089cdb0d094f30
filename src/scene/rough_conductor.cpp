// Rough conductor: Walter, Marschner, Li & Torrance 2007, eq. 20 with a conductor's
// Fresnel term; the visible normals sampled (Heitz & d'Eon 2014).
#include <fmt/format.h>

#include "scene/fresnel.h"
#include "scene/rough_bsdfs.h"

namespace haze {

Color RoughConductorBSDF::fresnel(float cosThetaI, Vec2 uv) const {
  const Color r = specR_.at(uv);
  return mirror_ ? r : r * fresnelConductor(cosThetaI, eta_, k_);
}

Color RoughConductorBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  const MicrofacetDistribution dist = dist_.at(ctx.uv);
  if (wo.z <= 0 || wi.z <= 0 || !ctx.wants(kGlossyLobe)) return Color(0.0f);
  Vec3 m = normalize(wo + wi);  // the half vector (Walter eq. 13)
  // f |cos theta_i| = F D G / (4 |wo.z|)   (Walter eq. 20, times wi.z)
  float dg = dist.D(m) * dist.G(wo, wi, m);
  if (!(dg > 0)) return Color(0.0f);
  return fresnel(dot(wo, m), ctx.uv) * (dg / (4.0f * wo.z));
}

float RoughConductorBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  const MicrofacetDistribution dist = dist_.at(ctx.uv);
  if (wo.z <= 0 || wi.z <= 0 || !ctx.wants(kGlossyLobe)) return 0.0f;
  Vec3 m = normalize(wo + wi);
  // The reflection's Jacobian d omega_m / d omega_i = 1 / (4 |wo.m|)   (Walter eq. 14)
  float c = dot(wo, m);
  return c > 0 ? dist.pdfVisible(wo, m) / (4.0f * c) : 0.0f;
}

bool RoughConductorBSDF::sample(const Vec3& wo, Vec2 u, float, const BSDFContext& ctx,
                                BSDFSample& out) const {
  const MicrofacetDistribution dist = dist_.at(ctx.uv);
  if (wo.z <= 0 || !ctx.wants(kGlossyLobe)) return false;
  Vec3 m = dist.sampleVisible(wo, u);
  out.wi = reflectAbout(wo, m);
  if (out.wi.z <= 0) return false;
  out.pdf = pdf(wo, out.wi, ctx);
  if (!(out.pdf > 0)) return false;
  // f cos / pdf with the visible-normal density: F G1(wi, m) (Heitz & d'Eon 2014, section 3)
  out.weight = fresnel(dot(wo, m), ctx.uv) * dist.G1(out.wi, m);
  out.delta = false;
  out.transmitted = false;
  out.lobe = kGlossyLobe;
  return true;
}

std::string RoughConductorBSDF::describe() const {
  if (mirror_) return "roughconductor (no Fresnel) " + dist_.describe();
  return fmt::format("roughconductor {} eta=({}, {}, {}) k=({}, {}, {})", dist_.describe(), eta_.r,
                     eta_.g, eta_.b, k_.r, k_.g, k_.b);
}

}  // namespace haze
