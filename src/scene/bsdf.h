// BSDFs in the local shading frame (z = shading normal). Directions point away from
// the surface: wo toward the viewer (or where the photon goes next, for importance),
// wi toward the light. eval() returns f(wo, wi) |cos theta_i|.
#pragma once
#include <memory>
#include <string>

#include "core/color.h"
#include "core/vec.h"
#include "scene/texture.h"

namespace haze {

struct SurfaceHit;

enum class TransportMode { Radiance, Importance };

// The kinds of lobe a BSDF has. The photon mapper stores photons where there is a
// diffuse lobe and reads them through it; glossy and delta lobes continue camera paths.
enum Lobe : unsigned {
  kDiffuseLobe = 1,  // smooth in both directions (Lambert, Oren-Nayar, a plastic's base)
  kGlossyLobe = 2,   // a microfacet lobe
  kDeltaLobe = 4,    // a mirror or refraction direction
  kAllLobes = 7,
};

// What a BSDF query is about: the transport mode, the lobes to evaluate or sample (the
// others count as absent), the surface point's texture coordinates, and the shading
// normal before a bump or normal map tilted it, in the local frame (+z where none did).
// Converts from a TransportMode, so that a plain query reads eval(wo, wi,
// TransportMode::Radiance); integrators make theirs with surfaceContext (scene.h).
struct BSDFContext {
  BSDFContext(TransportMode m = TransportMode::Radiance, unsigned l = kAllLobes, Vec2 t = {},
              Vec3 b = Vec3(0, 0, 1))
      : mode(m), lobes(l), uv(t), base(b) {}
  TransportMode mode;
  unsigned lobes;
  Vec2 uv;
  Vec3 base;
  bool wants(unsigned lobe) const { return (lobes & lobe) != 0; }
};

struct BSDFSample {
  Vec3 wi;       // local frame
  Color weight;  // f |cos| / pdf (for delta lobes: the lobe's weight / its probability)
  float pdf = 0;
  bool delta = false;
  bool transmitted = false;
  // The light went straight on (wi = -wo), by a part of the BSDF that passThrough()
  // gives: a mask's transparency, a thin sheet's transmission. Such a crossing is no
  // scattering vertex for next-event estimation, whose shadow rays cross it too.
  bool passedThrough = false;
  unsigned lobe = 0;  // the Lobe sampled
};

class BSDF {
 public:
  virtual ~BSDF() = default;
  // f |cos theta_i| of the lobes ctx asks for (delta lobes evaluate to 0).
  virtual Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const = 0;
  // The solid-angle density sample() draws wi with (its non-delta part), given ctx.
  virtual float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const = 0;
  // Samples one of ctx's lobes; false if none applies (or wo is on a side with none).
  virtual bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                      BSDFSample& out) const = 0;
  // The Lobe flags this BSDF has.
  virtual unsigned lobes() const = 0;
  // True if every lobe is a delta (no light sampling at this surface).
  bool isDelta() const { return lobes() == kDeltaLobe; }
  // True if there is a diffuse lobe: photons are stored here.
  bool hasDiffuse() const { return (lobes() & kDiffuseLobe) != 0; }
  // True if some lobe is glossy or delta: camera paths of the photon mapper go on here.
  bool hasSpecular() const { return (lobes() & (kGlossyLobe | kDeltaLobe)) != 0; }
  // True if the value changes when both directions turn about the normal: the local
  // frame's tangent must then follow the surface's u direction (shadingFrame).
  virtual bool anisotropic() const { return false; }
  // A bump or normal map's shading normal at hit, seen from direction wo (world), where
  // perturbsNormal() (Scene::intersect puts it in hit.ns); the wrappers pass the question on.
  virtual bool perturbsNormal() const { return false; }
  virtual Vec3 shadingNormal(const SurfaceHit& hit, const Vec3& wo) const;
  // The weight of the part of the BSDF that lets light on unchanged in direction
  // (f |cos| over the delta, for wi = -wo), which shadow rays cross with: black for a
  // surface that stops them. A sample of that part sets BSDFSample::passedThrough.
  virtual Color passThrough(const Vec3& /*wo*/, const BSDFContext& /*ctx*/) const {
    return Color(0.0f);
  }
  virtual std::string describe() const = 0;
  std::string id;
};

// Base of the purely specular BSDFs: no non-delta lobe to evaluate or sample by pdf.
class SpecularBSDF : public BSDF {
 public:
  Color eval(const Vec3&, const Vec3&, const BSDFContext&) const override { return Color(0.0f); }
  float pdf(const Vec3&, const Vec3&, const BSDFContext& = {}) const override { return 0; }
  unsigned lobes() const override { return kDeltaLobe; }
};

