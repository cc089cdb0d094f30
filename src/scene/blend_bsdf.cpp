#include "scene/blend_bsdf.h"

#include <algorithm>

namespace haze {

float BlendBSDF::weight(Vec2 uv) const {
  return std::clamp(weight_.at(uv).luminance(), 0.0f, 1.0f);
}

float BlendBSDF::secondProbability(float w, const BSDFContext& ctx) const {
  const bool first = (bsdf_[0]->lobes() & ctx.lobes) != 0 && w < 1;
  const bool second = (bsdf_[1]->lobes() & ctx.lobes) != 0 && w > 0;
  if (first && second) return w;
  return second ? 1.0f : 0.0f;
}

Color BlendBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  const float w = weight(ctx.uv);
  return bsdf_[0]->eval(wo, wi, ctx) * (1.0f - w) + bsdf_[1]->eval(wo, wi, ctx) * w;
}

float BlendBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  const float q = secondProbability(weight(ctx.uv), ctx);
  return bsdf_[0]->pdf(wo, wi, ctx) * (1.0f - q) + bsdf_[1]->pdf(wo, wi, ctx) * q;
}

bool BlendBSDF::sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                       BSDFSample& out) const {
  const float w = weight(ctx.uv);
  const float q = secondProbability(w, ctx);
  const int k = uLobe < q ? 1 : 0;
  const float chosen = k ? q : 1.0f - q;
  if (!(chosen > 0)) return false;
  // Reuse uLobe, rescaled to [0, 1), for the chosen BSDF's own lobe choice.
  const float rest = k ? uLobe / q : (uLobe - q) / (1.0f - q);
  if (!bsdf_[k]->sample(wo, u, std::min(rest, 0.99999994f), ctx, out)) return false;
  if (out.delta) {
    out.weight = out.weight * ((k ? w : 1.0f - w) / chosen);
    out.pdf *= chosen;
    return true;
  }
  out.pdf = pdf(wo, out.wi, ctx);
  if (!(out.pdf > 0)) return false;
  out.weight = eval(wo, out.wi, ctx) / out.pdf;
  return true;
}

Color BlendBSDF::passThrough(const Vec3& wo, const BSDFContext& ctx) const {
  const float w = weight(ctx.uv);
  return bsdf_[0]->passThrough(wo, ctx) * (1.0f - w) + bsdf_[1]->passThrough(wo, ctx) * w;
}

std::string BlendBSDF::describe() const {
  return "blendbsdf weight=" + weight_.describe() + " of " + bsdf_[0]->describe() + " and " +
         bsdf_[1]->describe();
}

}  // namespace haze
