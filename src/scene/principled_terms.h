// The terms the two principled BSDFs share (principled.cpp, principled_thin.cpp), in the
// local frame with the viewer's side up: Schlick's Fresnel weight, the Disney diffuse
// with its retro-reflection and Hanrahan-Krueger flattening, the sheen, the GTR1
// clearcoat distribution.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/sampling.h"
#include "core/vec.h"
#include "scene/principled.h"

namespace haze::principled {

inline float lerp(float a, float b, float t) { return a + t * (b - a); }
inline Color lerp(const Color& a, const Color& b, float t) { return a + (b - a) * t; }

// (1 - cos)^5, Schlick 1994's weight of the grazing part.
inline float schlickWeight(float cosTheta) {
  float m = std::clamp(1.0f - cosTheta, 0.0f, 1.0f);
  float m2 = m * m;
  return m2 * m2 * m;
}

// Reflectance at normal incidence of an interface of relative index eta.
inline float schlickR0(float eta) {
  float r = (eta - 1.0f) / (eta + 1.0f);
  return r * r;
}

// Schlick's approximation R0 + (1 - R0) (1 - cos)^5 for light arriving at cosine
// cosThetaI > 0 on an interface of relative index eta; entering a less dense side
// (eta < 1) it takes the refracted angle's cosine, as Mitsuba 3 does.
template <class T>
T schlickFresnel(const T& r0, float cosThetaI, float eta) {
  float c = cosThetaI;
  if (!(eta > 1.0f)) {
    float sin2 = (1.0f - cosThetaI * cosThetaI) / (eta * eta);
    c = std::sqrt(std::max(0.0f, 1.0f - sin2));
  }
  float w = schlickWeight(c);
  return r0 + (T(1.0f) - r0) * w;
}

// The base colour over its luminance (1 where black): the hue a tint moves towards.
inline Color tintColor(const Color& base) {
  float lum = base.luminance();
  return lum > 0 ? base / lum : Color(1.0f);
}

// Burley 2012's diffuse times pi / albedo, with retro-reflection (section 5.3) and, by
// `flatness`, Burley 2015's Hanrahan-Krueger flattening (section 3.4, 1.25 (Fss (1 /
// (cos_o + cos_i) - 0.5) + 0.5)). cosO, cosI are the two directions' |cosines|, cosD the
// cosine between wi and the half vector.
inline float disneyDiffuse(float cosO, float cosI, float cosD, float roughness, float flatness) {
  float fo = schlickWeight(cosI), fi = schlickWeight(cosO);
  float diffuse = (1.0f - 0.5f * fi) * (1.0f - 0.5f * fo);
  float rr = 2.0f * roughness * cosD * cosD;
  float retro = rr * (fo + fi + fo * fi * (rr - 1.0f));
  if (flatness == 0) return diffuse + retro;
  float fss90 = 0.5f * rr;
  float fss = lerp(1.0f, fss90, fo) * lerp(1.0f, fss90, fi);
  float ss = 1.25f * (fss * (1.0f / (cosO + cosI) - 0.5f) + 0.5f);
  return lerp(diffuse + retro, ss, flatness);
}

// The sheen's colour factor: white tinted towards the base's hue by sheenTint.
inline Color sheenColor(const PrincipledPoint& p) {
  return p.sheenTint > 0 ? lerp(Color(1.0f), tintColor(p.base), p.sheenTint) : Color(1.0f);
}

// GTR1, Burley 2012's "generalized Trowbridge-Reitz" with gamma 1 (appendix B.2):
// D(m) = (alpha^2 - 1) / (pi ln(alpha^2) (1 + (alpha^2 - 1) cos^2 theta_m)).
struct Gtr1 {
  explicit Gtr1(float a) : alpha2(a * a) {}
  float D(const Vec3& m) const {
    if (m.z <= 0) return 0.0f;
    return (alpha2 - 1.0f) / (kPi * std::log(alpha2) * (1.0f + (alpha2 - 1.0f) * m.z * m.z));
  }
  // Draws m with density D(m) cos theta_m: cos^2 = (1 - alpha^2^(1 - u)) / (1 - alpha^2).
  Vec3 sample(Vec2 u) const {
    float cos2 = (1.0f - std::pow(alpha2, 1.0f - u.y)) / (1.0f - alpha2);
    float c = std::sqrt(std::clamp(cos2, 0.0f, 1.0f)), s = std::sqrt(std::max(0.0f, 1.0f - c * c));
    float phi = 2.0f * kPi * u.x;
    return {s * std::cos(phi), s * std::sin(phi), c};
  }
  float alpha2;
};

// The clearcoat's masking of one direction: Smith's G1 of an isotropic GGX of roughness
// 0.25 (Burley 2012, appendix B.2), with the sidedness test of the microfacet normal.
inline float clearcoatG1(const Vec3& v, const Vec3& m) {
  if (dot(v, m) * v.z <= 0) return 0.0f;
  float c2 = v.z * v.z;
  if (c2 >= 1.0f) return 1.0f;
  float tan2 = (1.0f - c2) / c2;
  return 2.0f / (1.0f + std::sqrt(1.0f + 0.0625f * tan2));
}

// Completes a sample that one of the lobes drew as wi: its density is pdf()'s over every
// strategy (so that the mixture is exact) and its weight eval() / pdf().
inline bool completeSample(const BSDF& bsdf, const Vec3& wo, const Vec3& wi, const BSDFContext& ctx,
                           BSDFSample& out) {
  out.wi = wi;
  out.pdf = bsdf.pdf(wo, wi, ctx);
  if (!(out.pdf > 0)) return false;
  out.weight = bsdf.eval(wo, wi, ctx) / out.pdf;
  out.delta = false;
  out.transmitted = wi.z * wo.z < 0;
  return true;
}

}  // namespace haze::principled
