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

HeterogeneousMedium::HeterogeneousMedium(std::shared_ptr<const Volume> density,
                                         std::shared_ptr<const Volume> albedo, float scale)
    : density_(std::move(density)), albedo_(std::move(albedo)), scale_(scale) {
  majorant_ = scale_ * density_->maxFloat();
  bounds_ = density_->bounds();
}

bool HeterogeneousMedium::clip(const Ray& ray, float tMax, float& t0, float& t1) const {
  t0 = 0;
  t1 = tMax;
  for (int a = 0; a < 3; ++a) {
    if (bounds_.lo[a] <= -kInfinity && bounds_.hi[a] >= kInfinity) continue;
    float o = ray.o[a], d = ray.d[a];
    if (d == 0) {
      if (o < bounds_.lo[a] || o > bounds_.hi[a]) return false;
      continue;
    }
    float inv = 1.0f / d;
    float ta = (bounds_.lo[a] - o) * inv, tb = (bounds_.hi[a] - o) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

MediumSample HeterogeneousMedium::sampleDistance(const Ray& ray, float tMax, Rng& rng) const {
  MediumSample ms;
  ms.t = tMax;
  float t0, t1;
  if (majorant_ <= 0 || !clip(ray, tMax, t0, t1)) return ms;
  // Delta tracking: tentative collisions at rate sigma_bar; a real one with probability
  // sigma_t(x) / sigma_bar. The collision weight is then sigma_s / sigma_t (the albedo),
  // and passing the segment has weight 1 (grey sigma_t).
  const float inv = 1.0f / majorant_;
  float t = t0;
  for (int i = 0; i < (1 << 24); ++i) {
    t -= std::log1p(-rng.next1D()) * inv;
    if (t >= t1) return ms;
    Vec3 x = ray.at(t);
    float st = scale_ * density_->lookupFloat(x);
    if (rng.next1D() * majorant_ < st) {
      ms.scattered = true;
      ms.t = t;
      ms.weight = albedo_->lookupColor(x);
      return ms;
    }
  }
  return ms;
}

Color HeterogeneousMedium::transmittance(const Ray& ray, float tMax, Rng& rng) const {
  float t0, t1;
  if (majorant_ <= 0 || !clip(ray, tMax, t0, t1)) return Color(1.0f);
  // Ratio tracking: the product of (1 - sigma_t / sigma_bar) at the tentative collisions.
  const float inv = 1.0f / majorant_;
  float tr = 1.0f, t = t0;
  for (int i = 0; i < (1 << 24) && tr > 0; ++i) {
    t -= std::log1p(-rng.next1D()) * inv;
    if (t >= t1) break;
    tr *= 1.0f - scale_ * density_->lookupFloat(ray.at(t)) * inv;
  }
  return Color(std::max(tr, 0.0f));
}

Color HeterogeneousMedium::sigmaT(const Vec3& p) const {
  return Color(scale_ * density_->lookupFloat(p));
}

Color HeterogeneousMedium::sigmaS(const Vec3& p) const {
  return sigmaT(p) * albedo_->lookupColor(p);
}

std::string HeterogeneousMedium::describe() const {
  return fmt::format("heterogeneous density={} albedo={} scale={} majorant={} phase={}",
                     density_->describe(), albedo_->describe(), scale_, majorant_,
                     phase_->describe());
}

}  // namespace haze
