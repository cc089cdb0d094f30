// BSDFs in the local shading frame (z = shading normal). Directions point away from
// the surface: wo toward the viewer (or where the photon goes next, for importance),
// wi toward the light. eval() returns f(wo, wi) |cos theta_i|.
#pragma once
#include <memory>
#include <string>

#include "core/color.h"
#include "core/vec.h"

namespace haze {

enum class TransportMode { Radiance, Importance };

struct BSDFSample {
  Vec3 wi;       // local frame
  Color weight;  // f |cos| / pdf (for delta lobes: the lobe's weight / its probability)
  float pdf = 0;
  bool delta = false;
  bool transmitted = false;
};

class BSDF {
 public:
  virtual ~BSDF() = default;
  virtual Color eval(const Vec3& wo, const Vec3& wi, TransportMode mode) const = 0;
  virtual float pdf(const Vec3& wo, const Vec3& wi) const = 0;
  virtual bool sample(const Vec3& wo, Vec2 u, float uLobe, TransportMode mode,
                      BSDFSample& out) const = 0;
  // True if every lobe is a delta (no light sampling at this surface).
  virtual bool isDelta() const = 0;
  // True if some lobe is non-delta: photons are stored here.
  bool hasDiffuse() const { return !isDelta(); }
  virtual std::string describe() const = 0;
  std::string id;
};

// Base of the purely specular BSDFs: no non-delta lobe to evaluate or sample by pdf.
class SpecularBSDF : public BSDF {
 public:
  Color eval(const Vec3&, const Vec3&, TransportMode) const override { return Color(0.0f); }
  float pdf(const Vec3&, const Vec3&) const override { return 0; }
  bool isDelta() const override { return true; }
};

class DiffuseBSDF final : public BSDF {
 public:
  explicit DiffuseBSDF(const Color& reflectance) : r_(reflectance) {}
  Color eval(const Vec3& wo, const Vec3& wi, TransportMode) const override;
  float pdf(const Vec3& wo, const Vec3& wi) const override;
  bool sample(const Vec3& wo, Vec2 u, float, TransportMode, BSDFSample& out) const override;
  bool isDelta() const override { return false; }
  std::string describe() const override;

 private:
  Color r_;
};

// Smooth dielectric interface; eta = intIOR / extIOR.
class DielectricBSDF final : public SpecularBSDF {
 public:
  DielectricBSDF(float eta, const Color& specR, const Color& specT)
      : eta_(eta), specR_(specR), specT_(specT) {}
  bool sample(const Vec3& wo, Vec2 u, float uLobe, TransportMode mode,
              BSDFSample& out) const override;
  std::string describe() const override;
  float eta() const { return eta_; }

 private:
  float eta_;
  Color specR_, specT_;
};

// A thin dielectric sheet: interreflections inside it summed, no change of direction.
class ThinDielectricBSDF final : public SpecularBSDF {
 public:
  ThinDielectricBSDF(float eta, const Color& specR, const Color& specT)
      : eta_(eta), specR_(specR), specT_(specT) {}
  bool sample(const Vec3& wo, Vec2 u, float uLobe, TransportMode mode,
              BSDFSample& out) const override;
  std::string describe() const override;

 private:
  float eta_;
  Color specR_, specT_;
};

// Smooth conductor; eta and k relative to the exterior (k = 0 and eta = 0 mean a
// perfect mirror, Mitsuba's material "none").
class ConductorBSDF final : public SpecularBSDF {
 public:
  ConductorBSDF(const Color& eta, const Color& k, const Color& specR, bool perfectMirror)
      : eta_(eta), k_(k), specR_(specR), mirror_(perfectMirror) {}
  bool sample(const Vec3& wo, Vec2 u, float uLobe, TransportMode mode,
              BSDFSample& out) const override;
  std::string describe() const override;

 private:
  Color eta_, k_, specR_;
  bool mirror_;
};

// Smooth plastic: a dielectric coating over a diffuse base, with the base's internal
// scattering accounted for as in Weidlich & Wilkie 2007 / Mitsuba's smooth plastic.
class PlasticBSDF final : public BSDF {
 public:
  PlasticBSDF(float eta, const Color& diffuse, const Color& specular, bool nonlinear);
  Color eval(const Vec3& wo, const Vec3& wi, TransportMode mode) const override;
  float pdf(const Vec3& wo, const Vec3& wi) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, TransportMode mode,
              BSDFSample& out) const override;
  bool isDelta() const override { return false; }
  std::string describe() const override;

 private:
  float specularProbability(float fresnelI) const;
  float eta_, fdrInt_, specWeight_;
  Color diffuse_, specular_, diffuseScaled_;
  bool nonlinear_;
};

// Makes a one-sided BSDF two-sided by mirroring the back side onto the front.
class TwoSidedBSDF final : public BSDF {
 public:
  explicit TwoSidedBSDF(std::shared_ptr<const BSDF> inner) : inner_(std::move(inner)) {}
  Color eval(const Vec3& wo, const Vec3& wi, TransportMode mode) const override;
  float pdf(const Vec3& wo, const Vec3& wi) const override;
  bool sample(const Vec3& wo, Vec2 u, float uLobe, TransportMode mode,
              BSDFSample& out) const override;
  bool isDelta() const override { return inner_->isDelta(); }
  std::string describe() const override { return "twosided(" + inner_->describe() + ")"; }

 private:
  std::shared_ptr<const BSDF> inner_;
};

}  // namespace haze
