// Rough diffuse: Oren & Nayar 1994, "Generalization of Lambert's Reflectance Model".
// The full model is their single-scattering approximation (coefficients C1, C2, C3) plus
// the interreflection term; the fast one their qualitative model (A + B ...).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/sampling.h"
#include "scene/rough_bsdfs.h"

namespace haze {

Color RoughDiffuseBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0 || !ctx.wants(kDiffuseLobe)) return Color(0.0f);
  const float sigma = alpha_ * float(M_SQRT1_2), s2 = sigma * sigma;
  const float sinI = std::sqrt(std::max(0.0f, 1.0f - wi.z * wi.z));
  const float sinO = std::sqrt(std::max(0.0f, 1.0f - wo.z * wo.z));
  // cos(phi_i - phi_o)
  float cosPhi = 0;
  if (sinI > 1e-6f && sinO > 1e-6f)
    cosPhi = std::clamp((wi.x * wo.x + wi.y * wo.y) / (sinI * sinO), -1.0f, 1.0f);
  // alpha = max(theta_i, theta_o), beta = min(theta_i, theta_o)
  const bool iSteeper = wi.z > wo.z;  // theta_i < theta_o
  const float sinA = iSteeper ? sinO : sinI, sinB = iSteeper ? sinI : sinO;
  const float cosA = iSteeper ? wo.z : wi.z, cosB = iSteeper ? wi.z : wo.z;
  const float tanB = sinB / cosB;
  if (fast_) {
    // The qualitative model: A + B max(0, cos(phi_i - phi_o)) sin(alpha) tan(beta)
    float A = 1.0f - 0.5f * s2 / (s2 + 0.33f), B = 0.45f * s2 / (s2 + 0.09f);
    return r_.at(ctx.uv) * (kInvPi * wi.z * (A + B * std::max(cosPhi, 0.0f) * sinA * tanB));
  }
  const float a = std::acos(std::clamp(cosA, -1.0f, 1.0f));
  const float b = std::acos(std::clamp(cosB, -1.0f, 1.0f));
  const float k2b = 2.0f * b * kInvPi;
  // The single-scattering coefficients
  const float C1 = 1.0f - 0.5f * s2 / (s2 + 0.33f);
  float C2 = 0.45f * s2 / (s2 + 0.09f) * (cosPhi >= 0 ? sinA : sinA - k2b * k2b * k2b);
  const float t = 4.0f * a * b * kInvPi * kInvPi;
  const float C3 = 0.125f * s2 / (s2 + 0.09f) * t * t;
  const float tanHalf = (sinA + sinB) / (cosA + cosB);  // tan((alpha + beta) / 2)
  float single = C1 + cosPhi * C2 * tanB + (1.0f - std::abs(cosPhi)) * C3 * tanHalf;
  // The interreflection term: 0.17 rho^2 / pi sigma^2 / (sigma^2 + 0.13) [1 - cos (2 beta / pi)^2]
  float inter = 0.17f * s2 / (s2 + 0.13f) * (1.0f - cosPhi * k2b * k2b);
  const Color r = r_.at(ctx.uv);
  return (r * single + r * r * inter) * (kInvPi * wi.z);
}

float RoughDiffuseBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  return wo.z > 0 && ctx.wants(kDiffuseLobe) ? cosineHemispherePdf(wi.z) : 0.0f;
}

bool RoughDiffuseBSDF::sample(const Vec3& wo, Vec2 u, float, const BSDFContext& ctx,
                              BSDFSample& out) const {
  if (wo.z <= 0 || !ctx.wants(kDiffuseLobe)) return false;
  out.wi = sampleCosineHemisphere(u);
  out.pdf = cosineHemispherePdf(out.wi.z);
  if (!(out.pdf > 0)) return false;
  out.weight = eval(wo, out.wi, ctx) / out.pdf;
  out.delta = false;
  out.transmitted = false;
  out.lobe = kDiffuseLobe;
  return true;
}

std::string RoughDiffuseBSDF::describe() const {
  return fmt::format("roughdiffuse reflectance={} alpha={}{}", r_.describe(), alpha_,
                     fast_ ? " (fast approximation)" : "");
}

}  // namespace haze