class DiffuseBSDF final : public BSDF {
 public:
  explicit DiffuseBSDF(const SpectrumParam& reflectance) : r_(reflectance) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kDiffuseLobe; }
  std::string describe() const override;

 private:
  SpectrumParam r_;
};

// Smooth dielectric interface; eta = intIOR / extIOR.
class DielectricBSDF final : public SpecularBSDF {
 public:
  DielectricBSDF(float eta, const SpectrumParam& specR, const SpectrumParam& specT)
      : eta_(eta), specR_(specR), specT_(specT) {}
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  std::string describe() const override;
  float eta() const { return eta_; }

 private:
  float eta_;
  SpectrumParam specR_, specT_;
};

// A thin dielectric sheet: interreflections inside it summed, no change of direction.
class ThinDielectricBSDF final : public SpecularBSDF {
 public:
  ThinDielectricBSDF(float eta, const SpectrumParam& specR, const SpectrumParam& specT)
      : eta_(eta), specR_(specR), specT_(specT) {}
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  Color passThrough(const Vec3& wo, const BSDFContext& ctx) const override;
  std::string describe() const override;

 private:
  // The sheet's reflectance at cos theta, its interreflections summed.
  float reflectance(float cosTheta) const;
  float eta_;
  SpectrumParam specR_, specT_;
};

// Smooth conductor; eta and k relative to the exterior (k = 0 and eta = 0 mean a
// perfect mirror, Mitsuba's material "none").
class ConductorBSDF final : public SpecularBSDF {
 public:
  ConductorBSDF(const Color& eta, const Color& k, const SpectrumParam& specR, bool perfectMirror)
      : eta_(eta), k_(k), specR_(specR), mirror_(perfectMirror) {}
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  std::string describe() const override;

 private:
  Color eta_, k_;
  SpectrumParam specR_;
  bool mirror_;
};

// A plastic base's albedo d divided by what the coating's internal reflections keep,
// 1 - F_dr (linear) or 1 - d F_dr (nonlinear: the base darkens where light returns to it),
// Weidlich & Wilkie 2007; F_dr is the coating's internal diffuse reflectance. Shared by
// the smooth and the rough plastic.
inline Color plasticBase(const Color& d, float fdrInt, bool nonlinear) {
  Color out;
  for (int c = 0; c < 3; ++c)
    out[c] = nonlinear ? d[c] / (1.0f - d[c] * fdrInt) : d[c] / (1.0f - fdrInt);
  return out;
}

// The share of a plastic's samples given to its coating, before Fresnel: the luminance
// of the specular factor against the diffuse one's (textures by their averages, as
// Mitsuba's).
inline float plasticSpecularWeight(const SpectrumParam& specular, const SpectrumParam& diffuse) {
  float s = specular.average().luminance(), d = diffuse.average().luminance();
  return s + d > 0 ? s / (s + d) : 0.5f;
}

// Smooth plastic: a dielectric coating over a diffuse base, with the base's internal
// scattering accounted for as in Weidlich & Wilkie 2007 / Mitsuba's smooth plastic.
class PlasticBSDF final : public BSDF {
 public:
  PlasticBSDF(float eta, const SpectrumParam& diffuse, const SpectrumParam& specular,
              bool nonlinear);
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return kDiffuseLobe | kDeltaLobe; }
  std::string describe() const override;

 private:
  float specularProbability(float fresnelI) const;
  float eta_, fdrInt_, specWeight_;
  SpectrumParam diffuse_, specular_;
  bool nonlinear_;
};

// Makes a one-sided BSDF two-sided by mirroring the back side onto the front.
class TwoSidedBSDF final : public BSDF {
 public:
  explicit TwoSidedBSDF(std::shared_ptr<const BSDF> inner) : inner_(std::move(inner)) {}
  Color eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const override;
  float pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx = {}) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
              BSDFSample& out) const override;
  unsigned lobes() const override { return inner_->lobes(); }
  bool anisotropic() const override { return inner_->anisotropic(); }
  bool perturbsNormal() const override { return inner_->perturbsNormal(); }
  Vec3 shadingNormal(const SurfaceHit& hit, const Vec3& wo) const override {
    return inner_->shadingNormal(hit, wo);
  }
  Color passThrough(const Vec3& wo, const BSDFContext& ctx) const override;
  std::string describe() const override { return "twosided(" + inner_->describe() + ")"; }

 private:
  std::shared_ptr<const BSDF> inner_;
};

}  // namespace haze
