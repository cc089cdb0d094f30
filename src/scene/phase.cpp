#include "scene/phase.h"

#include <fmt/format.h>

#include "core/sampling.h"

namespace haze {

PhaseSample IsotropicPhase::sample(const Vec3&, Vec2 u) const {
  return {sampleUniformSphere(u), kInv4Pi};
}

float HenyeyGreenstein::eval(const Vec3& wo, const Vec3& wi) const {
  return henyeyGreenstein(-dot(wo, wi), g_);
}

PhaseSample HenyeyGreenstein::sample(const Vec3& wo, Vec2 u) const {
  // Inverse of the HG cumulative distribution in cos(theta) (e.g. Pharr et al.,
  // "Physically Based Rendering", 3rd ed., eq. 15.6 with its sign convention flipped).
  float cosTheta;
  if (std::abs(g_) < 1e-3f) {
    cosTheta = 1.0f - 2.0f * u.x;
  } else {
    float sq = (1.0f - g_ * g_) / (1.0f - g_ + 2.0f * g_ * u.x);
    cosTheta = (1.0f + g_ * g_ - sq * sq) / (2.0f * g_);
  }
  cosTheta = std::clamp(cosTheta, -1.0f, 1.0f);
  float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
  float phi = 2.0f * kPi * u.y;
  // cosTheta is the cosine between the light's incoming direction of travel (-wi)
  // and its outgoing one (wo).
  Frame f(wo);
  Vec3 travelIn = f.toWorld({sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta});
  Vec3 wi = -travelIn;
  return {wi, henyeyGreenstein(cosTheta, g_)};
}

std::string HenyeyGreenstein::describe() const { return fmt::format("hg(g={})", g_); }

}  // namespace haze
