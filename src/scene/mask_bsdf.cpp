#include "scene/mask_bsdf.h"

#include <algorithm>

namespace haze {

float MaskBSDF::scatterProbability(const Color& opacity, const BSDFContext& ctx) const {
  const bool through = ctx.wants(kDeltaLobe);
  const bool inner = (inner_->lobes() & ctx.lobes) != 0;
  if (!through) return inner ? 1.0f : 0.0f;
  if (!inner) return 0.0f;
  return std::clamp(opacity.luminance(), 0.0f, 1.0f);
}

Color MaskBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  return inner_->eval(wo, wi, ctx) * opacity_.at(ctx.uv);
}

float MaskBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  return inner_->pdf(wo, wi, ctx) * scatterProbability(opacity_.at(ctx.uv), ctx);
}

bool MaskBSDF::sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                      BSDFSample& out) const {
  const Color opacity = opacity_.at(ctx.uv);
  const float p = scatterProbability(opacity, ctx);
  if (uLobe < p) {
    // Reuse uLobe, rescaled to [0, 1), for the nested BSDF's own lobe choice.
    if (!inner_->sample(wo, u, std::min(uLobe / p, 0.99999994f), ctx, out)) return false;
    out.weight = out.weight * opacity / p;
    if (!out.delta) out.pdf *= p;
    return true;
  }
  if (!ctx.wants(kDeltaLobe) || !(p < 1)) return false;
  out.wi = -wo;
  out.weight = (Color(1.0f) - opacity) / (1.0f - p);
  out.pdf = 1;
  out.delta = true;
  out.transmitted = true;
  out.passedThrough = true;
  out.lobe = kDeltaLobe;
  return true;
}

Color MaskBSDF::passThrough(const Vec3& wo, const BSDFContext& ctx) const {
  if (!ctx.wants(kDeltaLobe)) return Color(0.0f);
  const Color opacity = opacity_.at(ctx.uv);
  return (Color(1.0f) - opacity) + opacity * inner_->passThrough(wo, ctx);
}

std::string MaskBSDF::describe() const {
  return "mask opacity=" + opacity_.describe() + " of " + inner_->describe();
}

}  // namespace haze
