// Mitsuba's mask: a BSDF seen only where the opacity says, transparent elsewhere. With
// probability (the opacity's luminance) the nested BSDF scatters, else the light goes
// straight through (a delta transmission), each weighted so that the expectation is
// opacity times the BSDF plus (1 - opacity) times the pass-through.
#pragma once
#include <memory>

#include "scene/bsdf.h"

namespace haze {

class MaskBSDF final : public BSDF {
 public:
  MaskBSDF(std::shared_ptr<const BSDF> inner, const SpectrumParam& opacity)
      : inner_(std::move(inner)), opacity_(opacity) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return inner_->lobes() | kDeltaLobe; }
  bool anisotropic() const override { return inner_->anisotropic(); }
  bool perturbsNormal() const override { return inner_->perturbsNormal(); }
  Vec3 shadingNormal(const SurfaceHit& hit, const Vec3& wo) const override {
    return inner_->shadingNormal(hit, wo);
  }
  // The transparency, and the nested BSDF's own pass-through where it is opaque.
  Color passThrough(const Vec3& wo, const BSDFContext& ctx) const override;
  std::string describe() const override;

 private:
  // The probability of scattering by the nested BSDF at uv, given the lobes asked for.
  float scatterProbability(const Color& opacity, const BSDFContext& ctx) const;
  std::shared_ptr<const BSDF> inner_;
  SpectrumParam opacity_;
};

}  // namespace haze
