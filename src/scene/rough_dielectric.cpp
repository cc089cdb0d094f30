// Rough dielectric: Walter, Marschner, Li & Torrance 2007, reflection (eq. 20) and
// refraction (eq. 21) through microfacets, the visible normals sampled.
//
// Everything is computed with wo flipped into the upper hemisphere; eta is then the
// relative index of the side wi refracts into over wo's side.
#include <fmt/format.h>

#include <cmath>

#include "scene/fresnel.h"
#include "scene/rough_bsdfs.h"

namespace haze {

namespace {
Vec3 flipZ(const Vec3& v) { return {v.x, v.y, -v.z}; }

// The generalized half vector of a refraction, on o's side (Walter eq. 16).
Vec3 refractionHalf(const Vec3& o, const Vec3& i, float eta) {
  Vec3 m = normalize(o + eta * i);
  return m.z < 0 ? -m : m;
}
}  // namespace

Color RoughDielectricBSDF::eval(const Vec3& woIn, const Vec3& wiIn, const BSDFContext& ctx) const {
  const MicrofacetDistribution dist = dist_.at(ctx.uv);
  if (woIn.z == 0 || wiIn.z == 0 || !ctx.wants(kGlossyLobe)) return Color(0.0f);
  const bool up = woIn.z > 0;
  const Vec3 o = up ? woIn : flipZ(woIn), i = up ? wiIn : flipZ(wiIn);
  const float eta = up ? eta_ : 1.0f / eta_;
  if (i.z > 0) {
    Vec3 m = normalize(o + i);
    float F = fresnelDielectric(dot(o, m), eta);
    // f |cos theta_i| = F D G / (4 |o.z|)   (Walter eq. 20)
    return specR_.at(ctx.uv) * (F * dist.D(m) * dist.G(o, i, m) / (4.0f * o.z));
  }
  Vec3 m = refractionHalf(o, i, eta);
  float om = dot(o, m), im = dot(i, m);
  if (om <= 0 || im >= 0) return Color(0.0f);  // a microfacet seen from behind
  float F = fresnelDielectric(om, eta);
  float denom = om + eta * im;
  // f |cos theta_i| = |i.m| |o.m| (1 - F) D G / (|o.z| (o.m + eta i.m)^2)   (Walter eq. 21;
  // radiance from wi's side is compressed by (n_o / n_i)^2 = 1 / eta^2 on crossing, which
  // eq. 21's eta_o^2 numerator carries; importance is not)
  float v = -im * om * (1.0f - F) * dist.D(m) * dist.G(o, i, m) / (o.z * denom * denom);
  if (ctx.mode == TransportMode::Importance) v *= eta * eta;
  return specT_.at(ctx.uv) * v;
}

float RoughDielectricBSDF::pdf(const Vec3& woIn, const Vec3& wiIn, const BSDFContext& ctx) const {
  const MicrofacetDistribution dist = dist_.at(ctx.uv);
  if (woIn.z == 0 || wiIn.z == 0 || !ctx.wants(kGlossyLobe)) return 0.0f;
  const bool up = woIn.z > 0;
  const Vec3 o = up ? woIn : flipZ(woIn), i = up ? wiIn : flipZ(wiIn);
  const float eta = up ? eta_ : 1.0f / eta_;
  if (i.z > 0) {
    Vec3 m = normalize(o + i);
    float om = dot(o, m);
    if (om <= 0) return 0.0f;
    // Reflection is chosen with probability F; Jacobian 1 / (4 o.m)   (Walter eq. 14)
    return dist.pdfVisible(o, m) * fresnelDielectric(om, eta) / (4.0f * om);
  }
  Vec3 m = refractionHalf(o, i, eta);
  float om = dot(o, m), im = dot(i, m);
  if (om <= 0 || im >= 0) return 0.0f;
  float denom = om + eta * im;
  // Refraction with probability 1 - F; Jacobian eta^2 |i.m| / (o.m + eta i.m)^2 (eq. 17)
  return dist.pdfVisible(o, m) * (1.0f - fresnelDielectric(om, eta)) * eta * eta * -im /
         (denom * denom);
}

bool RoughDielectricBSDF::sample(const Vec3& woIn, Vec2 u, float uLobe, const BSDFContext& ctx,
                                 BSDFSample& out) const {
  const MicrofacetDistribution dist = dist_.at(ctx.uv);
  if (woIn.z == 0 || !ctx.wants(kGlossyLobe)) return false;
  const bool up = woIn.z > 0;
  const Vec3 o = up ? woIn : flipZ(woIn);
  const float eta = up ? eta_ : 1.0f / eta_;
  Vec3 m = dist.sampleVisible(o, u);
  float om = dot(o, m);
  if (om <= 0) return false;
  float F = fresnelDielectric(om, eta);
  Vec3 i;
  if (uLobe < F) {
    i = reflectAbout(o, m);
    if (i.z <= 0) return false;
    out.weight = specR_.at(ctx.uv) * dist.G1(i, m);  // (F D G / 4 o.z) / (F D_o(m) / 4 o.m)
    out.transmitted = false;
  } else {
    if (!refractThrough(o, m, eta, i) || i.z >= 0) return false;
    float g = dist.G1(i, m);
    if (ctx.mode == TransportMode::Radiance) g /= eta * eta;
    out.weight = specT_.at(ctx.uv) * g;
    out.transmitted = true;
  }
  out.wi = up ? i : flipZ(i);
  out.pdf = pdf(woIn, out.wi, ctx);
  if (!(out.pdf > 0)) return false;
  out.delta = false;
  out.lobe = kGlossyLobe;
  return true;
}

std::string RoughDielectricBSDF::describe() const {
  return fmt::format("roughdielectric {} eta={}", dist_.describe(), eta_);
}

}  // namespace haze
