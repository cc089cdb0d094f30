#include "scene/bsdf.h"

#include <fmt/format.h>

#include <cmath>

#include "core/sampling.h"
#include "geometry/accel.h"
#include "scene/fresnel.h"

namespace haze {

Vec3 BSDF::shadingNormal(const SurfaceHit& hit, const Vec3&) const { return hit.ns; }
namespace {
std::string colorStr(const Color& c) { return fmt::format("({}, {}, {})", c.r, c.g, c.b); }
}  // namespace

// --- diffuse (Lambert) ---
Color DiffuseBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0 || !ctx.wants(kDiffuseLobe)) return Color(0.0f);
  return r_.at(ctx.uv) * (kInvPi * wi.z);
}
float DiffuseBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  return wo.z > 0 && ctx.wants(kDiffuseLobe) ? cosineHemispherePdf(wi.z) : 0.0f;
}
bool DiffuseBSDF::sample(const Vec3& wo, Vec2 u, float, const BSDFContext& ctx,
                         BSDFSample& out) const {
  if (wo.z <= 0 || !ctx.wants(kDiffuseLobe)) return false;
  out.wi = sampleCosineHemisphere(u);
  out.pdf = cosineHemispherePdf(out.wi.z);
  if (out.pdf <= 0) return false;
  out.weight = r_.at(ctx.uv);
  out.delta = false;
  out.transmitted = false;
  out.lobe = kDiffuseLobe;
  return true;
}
std::string DiffuseBSDF::describe() const { return "diffuse reflectance=" + r_.describe(); }

// --- smooth dielectric ---
bool DielectricBSDF::sample(const Vec3& wo, Vec2, float uLobe, const BSDFContext& ctx,
                            BSDFSample& out) const {
  if (!ctx.wants(kDeltaLobe)) return false;
  float cosT = 0;
  float F = fresnelDielectric(wo.z, eta_, &cosT);
  out.delta = true;
  out.lobe = kDeltaLobe;
  out.pdf = 1;
  if (uLobe < F) {
    out.wi = {-wo.x, -wo.y, wo.z};
    out.weight = specR_.at(ctx.uv);
    out.transmitted = false;
    return true;
  }
  // Refraction: n_i sin_i = n_t sin_t; the tangential part scales by n_i / n_t.
  float etaRel = wo.z > 0 ? eta_ : 1.0f / eta_;  // n_t / n_i
  float inv = 1.0f / etaRel;
  out.wi = {-wo.x * inv, -wo.y * inv, wo.z > 0 ? -cosT : cosT};
  out.transmitted = true;
  // Radiance is compressed into the smaller solid angle: L_t = L_i (n_t / n_i)^2, so a
  // radiance path gathering through the interface is scaled by (n_i / n_t)^2 when read
  // from wo's side (Veach 1997, section 5.2). Importance (photon power) is not.
  out.weight = specT_.at(ctx.uv);
  if (ctx.mode == TransportMode::Radiance) out.weight *= inv * inv;
  return true;
}
std::string DielectricBSDF::describe() const { return fmt::format("dielectric eta={}", eta_); }

// --- thin dielectric ---
bool ThinDielectricBSDF::sample(const Vec3& wo, Vec2, float uLobe, const BSDFContext& ctx,
                                BSDFSample& out) const {
  if (!ctx.wants(kDeltaLobe)) return false;
  const float R = reflectance(std::abs(wo.z));
  out.delta = true;
  out.lobe = kDeltaLobe;
  out.pdf = 1;
  if (uLobe < R) {
    out.wi = {-wo.x, -wo.y, wo.z};
    out.weight = specR_.at(ctx.uv);
    out.transmitted = false;
  } else {
    out.wi = -wo;
    out.weight = specT_.at(ctx.uv);
    out.transmitted = true;
    out.passedThrough = true;
  }
  return true;
}
float ThinDielectricBSDF::reflectance(float cosTheta) const {
  const float F = fresnelDielectric(cosTheta, eta_);
  // Sum of the geometric series of interreflections inside the sheet.
  return F < 1.0f ? 2.0f * F / (1.0f + F) : 1.0f;
}
Color ThinDielectricBSDF::passThrough(const Vec3& wo, const BSDFContext& ctx) const {
  if (!ctx.wants(kDeltaLobe)) return Color(0.0f);
  return specT_.at(ctx.uv) * (1.0f - reflectance(std::abs(wo.z)));
}
std::string ThinDielectricBSDF::describe() const {
  return fmt::format("thindielectric eta={}", eta_);
}

