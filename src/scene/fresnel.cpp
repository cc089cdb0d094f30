#include "scene/fresnel.h"

#include <algorithm>
#include <cmath>

namespace haze {

float fresnelDielectric(float cosThetaI, float eta, float* cosThetaT) {
  if (eta == 1.0f) {
    if (cosThetaT) *cosThetaT = std::abs(cosThetaI);
    return 0.0f;
  }
  float etaRel = cosThetaI >= 0 ? eta : 1.0f / eta;  // n_t / n_i
  float ci = std::min(std::abs(cosThetaI), 1.0f);
  float sin2T = (1.0f - ci * ci) / (etaRel * etaRel);
  if (sin2T >= 1.0f) {
    if (cosThetaT) *cosThetaT = 0.0f;
    return 1.0f;  // total internal reflection
  }
  float ct = std::sqrt(1.0f - sin2T);
  if (cosThetaT) *cosThetaT = ct;
  float rs = (ci - etaRel * ct) / (ci + etaRel * ct);
  float rp = (etaRel * ci - ct) / (etaRel * ci + ct);
  return 0.5f * (rs * rs + rp * rp);
}

// Exact conductor Fresnel reflectance, e.g. Born & Wolf, "Principles of Optics", 14.2.
Color fresnelConductor(float cosThetaI, const Color& eta, const Color& k) {
  float c = std::clamp(cosThetaI, 0.0f, 1.0f);
  float c2 = c * c, s2 = 1.0f - c2;
  Color r;
  for (int i = 0; i < 3; ++i) {
    float e2 = eta[i] * eta[i], k2 = k[i] * k[i];
    float t0 = e2 - k2 - s2;
    float a2b2 = std::sqrt(std::max(0.0f, t0 * t0 + 4.0f * e2 * k2));
    float a = std::sqrt(std::max(0.0f, 0.5f * (a2b2 + t0)));
    float t1 = a2b2 + c2, t2 = 2.0f * a * c;
    float rs = (t1 - t2) / (t1 + t2);
    float t3 = c2 * a2b2 + s2 * s2, t4 = t2 * s2;
    float rp = rs * (t3 - t4) / (t3 + t4);
    r[i] = 0.5f * (rs + rp);
  }
  return r;
}

float fresnelDiffuseReflectance(float eta) {
  const int n = 2048;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    float mu = (float(i) + 0.5f) / float(n);
    sum += double(fresnelDielectric(mu, eta)) * mu;
  }
  return float(2.0 * sum / n);
}

}  // namespace haze
