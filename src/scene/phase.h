// Phase functions. Both directions point away from the scattering point: wo toward
// the viewer, wi toward where light comes from. A phase function's value is also its
// sampling density, so sampling returns weight 1.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include "core/vec.h"

namespace haze {

struct PhaseSample {
  Vec3 wi;
  float pdf = 0;
};

class PhaseFunction {
 public:
  virtual ~PhaseFunction() = default;
  virtual float eval(const Vec3& wo, const Vec3& wi) const = 0;
  virtual PhaseSample sample(const Vec3& wo, Vec2 u) const = 0;
  virtual std::string describe() const = 0;
};

class IsotropicPhase final : public PhaseFunction {
 public:
  float eval(const Vec3&, const Vec3&) const override { return kInv4Pi; }
  PhaseSample sample(const Vec3& wo, Vec2 u) const override;
  std::string describe() const override { return "isotropic"; }
};

// Henyey & Greenstein (1941). With cos = dot(-wi, wo) (the cosine between the light's
// direction of travel before and after), p = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5).
class HenyeyGreenstein final : public PhaseFunction {
 public:
  explicit HenyeyGreenstein(float g) : g_(g) {}
  float eval(const Vec3& wo, const Vec3& wi) const override;
  PhaseSample sample(const Vec3& wo, Vec2 u) const override;
  std::string describe() const override;
  float g() const { return g_; }

 private:
  float g_;
};

inline float henyeyGreenstein(float cosTheta, float g) {
  const float denom = 1.0f + g * g - 2.0f * g * cosTheta;
  return kInv4Pi * (1.0f - g * g) / (denom * std::sqrt(std::max(denom, 1e-12f)));
}

// A phase function evaluated in an inner loop (a density estimate's photons or beams):
// the isotropic and Henyey-Greenstein kinds without a virtual call each time.
class PhaseLookup {
 public:
  explicit PhaseLookup(const PhaseFunction& p)
      : phase_(p),
        hg_(dynamic_cast<const HenyeyGreenstein*>(&p)),
        iso_(dynamic_cast<const IsotropicPhase*>(&p) != nullptr) {}
  float eval(const Vec3& wo, const Vec3& wi) const {
    if (iso_) return kInv4Pi;
    if (hg_) return henyeyGreenstein(-dot(wo, wi), hg_->g());
    return phase_.eval(wo, wi);
  }

 private:
  const PhaseFunction& phase_;
  const HenyeyGreenstein* hg_;
  bool iso_;
};

}  // namespace haze