// --- smooth conductor ---
bool ConductorBSDF::sample(const Vec3& wo, Vec2, float, const BSDFContext& ctx,
                           BSDFSample& out) const {
  if (wo.z <= 0 || !ctx.wants(kDeltaLobe)) return false;
  out.wi = {-wo.x, -wo.y, wo.z};
  out.delta = true;
  out.lobe = kDeltaLobe;
  out.pdf = 1;
  out.transmitted = false;
  const Color r = specR_.at(ctx.uv);
  out.weight = mirror_ ? r : r * fresnelConductor(wo.z, eta_, k_);
  return true;
}
std::string ConductorBSDF::describe() const {
  if (mirror_) return "conductor (mirror) specularReflectance=" + specR_.describe();
  return "conductor eta=" + colorStr(eta_) + " k=" + colorStr(k_);
}

// --- smooth plastic ---
PlasticBSDF::PlasticBSDF(float eta, const SpectrumParam& diffuse, const SpectrumParam& specular,
                         bool nonlinear)
    : eta_(eta), diffuse_(diffuse), specular_(specular), nonlinear_(nonlinear) {
  fdrInt_ = fresnelDiffuseReflectance(1.0f / eta_);
  specWeight_ = plasticSpecularWeight(specular_, diffuse_);
}

float PlasticBSDF::specularProbability(float Fi) const {
  float s = Fi * specWeight_, d = (1.0f - Fi) * (1.0f - specWeight_);
  return s + d > 0 ? s / (s + d) : 0.0f;
}

Color PlasticBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0 || !ctx.wants(kDiffuseLobe)) return Color(0.0f);
  float Fo = fresnelDielectric(wo.z, eta_), Fi = fresnelDielectric(wi.z, eta_);
  return plasticBase(diffuse_.at(ctx.uv), fdrInt_, nonlinear_) *
         (kInvPi * wi.z * (1.0f - Fi) * (1.0f - Fo) / (eta_ * eta_));
}

float PlasticBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0 || !ctx.wants(kDiffuseLobe)) return 0.0f;
  float Fo = fresnelDielectric(wo.z, eta_);
  const float pDiffuse = ctx.wants(kDeltaLobe) ? 1.0f - specularProbability(Fo) : 1.0f;
  return cosineHemispherePdf(wi.z) * pDiffuse;
}

bool PlasticBSDF::sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                         BSDFSample& out) const {
  const bool spec = ctx.wants(kDeltaLobe), diff = ctx.wants(kDiffuseLobe);
  if (wo.z <= 0 || !(spec || diff)) return false;
  float Fo = fresnelDielectric(wo.z, eta_);
  float pSpec = !diff ? 1.0f : spec ? specularProbability(Fo) : 0.0f;
  out.transmitted = false;
  if (uLobe < pSpec) {
    out.wi = {-wo.x, -wo.y, wo.z};
    out.delta = true;
    out.lobe = kDeltaLobe;
    out.pdf = 1;
    out.weight = specular_.at(ctx.uv) * (Fo / pSpec);
    return true;
  }
  out.wi = sampleCosineHemisphere(u);
  out.delta = false;
  out.lobe = kDiffuseLobe;
  out.pdf = pdf(wo, out.wi, ctx);
  if (out.pdf <= 0) return false;
  out.weight = eval(wo, out.wi, ctx) / out.pdf;
  return true;
}
std::string PlasticBSDF::describe() const {
  return fmt::format("plastic eta={} diffuseReflectance={} specularReflectance={}", eta_,
                     diffuse_.describe(), specular_.describe());
}

// --- two-sided wrapper ---
namespace {
Vec3 flipZ(const Vec3& v) { return {v.x, v.y, -v.z}; }
}  // namespace
Color TwoSidedBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  return wo.z < 0 ? inner_->eval(flipZ(wo), flipZ(wi), ctx) : inner_->eval(wo, wi, ctx);
}
float TwoSidedBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  return wo.z < 0 ? inner_->pdf(flipZ(wo), flipZ(wi), ctx) : inner_->pdf(wo, wi, ctx);
}
bool TwoSidedBSDF::sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                          BSDFSample& out) const {
  if (wo.z >= 0) return inner_->sample(wo, u, uLobe, ctx, out);
  if (!inner_->sample(flipZ(wo), u, uLobe, ctx, out)) return false;
  out.wi = flipZ(out.wi);
  return true;
}
Color TwoSidedBSDF::passThrough(const Vec3& wo, const BSDFContext& ctx) const {
  return inner_->passThrough(wo.z >= 0 ? wo : flipZ(wo), ctx);
}

}  // namespace haze
