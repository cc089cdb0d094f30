// Mitsuba 3's `principled`: a Disney diffuse with retro-reflection, flattening and sheen
// (Burley 2012, section 5.3; Burley 2015, section 3), a GGX specular lobe that reflects
// and, by spec_trans, refracts (Walter et al. 2007, eqs. 20 and 21), tinted and made
// metallic by Schlick terms, and a GTR1 clearcoat (Burley 2012, appendix B.2).
//
// Everything is computed with wo flipped into the upper hemisphere; `front` says whether
// it was there, and etaPath is the index of the other side over wo's.
#include <fmt/format.h>

#include "scene/fresnel.h"
#include "scene/principled_terms.h"

namespace haze {

using namespace principled;

PrincipledPoint PrincipledPoint::at(const PrincipledInputs& in, Vec2 uv) {
  auto one = [&](const SpectrumParam& s) { return s.at(uv).luminance(); };
  return {in.baseColor.at(uv), one(in.roughness), one(in.anisotropic),    one(in.metallic),
          one(in.specTrans),   one(in.specTint),  one(in.sheen),          one(in.sheenTint),
          one(in.flatness),    one(in.clearcoat), one(in.clearcoatGloss), one(in.diffTrans),
          one(in.etaThin)};
}

MicrofacetDistribution principledDistribution(float roughness, float anisotropic) {
  float r2 = roughness * roughness;
  float aspect = std::sqrt(std::max(0.0f, 1.0f - 0.9f * anisotropic));
  if (!(aspect > 0)) aspect = 1e-4f;
  return {MicrofacetDistribution::Type::GGX, std::max(0.001f, r2 / aspect),
          std::max(0.001f, r2 * aspect)};
}

namespace {

Vec3 flipZ(const Vec3& v) { return {v.x, v.y, -v.z}; }

// The directions with wo's side up.
struct UpFrame {
  UpFrame(const Vec3& wo, const Vec3& wi, float eta)
      : front(wo.z > 0),
        o(front ? wo : flipZ(wo)),
        i(front ? wi : flipZ(wi)),
        etaPath(front ? eta : 1.0f / eta) {}
  bool front;
  Vec3 o, i;
  float etaPath;
};

// The refraction's half vector, on o's side (Walter eq. 16).
Vec3 refractionHalf(const Vec3& o, const Vec3& i, float etaPath) {
  Vec3 m = normalize(o + etaPath * i);
  return m.z < 0 ? -m : m;
}

float clearcoatAlpha(const PrincipledPoint& p) { return lerp(0.1f, 0.001f, p.clearcoatGloss); }

// The specular lobe's Fresnel factor on the front side: the dielectric's, less what the
// metallic and tint weights take, plus their Schlick terms (the metallic one towards the
// base colour, the tint's towards its hue at the dielectric's R0).
Color frontFresnel(const PrincipledPoint& p, float fDielectric, float cosOH, float eta) {
  Color f = Color((1.0f - p.metallic) * (1.0f - p.specTint) * fDielectric);
  if (p.metallic > 0) f += p.metallic * schlickFresnel(p.base, cosOH, eta);
  if (p.specTint > 0)
    f += (1.0f - p.metallic) * p.specTint *
         schlickFresnel(tintColor(p.base) * schlickR0(eta), cosOH, eta);
  return f;
}

}  // namespace

// The probability of each sampling strategy (zero for lobes ctx leaves out): the
// diffuse by the diffuse weight, the clearcoat by a quarter of its weight (its share of
// the energy), the specular lobe (reflection and refraction together) by 1, each times
// its sampling rate, as Mitsuba 3's. From the back only the specular lobe, if it refracts.
struct PrincipledBSDF::Weights {
  float diffuse = 0, clearcoat = 0, specular = 0;
  bool any() const { return diffuse + clearcoat + specular > 0; }
};

PrincipledBSDF::Weights PrincipledBSDF::weights(const PrincipledPoint& p, bool front,
                                                const BSDFContext& ctx) const {
  Weights w;
  const float brdf = (1.0f - p.metallic) * (1.0f - p.specTrans);
  const float bsdf = (1.0f - p.metallic) * p.specTrans;
  if (front && ctx.wants(kDiffuseLobe)) w.diffuse = brdf * in_.diffuseRate;
  if (front && ctx.wants(kGlossyLobe) && p.clearcoat > 0)
    w.clearcoat = 0.25f * p.clearcoat * in_.clearcoatRate;
  if (ctx.wants(kGlossyLobe) && (front || bsdf > 0)) w.specular = in_.specularRate;
  float total = w.diffuse + w.clearcoat + w.specular;
  if (total > 0) {
    w.diffuse /= total;
    w.clearcoat /= total;
    w.specular /= total;
  }
  return w;
}

Color PrincipledBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z == 0 || wi.z == 0) return Color(0.0f);
  const PrincipledPoint p = PrincipledPoint::at(in_, ctx.uv);
  const UpFrame f(wo, wi, in_.eta);
  const Vec3 &o = f.o, &i = f.i;
  const float brdf = (1.0f - p.metallic) * (1.0f - p.specTrans);
  const float bsdf = (1.0f - p.metallic) * p.specTrans;
  const MicrofacetDistribution dist = principledDistribution(p.roughness, p.anisotropic);
  Color value(0.0f);
  if (i.z < 0) {  // refraction
    if (!ctx.wants(kGlossyLobe) || !(bsdf > 0)) return value;
    Vec3 h = refractionHalf(o, i, f.etaPath);
    float oh = dot(o, h), ih = dot(i, h);
    if (oh <= 0 || ih >= 0) return value;
    float F = fresnelDielectric(oh, f.etaPath);
    if (F >= 1) return value;
    float denom = oh + f.etaPath * ih;
    // (1 - F) D G |o.h| |i.h| / (|o.z| (o.h + eta i.h)^2)   (Walter eq. 21, times |i.z|;
    // radiance; importance gains eta^2), tinted by the base colour's square root.
    float t = (1.0f - F) * dist.D(h) * dist.G(o, i, h) * oh * -ih / (o.z * denom * denom);
    if (ctx.mode == TransportMode::Importance) t *= f.etaPath * f.etaPath;
    Color tint(std::sqrt(p.base.r), std::sqrt(p.base.g), std::sqrt(p.base.b));
    return tint * (bsdf * t);
  }
  const Vec3 h = normalize(o + i);
  const float oh = dot(o, h), ih = dot(i, h);
  const bool facing = oh > 0 && ih > 0;
  if (ctx.wants(kGlossyLobe) && facing) {
    float F = fresnelDielectric(oh, f.etaPath);
    if (F > 0) {
      Color fr = f.front ? frontFresnel(p, F, oh, in_.eta) : Color(bsdf * F);
      // F D G / (4 |o.z|)   (Walter eq. 20, times |i.z|)
      value += fr * (dist.D(h) * dist.G(o, i, h) / (4.0f * o.z));
    }
    if (f.front && p.clearcoat > 0) {
      // Mitsuba 3's clearcoat: 0.25 clearcoat F_schlick(0.04) D_GTR1 G |i.z|, without the
      // microfacet model's 1 / (4 |o.z| |i.z|) (Burley 2012 has it).
      float fcc = schlickFresnel(0.04f, oh, in_.eta);
      float g = clearcoatG1(o, h) * clearcoatG1(i, h);
      value += Color(0.25f * p.clearcoat * fcc * Gtr1(clearcoatAlpha(p)).D(h) * g * i.z);
    }
  }
  if (ctx.wants(kDiffuseLobe) && f.front && brdf > 0) {
    float cosD = dot(h, i);
    value +=
        p.base * (brdf * i.z * kInvPi * disneyDiffuse(o.z, i.z, cosD, p.roughness, p.flatness));
    if (p.sheen > 0 && p.metallic < 1)
      value +=
          sheenColor(p) * (p.sheen * (1.0f - p.metallic) * schlickWeight(std::abs(cosD)) * i.z);
  }
  return value;
}

float PrincipledBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (wo.z == 0 || wi.z == 0) return 0.0f;
  const PrincipledPoint p = PrincipledPoint::at(in_, ctx.uv);
  const UpFrame f(wo, wi, in_.eta);
  const Vec3 &o = f.o, &i = f.i;
  const Weights w = weights(p, f.front, ctx);
  if (!w.any()) return 0.0f;
  const float bsdf = (1.0f - p.metallic) * p.specTrans;
  const MicrofacetDistribution dist = principledDistribution(p.roughness, p.anisotropic);
  float pdf = 0;
  if (i.z < 0) {
    if (!(bsdf > 0) || w.specular == 0) return 0.0f;
    Vec3 h = refractionHalf(o, i, f.etaPath);
    float oh = dot(o, h), ih = dot(i, h);
    if (oh <= 0 || ih >= 0) return 0.0f;
    float F = fresnelDielectric(oh, f.etaPath);
    float pT = f.front ? bsdf * (1.0f - F) : 1.0f - F;
    float denom = oh + f.etaPath * ih;
    // Jacobian eta^2 |i.h| / (o.h + eta i.h)^2   (Walter eq. 17)
    return w.specular * pT * dist.pdfVisible(o, h) * f.etaPath * f.etaPath * -ih / (denom * denom);
  }
  pdf += w.diffuse * cosineHemispherePdf(i.z);
  const Vec3 h = normalize(o + i);
  const float oh = dot(o, h), ih = dot(i, h);
  if (oh > 0 && ih > 0) {
    float F = fresnelDielectric(oh, f.etaPath);
    float pR = f.front ? 1.0f - bsdf * (1.0f - F) : F;
    // Jacobian 1 / (4 o.h)   (Walter eq. 14)
    pdf += w.specular * pR * dist.pdfVisible(o, h) / (4.0f * oh);
    if (w.clearcoat > 0) pdf += w.clearcoat * Gtr1(clearcoatAlpha(p)).D(h) * h.z / (4.0f * oh);
  }
  return pdf;
}

