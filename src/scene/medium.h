// Participating media: free-flight distance sampling and transmittance along a ray.
#pragma once
#include <memory>
#include <string>

#include "core/color.h"
#include "core/rng.h"
#include "core/vec.h"
#include "scene/phase.h"

namespace haze {

// Result of free-flight sampling on [0, tMax). weight is the factor the path
// throughput is multiplied by: Tr(t) sigma_s(t) / pdf(t) at a collision ("scattered"),
// Tr(tMax) / P(no collision) when the flight passes tMax. For a grey medium the
// collision weight is the albedo and the pass weight is 1.
struct MediumSample {
  bool scattered = false;
  float t = 0;
  Color weight{1.0f};
};

class Medium {
 public:
  virtual ~Medium() = default;
  // ray.d must be unit length; distances are in scene units.
  virtual MediumSample sampleDistance(const Ray& ray, float tMax, Rng& rng) const = 0;
  virtual Color transmittance(const Ray& ray, float tMax, Rng& rng) const = 0;
  virtual Color sigmaS(const Vec3& p) const = 0;
  virtual Color sigmaT(const Vec3& p) const = 0;
  virtual std::string describe() const = 0;
  const PhaseFunction& phase() const { return *phase_; }
  void setPhase(std::shared_ptr<const PhaseFunction> p) { phase_ = std::move(p); }
  std::string id;

 protected:
  std::shared_ptr<const PhaseFunction> phase_ = std::make_shared<IsotropicPhase>();
};

class HomogeneousMedium final : public Medium {
 public:
  HomogeneousMedium(const Color& sigmaA, const Color& sigmaS);
  MediumSample sampleDistance(const Ray& ray, float tMax, Rng& rng) const override;
  Color transmittance(const Ray& ray, float tMax, Rng& rng) const override;
  Color sigmaS(const Vec3&) const override { return sigmaS_; }
  Color sigmaT(const Vec3&) const override { return sigmaT_; }
  Color transmittance(float distance) const;
  std::string describe() const override;

 private:
  Color sigmaA_, sigmaS_, sigmaT_;
};

}  // namespace haze
