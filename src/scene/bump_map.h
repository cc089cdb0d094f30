// Mitsuba's bumpmap: a nested BSDF seen through a shading normal tilted by the gradient
// of a displacement texture's luminance (Blinn 1978, "Simulation of wrinkled surfaces").
// Scene::intersect asks the shape's BSDF for the shading normal, so every integrator and
// the photon tracer see the same tilted frame; the nested BSDF is evaluated in it.
#pragma once
#include <memory>

#include "scene/bsdf.h"

namespace haze {

class BumpMapBSDF final : public BSDF {
 public:
  // scale multiplies the displacement (Mitsuba 3's `scale`; Mitsuba 0.6 uses a scale
  // texture for it).
  BumpMapBSDF(std::shared_ptr<const BSDF> inner, std::shared_ptr<const Texture> displacement,
              float scale)
      : inner_(std::move(inner)), displacement_(std::move(displacement)), scale_(scale) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override {
    return inner_->eval(wo, wi, ctx);
  }
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override {
    return inner_->pdf(wo, wi, ctx);
  }
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override {
    return inner_->sample(wo, u, uLobe, ctx, out);
  }
  unsigned lobes() const override { return inner_->lobes(); }
  bool anisotropic() const override { return inner_->anisotropic(); }
  bool perturbsNormal() const override { return true; }
  Vec3 shadingNormal(const SurfaceHit& hit) const override;
  std::string describe() const override;

  // The displacement's derivatives along u and v at uv (central differences).
  Vec2 gradient(Vec2 uv) const;

 private:
  std::shared_ptr<const BSDF> inner_;
  std::shared_ptr<const Texture> displacement_;
  float scale_;
};

}  // namespace haze
