// Helpers shared by the BSDF tests: textbook references in double precision,
// direction helpers, and the check of a sample against pdf() and eval().
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "chi2.h"
#include "core/rng.h"
#include "core/sampling.h"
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

// The adjoint relation of a refracting BSDF, on either side: importance f*(a, b) equals
// radiance f(b, a), over `n` direction pairs drawn with `seed`.
inline void expectAdjoint(const BSDF& bsdf, uint64_t seed, int n = 400) {
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    Vec3 a = sampleCosineHemisphere(rng.next2D()), b = sampleCosineHemisphere(rng.next2D());
    if (i % 2) b.z = -b.z;
    if (i % 4 > 1) a.z = -a.z, b.z = -b.z;
    float fImp = bsdf.eval(a, b, TransportMode::Importance).g / std::abs(b.z);
    float fRad = bsdf.eval(b, a, TransportMode::Radiance).g / std::abs(a.z);
    EXPECT_NEAR(fImp, fRad, 2e-4 * (1 + fImp)) << "a=" << a.z << " b=" << b.z;
  }
}

// --- a sampling routine against pdf() and eval() ---

constexpr int kSamples = 300000;

struct Stats {
  chi2::MeanEstimate albedo[3];
  double transmitted = 0;
  Color evalIntegral;
};

// Polar cells for a whole-sphere test: fine near both poles' lobes and the mirror and
// refraction directions, by mixing in the sample's own distribution.
inline std::vector<double> edgesFrom(const std::vector<double>& cosines, int n) {
  std::vector<double> sorted = cosines;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> e = chi2::uniformEdges(-1.0, 1.0, n / 2);
  for (int k = 1; k < n / 2; ++k) e.push_back(sorted[sorted.size() * size_t(k) / size_t(n / 2)]);
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end(), [](double a, double b) { return b - a < 1e-4; }),
          e.end());
  e.front() = -1.0;
  e.back() = 1.0;
  return e;
}

// Samples the BSDF from wo in `mode`; checks every sample against pdf() and eval(),
// chi-square tests the directions, and returns the mean weights and eval's integral.
inline Stats checkSampling(const BSDF& bsdf, const Vec3& wo, TransportMode mode, uint64_t seed,
                           const std::string& what, bool chiSquare = true,
                           unsigned lobes = kAllLobes) {
  Stats st;
  Rng rng(seed);
  std::vector<Vec3> dirs;
  dirs.reserve(kSamples);
  int bad = 0, failed = 0, wrongSide = 0;
  const BSDFContext ctx(mode, lobes);
  for (int i = 0; i < kSamples; ++i) {
    BSDFSample s;
    if (!bsdf.sample(wo, rng.next2D(), rng.next1D(), ctx, s)) {
      ++failed;
      for (auto& a : st.albedo) a.add(0);
      continue;
    }
    if (s.delta) ADD_FAILURE() << what << ": a delta sample from a rough BSDF";
    if ((s.wi.z * wo.z < 0) != s.transmitted) ++wrongSide;
    st.transmitted += s.transmitted;
    bad += sampleMismatches(bsdf, wo, s, ctx);
    for (int c = 0; c < 3; ++c) st.albedo[c].add(s.weight[c]);
    dirs.push_back(s.wi);
  }
  EXPECT_EQ(bad, 0) << what << ": pdf or weight of sample() disagrees with pdf() / eval()";
  EXPECT_EQ(wrongSide, 0) << what << ": 'transmitted' disagrees with the side of wi";
  st.transmitted /= kSamples;
  std::vector<double> cosines;
  for (const Vec3& d : dirs) cosines.push_back(d.z);
  if (chiSquare) {
    chi2::SphereTest t(Frame(), edgesFrom(cosines, 40), 40);
    for (const Vec3& d : dirs) t.add(d);
    t.addOther(failed);
    t.computeExpected([&](const Vec3& w) { return bsdf.pdf(wo, w, ctx); });
    chi2::expectPassed(t.run(), what);
  }
  for (int c = 0; c < 3; ++c)
    st.evalIntegral[c] =
        float(chi2::integrateSphere([&](const Vec3& w) { return bsdf.eval(wo, w, ctx)[c]; },
                                    Frame(), edgesFrom(cosines, 40), 1e-6));
  // The mean weight estimates the integral of eval: both are the directional albedo.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(st.albedo[c].mean(), st.evalIntegral[c],
                4 * st.albedo[c].standardError() + 2e-3 * st.evalIntegral[c] + 1e-5)
        << what << " channel " << c;
  return st;
}

}  // namespace haze::bsdftest
