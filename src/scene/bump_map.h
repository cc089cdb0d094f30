// BSDFs seen through a shading normal that a texture tilts: Mitsuba's bumpmap (Blinn 1978,
// "Simulation of wrinkled surfaces": the gradient of a displacement texture's luminance)
// and Mitsuba 3's normalmap (a tangent-space normal texture). Scene::intersect asks the
// shape's BSDF for the shading normal, so every integrator and the photon tracer see the
// same tilted frame; the nested BSDF is evaluated in it.
//
// As Mitsuba, light is refused where it lies on one side of the tilted surface and on the
// other of the untilted one (BSDFContext::base). Mitsuba 3 adds two rules, which a file's
// version selects: a tilted normal facing away from the viewer is mirrored about the
// untilted one (flip_invalid_normals), and the value is multiplied by Estevez et al.'s
// shadowing term (Ray Tracing Gems, 2019, "A Microfacet-Based Shadowing Function to Solve
// the Bump Terminator Problem", use_shadowing_function).
#pragma once
#include <memory>

#include "scene/bsdf.h"

namespace haze {

class PerturbedNormalBSDF : public BSDF {
 public:
  struct Rules {
    bool flipInvalidNormals = false;  // Mitsuba 3's default: true
    bool shadowing = false;           // Mitsuba 3's default: true
  };
  PerturbedNormalBSDF(std::shared_ptr<const BSDF> inner, Rules rules)
      : inner_(std::move(inner)), rules_(rules) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return inner_->lobes(); }
  bool anisotropic() const override { return inner_->anisotropic(); }
  bool perturbsNormal() const override { return true; }
  Vec3 shadingNormal(const SurfaceHit& hit, const Vec3& wo) const override;

 protected:
  // The tilted normal at hit (world space, on the side of ng), from the untilted shading
  // normal n (a nested map's, if the inner BSDF tilts too).
  virtual Vec3 tilted(const SurfaceHit& hit, const Vec3& n) const = 0;
  const BSDF& inner() const { return *inner_; }

 private:
  // Whether wi is on the same side of the tilted (local z) and the untilted surface.
  static bool sameSide(const Vec3& wi, const BSDFContext& ctx) {
    return wi.z * dot(wi, ctx.base) > 0;
  }
  // Estevez et al.'s term for light from wi (local frame).
  float shadowing(const Vec3& wi, const BSDFContext& ctx) const;
  std::shared_ptr<const BSDF> inner_;
  Rules rules_;
};

class BumpMapBSDF final : public PerturbedNormalBSDF {
 public:
  // scale multiplies the displacement (Mitsuba 3's `scale`; Mitsuba 0.6 uses a scale
  // texture for it).
  BumpMapBSDF(std::shared_ptr<const BSDF> inner, std::shared_ptr<const Texture> displacement,
              float scale, Rules rules = {})
      : PerturbedNormalBSDF(std::move(inner), rules),
        displacement_(std::move(displacement)),
        scale_(scale) {}
  std::string describe() const override;
  // The displacement's derivatives along u and v at uv (central differences).
  Vec2 gradient(Vec2 uv) const;

 protected:
  Vec3 tilted(const SurfaceHit& hit, const Vec3& n) const override;

 private:
  std::shared_ptr<const Texture> displacement_;
  float scale_;
};

// The texture's RGB in [0, 1] is a unit normal in the shading frame (2 rgb - 1, along the
// tangent dp/du made orthogonal to the normal, the bitangent, the normal).
class NormalMapBSDF final : public PerturbedNormalBSDF {
 public:
  NormalMapBSDF(std::shared_ptr<const BSDF> inner, std::shared_ptr<const Texture> normals,
                Rules rules)
      : PerturbedNormalBSDF(std::move(inner), rules), normals_(std::move(normals)) {}
  std::string describe() const override;

 protected:
  Vec3 tilted(const SurfaceHit& hit, const Vec3& n) const override;

 private:
  std::shared_ptr<const Texture> normals_;
};

}  // namespace haze
