// Helpers shared by the BSDF tests: textbook references in double precision,
// direction helpers, and the check of a sample against pdf() and eval().
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "chi2.h"
#include "scene/bsdf.h"

namespace haze::bsdftest {

// --- independent references (double precision, textbook form) ---

// Unpolarised Fresnel reflectance at a dielectric interface: cosI > 0 arrives from the
// outside (index 1) onto the inside (index eta), cosI < 0 from the inside.
inline double fresnelReference(double cosI, double eta) {
  double n1 = 1.0, n2 = eta;
  if (cosI < 0) {
    std::swap(n1, n2);
    cosI = -cosI;
  }
  double sinI = std::sqrt(std::max(0.0, 1.0 - cosI * cosI));
  double sinT = n1 / n2 * sinI;
  if (sinT >= 1.0) return 1.0;
  double cosT = std::sqrt(1.0 - sinT * sinT);
  double rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
  double rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
  return 0.5 * (rs * rs + rp * rp);
}

// Conductor reflectance from the complex index n = eta + i k (relative to the outside).
inline double conductorReference(double cosI, double eta, double k) {
  using C = std::complex<double>;
  C n(eta, k);
  double sin2 = 1.0 - cosI * cosI;
  C cosT = std::sqrt(C(1.0) - sin2 / (n * n));
  C rs = (cosI - n * cosT) / (cosI + n * cosT);
  C rp = (n * cosI - cosT) / (n * cosI + cosT);
  return 0.5 * (std::norm(rs) + std::norm(rp));
}

inline Vec3 mirror(const Vec3& w) { return {-w.x, -w.y, w.z}; }
inline Vec3 flipZ(const Vec3& w) { return {w.x, w.y, -w.z}; }
inline Vec3 dirFromCos(double cosTheta, double phi) {
  double s = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
  return Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(cosTheta));
}
inline double sinTheta(const Vec3& w) { return std::sqrt(double(w.x) * w.x + double(w.y) * w.y); }

inline void expectColorNear(const Color& a, const Color& b, double tol,
                            const std::string& what = "") {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tol) << what << " channel " << c;
}

// How many of a non-delta sample's pdf and three weight channels disagree (to 1e-4
// relative) with pdf() and eval() / pdf() for the same directions.
inline int sampleMismatches(const BSDF& bsdf, const Vec3& wo, const BSDFSample& s,
                            const BSDFContext& ctx = {}) {
  float pdf = bsdf.pdf(wo, s.wi, ctx);
  Color f = bsdf.eval(wo, s.wi, ctx);
  int bad = chi2::relDiff(s.pdf, pdf) > 1e-4 ? 1 : 0;
  for (int c = 0; c < 3; ++c)
    if (chi2::relDiff(s.weight[c], f[c] / pdf) > 1e-4) ++bad;
  return bad;
}

}  // namespace haze::bsdftest
