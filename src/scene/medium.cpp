#include "scene/medium.h"

#include <fmt/format.h>

#include <cmath>

namespace haze {

HomogeneousMedium::HomogeneousMedium(const Color& sigmaA, const Color& sigmaS)
    : sigmaA_(sigmaA), sigmaS_(sigmaS), sigmaT_(sigmaA + sigmaS) {}

Color HomogeneousMedium::transmittance(float d) const {
  if (d >= kInfinity) {
    Color r;
    for (int c = 0; c < 3; ++c) r[c] = sigmaT_[c] > 0 ? 0.0f : 1.0f;
    return r;
  }
  return exp(sigmaT_ * -d);
}

Color HomogeneousMedium::transmittance(const Ray&, float tMax, Rng&) const {
  return transmittance(tMax);
}

// Chromatic free-flight sampling: pick a channel uniformly and sample its exponential;
// the density of the resulting distance is the average of the three channels' densities
// (one-sample balance heuristic, as in pbrt-v3 section 15.2.1).
MediumSample HomogeneousMedium::sampleDistance(const Ray&, float tMax, Rng& rng) const {
  int channel = std::min(int(rng.next1D() * 3.0f), 2);
  float u = rng.next1D();
  float st = sigmaT_[channel];
  float t = st > 0 ? -std::log1p(-u) / st : kInfinity;
  MediumSample ms;
  if (t < tMax) {
    Color tr = transmittance(t);
    float pdf = (sigmaT_ * tr).average();
    ms.scattered = true;
    ms.t = t;
    ms.weight = pdf > 0 ? tr * sigmaS_ / pdf : Color(0.0f);
  } else {
    Color tr = transmittance(tMax);
    float pdf = tr.average();
    ms.scattered = false;
    ms.t = tMax;
    ms.weight = pdf > 0 ? tr / pdf : Color(0.0f);
  }
  return ms;
}

std::string HomogeneousMedium::describe() const {
  Color albedo;
  for (int c = 0; c < 3; ++c) albedo[c] = sigmaT_[c] > 0 ? sigmaS_[c] / sigmaT_[c] : 0.0f;
  return fmt::format(
      "homogeneous sigmaA=({}, {}, {}) sigmaS=({}, {}, {}) albedo=({:.3g}, {:.3g}, "
      "{:.3g}) phase={}",
      sigmaA_.r, sigmaA_.g, sigmaA_.b, sigmaS_.r, sigmaS_.g, sigmaS_.b, albedo.r, albedo.g,
      albedo.b, phase_->describe());
}

}  // namespace haze
