// The rough BSDFs: microfacet conductor, dielectric and plastic (Walter et al. 2007),
// and Oren-Nayar's rough diffuse. Each is implemented in a file of its own
// (rough_conductor.cpp, rough_dielectric.cpp, rough_plastic.cpp, rough_diffuse.cpp),
// with the equations of its paper at the lines that implement them.
#pragma once
#include <array>

#include "scene/bsdf.h"
#include "scene/microfacet.h"

namespace haze {

// A metal with a rough surface: f = F(wo.m) D(m) G(wo, wi, m) / (4 |wo.z| |wi.z|).
class RoughConductorBSDF final : public BSDF {
 public:
  // eta + i k relative to the exterior; perfectMirror: F = 1 (Mitsuba's material "none").
  RoughConductorBSDF(const MicrofacetParam& dist, const Color& eta, const Color& k,
                     const SpectrumParam& specR, bool perfectMirror)
      : dist_(dist), eta_(eta), k_(k), specR_(specR), mirror_(perfectMirror) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kGlossyLobe; }
  bool anisotropic() const override { return dist_.anisotropic(); }
  std::string describe() const override;

 private:
  Color fresnel(float cosThetaI, Vec2 uv) const;
  MicrofacetParam dist_;
  Color eta_, k_;
  SpectrumParam specR_;
  bool mirror_;
};

// A rough dielectric interface, reflecting and refracting; eta = intIOR / extIOR.
class RoughDielectricBSDF final : public BSDF {
 public:
  RoughDielectricBSDF(const MicrofacetParam& dist, float eta, const SpectrumParam& specR,
                      const SpectrumParam& specT)
      : dist_(dist), eta_(eta), specR_(specR), specT_(specT) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kGlossyLobe; }
  bool anisotropic() const override { return dist_.anisotropic(); }
  std::string describe() const override;

 private:
  MicrofacetParam dist_;
  float eta_;
  SpectrumParam specR_, specT_;
};

// The energy a rough dielectric interface transmits from a direction of cosine mu,
// T(mu) = integral of its transmission lobe (a table over mu, by quadrature at load),
// and its cosine-weighted hemispherical average.
class RoughTransmittance {
 public:
  RoughTransmittance(const MicrofacetDistribution& dist, float eta);
  float eval(float mu) const;
  float diffuse() const { return diffuse_; }

 private:
  static constexpr int kSize = 64;
  std::array<float, kSize + 1> table_{};
  float diffuse_ = 0;
};

// A diffuse base under a rough dielectric coating (Weidlich & Wilkie 2007's layering,
// as Mitsuba's roughplastic): a glossy lobe from the coating and a diffuse one from the
// base, seen through the coating's rough transmittance.
class RoughPlasticBSDF final : public BSDF {
 public:
  RoughPlasticBSDF(const MicrofacetDistribution& dist, float eta, const SpectrumParam& diffuse,
                   const SpectrumParam& specular, bool nonlinear);
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kDiffuseLobe | kGlossyLobe; }
  std::string describe() const override;

 private:
  float glossyProbability(float cosThetaO) const;
  MicrofacetDistribution dist_;
  float eta_;
  SpectrumParam diffuse_, specular_;
  bool nonlinear_;
  float specWeight_, fdrInt_;
  RoughTransmittance external_;
};

// Oren & Nayar 1994's rough diffuse surface; alpha is the facets' RMS slope (Mitsuba's
// parameter: sigma = alpha / sqrt(2)). fast: their qualitative model (A + B ...), else
// the full one with the interreflection term.
class RoughDiffuseBSDF final : public BSDF {
 public:
  RoughDiffuseBSDF(const SpectrumParam& reflectance, float alpha, bool fast)
      : r_(reflectance), alpha_(alpha), fast_(fast) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kDiffuseLobe; }
  std::string describe() const override;

 private:
  SpectrumParam r_;
  float alpha_;
  bool fast_;
};

}  // namespace haze
