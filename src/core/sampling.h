// Sampling warps from the unit square and their densities.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/vec.h"

namespace haze {

inline Vec3 sampleUniformSphere(Vec2 u) {
  float z = 1.0f - 2.0f * u.x;
  float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  float phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
constexpr float uniformSpherePdf() { return kInv4Pi; }

// Concentric square-to-disk mapping (Shirley & Chiu 1997).
inline Vec2 sampleConcentricDisk(Vec2 u) {
  float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  if (a == 0 && b == 0) return {0, 0};
  float r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (kPi / 4.0f) * (b / a);
  } else {
    r = b;
    phi = (kPi / 2.0f) - (kPi / 4.0f) * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

inline Vec3 sampleCosineHemisphere(Vec2 u) {
  Vec2 d = sampleConcentricDisk(u);
  float z = std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}
inline float cosineHemispherePdf(float cosTheta) { return cosTheta > 0 ? cosTheta * kInvPi : 0.0f; }

// Uniform direction in the cone around +z with cos(half angle) = cosMax.
inline Vec3 sampleUniformCone(Vec2 u, float cosMax) {
  float z = 1.0f - u.x * (1.0f - cosMax);
  float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  float phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
inline float uniformConePdf(float cosMax) { return 1.0f / (2.0f * kPi * (1.0f - cosMax)); }

// Uniform barycentrics on a triangle (Osada et al. 2002).
inline Vec2 sampleUniformTriangle(Vec2 u) {
  float s = std::sqrt(u.x);
  return {1.0f - s, u.y * s};
}

// Power heuristic with beta = 2 (Veach 1997) and the balance heuristic.
inline float powerHeuristic(float fPdf, float gPdf) {
  float f = fPdf * fPdf, g = gPdf * gPdf;
  return f + g > 0 ? f / (f + g) : 0.0f;
}

// Russian roulette's survival probability for a path whose value (throughput, or a
// photon's power over the emitted) is `value` after `depth` events: below 1 the value
// itself, so that a survivor, divided by it, is back at 1 and weights cannot compound
// over many events (as they do with a survival capped below 1); 1 above, except on
// paths longer than kEndlessDepth (a closed box of perfect mirrors, an albedo-1 medium
// no light leaves), which lose 5 % per event.
constexpr int kEndlessDepth = 256;
inline float survivalProbability(float value, int depth) {
  return std::min(value, depth < kEndlessDepth ? 1.0f : 0.95f);
}

}  // namespace haze