bool PrincipledBSDF::sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                            BSDFSample& out) const {
  if (wo.z == 0) return false;
  const PrincipledPoint p = PrincipledPoint::at(in_, ctx.uv);
  const UpFrame f(wo, wo, in_.eta);
  const Vec3& o = f.o;
  const Weights w = weights(p, f.front, ctx);
  if (!w.any()) return false;
  Vec3 i;
  if (uLobe < w.diffuse) {
    i = sampleCosineHemisphere(u);
    out.lobe = kDiffuseLobe;
  } else if (uLobe < w.diffuse + w.clearcoat) {
    Vec3 m = Gtr1(clearcoatAlpha(p)).sample(u);
    if (dot(o, m) <= 0) return false;
    i = reflectAbout(o, m);
    if (i.z <= 0) return false;
    out.lobe = kGlossyLobe;
  } else {
    // Within the specular lobe: reflect with the probability pdf() gives it at m.
    float s = (uLobe - w.diffuse - w.clearcoat) / w.specular;
    const float bsdf = (1.0f - p.metallic) * p.specTrans;
    Vec3 m = principledDistribution(p.roughness, p.anisotropic).sampleVisible(o, u);
    float om = dot(o, m);
    if (om <= 0) return false;
    float F = fresnelDielectric(om, f.etaPath);
    float pR = f.front ? 1.0f - bsdf * (1.0f - F) : F;
    if (s < pR) {
      i = reflectAbout(o, m);
      if (i.z <= 0) return false;
    } else if (!refractThrough(o, m, f.etaPath, i) || i.z >= 0) {
      return false;
    }
    out.lobe = kGlossyLobe;
  }
  return completeSample(*this, wo, f.front ? i : flipZ(i), ctx, out);
}

std::string PrincipledBSDF::describe() const {
  const Color b = in_.baseColor.average();
  return fmt::format("principled base_color=({}, {}, {}){} eta={}", b.r, b.g, b.b,
                     in_.baseColor.textured() ? " (textured)" : "", in_.eta);
}

}  // namespace haze
