// Mitsuba's blendbsdf: a mix (1 - weight) f_0 + weight f_1 of two BSDFs, the weight a
// value or a texture (its luminance, clamped to [0, 1]). Sampling picks one of the two
// by the weight (among those with a lobe the query asks for); a smooth sample is then
// weighed by the mix of both densities, a delta one by its own.
#pragma once
#include <memory>

#include "scene/bsdf.h"

namespace haze {

class BlendBSDF final : public BSDF {
 public:
  BlendBSDF(std::shared_ptr<const BSDF> first, std::shared_ptr<const BSDF> second,
            const SpectrumParam& weight)
      : bsdf_{std::move(first), std::move(second)}, weight_(weight) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return bsdf_[0]->lobes() | bsdf_[1]->lobes(); }
  bool anisotropic() const override { return bsdf_[0]->anisotropic() || bsdf_[1]->anisotropic(); }
  Color passThrough(const Vec3& wo, const BSDFContext& ctx) const override;
  std::string describe() const override;

 private:
  // The weight of the second BSDF at uv, in [0, 1].
  float weight(Vec2 uv) const;
  // The probability of sampling the second BSDF, given the weight and the lobes asked for.
  float secondProbability(float w, const BSDFContext& ctx) const;
  std::shared_ptr<const BSDF> bsdf_[2];
  SpectrumParam weight_;
};

}  // namespace haze
