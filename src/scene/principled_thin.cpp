// Mitsuba 3's `principledthin`: Burley 2015's thin surface (section 4): a GGX specular
// reflection and a transmission through the sheet (the reflection mirrored to the other
// side, its roughness scaled by the index, figure 15), both weighted by spec_trans; a
// Disney diffuse with sheen and a Lambertian transmission, shared by diff_trans.
//
// The BSDF is the same from both sides: both directions are negated when wo is below.
#include <fmt/format.h>

#include "scene/fresnel.h"
#include "scene/principled_terms.h"

namespace haze {

using namespace principled;

namespace {

Vec3 mirrorZ(const Vec3& v) { return {v.x, v.y, std::abs(v.z)}; }

// The transmission's roughness: Burley 2015, figure 15 ((0.65 eta - 0.35) roughness).
MicrofacetDistribution transmissionDistribution(const PrincipledPoint& p) {
  return principledDistribution((0.65f * p.etaThin - 0.35f) * p.roughness, p.anisotropic);
}

}  // namespace

// The sampling strategies' probabilities: the specular reflection and transmission by
// half of spec_trans each, the diffuse reflection and transmission by (1 - spec_trans)
// shared by diff_trans / 2, each times its sampling rate, as Mitsuba 3's.
struct PrincipledThinBSDF::Weights {
  float specR = 0, specT = 0, diffR = 0, diffT = 0;
  bool any() const { return specR + specT + diffR + diffT > 0; }
};

PrincipledThinBSDF::Weights PrincipledThinBSDF::weights(const PrincipledPoint& p,
                                                        const BSDFContext& ctx) const {
  Weights w;
  const float dt = 0.5f * p.diffTrans;
  if (ctx.wants(kGlossyLobe)) {
    w.specR = 0.5f * p.specTrans * in_.specularRate;
    w.specT = 0.5f * p.specTrans * in_.specularTransRate;
  }
  if (ctx.wants(kDiffuseLobe)) {
    w.diffR = (1.0f - p.specTrans) * (1.0f - dt) * in_.diffuseRate;
    w.diffT = (1.0f - p.specTrans) * dt * in_.diffuseTransRate;
  }
  float total = w.specR + w.specT + w.diffR + w.diffT;
  if (total > 0) {
    w.specR /= total;
    w.specT /= total;
    w.diffR /= total;
    w.diffT /= total;
  }
  return w;
}

Color PrincipledThinBSDF::eval(const Vec3& woIn, const Vec3& wiIn, const BSDFContext& ctx) const {
  if (woIn.z == 0 || wiIn.z == 0) return Color(0.0f);
  const PrincipledPoint p = PrincipledPoint::at(in_, ctx.uv);
  const float sign = woIn.z > 0 ? 1.0f : -1.0f;
  const Vec3 o = woIn * sign, i = wiIn * sign;
  const float st = p.specTrans, dt = 0.5f * p.diffTrans;
  const Vec3 h = normalize(o + mirrorZ(i));  // the reflection's half vector, for both sides
  const float oh = dot(o, h), ih = dot(i, h);
  Color value(0.0f);
  if (ctx.wants(kGlossyLobe) && st > 0 && oh > 0) {
    float F = fresnelDielectric(oh, p.etaThin);
    if (i.z > 0 && ih > 0) {
      // The tint moves F towards a Schlick term of the base's hue.
      Color fr(F);
      if (p.specTint > 0)
        fr = lerp(fr, schlickFresnel(tintColor(p.base) * schlickR0(p.etaThin), oh, p.etaThin),
                  p.specTint);
      const MicrofacetDistribution d = principledDistribution(p.roughness, p.anisotropic);
      value += fr * (st * d.D(h) * d.G(o, i, h) / (4.0f * o.z));
    } else if (i.z < 0 && ih < 0) {
      const MicrofacetDistribution d = transmissionDistribution(p);
      value += p.base * (st * (1.0f - F) * d.D(h) * d.G(o, i, h) / (4.0f * o.z));
    }
  }
  if (ctx.wants(kDiffuseLobe) && st < 1) {
    if (i.z > 0 && dt < 1) {
      float cosD = dot(h, i);
      value += p.base * ((1.0f - st) * (1.0f - dt) * i.z * kInvPi *
                         disneyDiffuse(o.z, i.z, cosD, p.roughness, p.flatness));
      if (p.sheen > 0)
        value += sheenColor(p) *
                 (p.sheen * (1.0f - st) * (1.0f - dt) * schlickWeight(std::abs(cosD)) * i.z);
    } else if (i.z < 0 && dt > 0) {
      value += p.base * ((1.0f - st) * dt * kInvPi * -i.z);
    }
  }
  return value;
}

float PrincipledThinBSDF::pdf(const Vec3& woIn, const Vec3& wiIn, const BSDFContext& ctx) const {
  if (woIn.z == 0 || wiIn.z == 0) return 0.0f;
  const PrincipledPoint p = PrincipledPoint::at(in_, ctx.uv);
  const float sign = woIn.z > 0 ? 1.0f : -1.0f;
  const Vec3 o = woIn * sign, i = wiIn * sign;
  const Weights w = weights(p, ctx);
  if (!w.any()) return 0.0f;
  const Vec3 ir = mirrorZ(i), h = normalize(o + ir);
  const float oh = dot(o, h), ih = dot(i, h);
  // The mirrored direction's Jacobian 1 / (4 |ir.h|)   (Walter eq. 14)
  const float jacobian = 1.0f / (4.0f * std::abs(dot(ir, h)));
  float pdf = 0;
  if (i.z > 0) {
    pdf += w.diffR * i.z * kInvPi;
    if (w.specR > 0 && oh > 0 && ih > 0)
      pdf +=
          w.specR * principledDistribution(p.roughness, p.anisotropic).pdfVisible(o, h) * jacobian;
  } else {
    pdf += w.diffT * -i.z * kInvPi;
    if (w.specT > 0 && oh > 0 && ih < 0)
      pdf += w.specT * transmissionDistribution(p).pdfVisible(o, h) * jacobian;
  }
  return pdf;
}

bool PrincipledThinBSDF::sample(const Vec3& woIn, Vec2 u, float uLobe, const BSDFContext& ctx,
                                BSDFSample& out) const {
  if (woIn.z == 0) return false;
  const PrincipledPoint p = PrincipledPoint::at(in_, ctx.uv);
  const float sign = woIn.z > 0 ? 1.0f : -1.0f;
  const Vec3 o = woIn * sign;
  const Weights w = weights(p, ctx);
  if (!w.any()) return false;
  Vec3 i;
  if (uLobe < w.specR + w.specT) {
    const bool transmit = uLobe >= w.specR;
    const MicrofacetDistribution d =
        transmit ? transmissionDistribution(p) : principledDistribution(p.roughness, p.anisotropic);
    Vec3 m = d.sampleVisible(o, u);
    if (dot(o, m) <= 0) return false;
    i = reflectAbout(o, m);
    if (i.z <= 0) return false;
    if (transmit) {
      i.z = -i.z;
      if (dot(i, m) >= 0) return false;  // eval's sidedness test would give it nothing
    }
    out.lobe = kGlossyLobe;
  } else {
    i = sampleCosineHemisphere(u);
    if (uLobe >= w.specR + w.specT + w.diffR) i.z = -i.z;
    out.lobe = kDiffuseLobe;
  }
  return completeSample(*this, woIn, i * sign, ctx, out);
}

std::string PrincipledThinBSDF::describe() const {
  const Color b = in_.baseColor.average();
  return fmt::format("principledthin base_color=({}, {}, {}){}", b.r, b.g, b.b,
                     in_.baseColor.textured() ? " (textured)" : "");
}

}  // namespace haze
