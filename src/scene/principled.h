// Mitsuba 3's principled BSDFs: `principled` (Burley 2012, "Physically Based Shading at
// Disney", and Burley 2015, "Extending the Disney BRDF to a BSDF with Integrated
// Subsurface Scattering") and `principledthin` (the 2015 notes' thin surface), with the
// lobes, weights and parameter mappings Mitsuba 3 gives them, so that a scene exported
// from Blender renders as Mitsuba renders it. Where Mitsuba's definition departs from
// the papers, the comment at the line says so; the expected image is Mitsuba's.
//
// Each parameter is a value or a texture; a coloured texture given for a scalar
// parameter is read through its luminance, as Mitsuba's eval_1.
#pragma once
#include "scene/bsdf.h"
#include "scene/microfacet.h"

namespace haze {

struct PrincipledInputs {
  SpectrumParam baseColor{Color(0.5f)};
  SpectrumParam roughness{Color(0.5f)};
  SpectrumParam anisotropic{Color(0.0f)};
  SpectrumParam metallic{Color(0.0f)};  // principled only
  SpectrumParam specTrans{Color(0.0f)};
  SpectrumParam specTint{Color(0.0f)};
  SpectrumParam sheen{Color(0.0f)};
  SpectrumParam sheenTint{Color(0.0f)};
  SpectrumParam flatness{Color(0.0f)};
  SpectrumParam clearcoat{Color(0.0f)};       // principled only
  SpectrumParam clearcoatGloss{Color(0.0f)};  // principled only
  SpectrumParam diffTrans{Color(0.0f)};       // principledthin only, in [0, 2]
  SpectrumParam etaThin{Color(1.5f)};         // principledthin only
  float eta = 1.5f;                           // principled: interior over exterior index
  // Sampling rates: the relative weights of the lobes' sampling strategies.
  float specularRate = 1, clearcoatRate = 1, diffuseRate = 1;
  float specularTransRate = 1, diffuseTransRate = 1;  // principledthin
};

// The parameters at one surface point, each a number (colours through their luminance).
struct PrincipledPoint {
  Color base;
  float roughness, anisotropic, metallic, specTrans, specTint, sheen, sheenTint, flatness,
      clearcoat, clearcoatGloss, diffTrans, etaThin;
  static PrincipledPoint at(const PrincipledInputs& in, Vec2 uv);
};

// The main specular lobe's GGX roughnesses from roughness and anisotropic, as Burley 2012
// (section 5.4: aspect = sqrt(1 - 0.9 anisotropic)), each at least 0.001.
MicrofacetDistribution principledDistribution(float roughness, float anisotropic);

class PrincipledBSDF final : public BSDF {
 public:
  explicit PrincipledBSDF(const PrincipledInputs& in) : in_(in) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kDiffuseLobe | kGlossyLobe; }
  bool anisotropic() const override {
    return in_.anisotropic.textured() || in_.anisotropic.average().maxValue() > 0;
  }
  std::string describe() const override;

 private:
  struct Weights;
  Weights weights(const PrincipledPoint& p, bool front, const BSDFContext& ctx) const;
  PrincipledInputs in_;
};

class PrincipledThinBSDF final : public BSDF {
 public:
  explicit PrincipledThinBSDF(const PrincipledInputs& in) : in_(in) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kDiffuseLobe | kGlossyLobe; }
  bool anisotropic() const override {
    return in_.anisotropic.textured() || in_.anisotropic.average().maxValue() > 0;
  }
  std::string describe() const override;

 private:
  struct Weights;
  Weights weights(const PrincipledPoint& p, const BSDFContext& ctx) const;
  PrincipledInputs in_;
};

}  // namespace haze
