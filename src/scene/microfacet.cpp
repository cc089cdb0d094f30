#include "scene/microfacet.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace haze {

namespace {

constexpr double kSqrtPi = 1.7724538509055160273;

// erf^-1 on (-1, 1): Winitzki's closed-form start, then Newton steps on erf in double.
double erfInv(double y) {
  y = std::clamp(y, -1.0 + 1e-12, 1.0 - 1e-12);
  const double a = 0.147, ln = std::log(1.0 - y * y), t = 2.0 / (M_PI * a) + 0.5 * ln;
  double x = std::copysign(std::sqrt(std::sqrt(t * t - ln / a) - t), y);
  for (int i = 0; i < 3; ++i) x -= (std::erf(x) - y) / (2.0 / kSqrtPi * std::exp(-x * x));
  return x;
}

// Visible slopes of the unit Beckmann distribution seen from angle theta in the plane
// y = 0 (Heitz & d'Eon 2014, section 4): the slope x has density proportional to
// (cot theta - x)+ exp(-x^2), whose CDF is
//   C(x) = [cot (sqrt(pi)/2) (1 + erf x) + exp(-x^2) / 2] / C(cot),
// inverted by Newton's method kept inside a shrinking bracket; y is independent with
// density exp(-y^2) / sqrt(pi).
double beckmannVisibleSlopeX(double cotTheta, double u) {
  cotTheta = std::min(cotTheta, 1e8);  // normal incidence: the slopes are Gaussian
  auto unnormalized = [&](double x) {
    return cotTheta * 0.5 * kSqrtPi * (1.0 + std::erf(x)) + 0.5 * std::exp(-x * x);
  };
  const double norm = unnormalized(cotTheta), target = u * norm;
  double lo = -9.0, hi = std::min(cotTheta, 9.0);
  double x = std::clamp(erfInv(2.0 * u - 1.0), lo + 1e-3, hi - 1e-3);
  for (int i = 0; i < 60; ++i) {
    double f = unnormalized(x) - target;
    if (std::abs(f) <= 1e-12 * norm) break;
    (f > 0 ? hi : lo) = x;
    double slope = (cotTheta - x) * std::exp(-x * x);
    double next = slope > 0 ? x - f / slope : 0.5 * (lo + hi);
    x = next > lo && next < hi ? next : 0.5 * (lo + hi);
    if (hi - lo < 1e-12) break;
  }
  return x;
}

}  // namespace

float stretchedTan(const Vec3& w, float alphaU, float alphaV) {
  float t2 = alphaU * alphaU * w.x * w.x + alphaV * alphaV * w.y * w.y;
  return std::sqrt(t2) / std::abs(w.z);
}

MicrofacetDistribution::MicrofacetDistribution(Type type, float alphaU, float alphaV)
    : type_(type), ax_(std::max(alphaU, 1e-4f)), ay_(std::max(alphaV, 1e-4f)) {}

float MicrofacetDistribution::D(const Vec3& m) const {
  if (m.z <= 0) return 0.0f;
  const double x = m.x / ax_, y = m.y / ay_, z2 = double(m.z) * m.z;
  if (type_ == Type::Beckmann) {
    // exp(-tan^2 theta (cos^2 phi / au^2 + sin^2 phi / av^2)) / (pi au av cos^4 theta)
    return float(std::exp(-(x * x + y * y) / z2) / (M_PI * ax_ * ay_ * z2 * z2));
  }
  // GGX: 1 / (pi au av cos^4 theta (1 + tan^2 theta (...))^2)
  const double t = x * x + y * y + z2;
  return float(1.0 / (M_PI * ax_ * ay_ * t * t));
}

float MicrofacetDistribution::lambda(const Vec3& w) const {
  if (w.z == 0) return 1e30f;
  const double s = stretchedTan(w, ax_, ay_);
  if (s == 0) return 0.0f;
  if (type_ == Type::GGX) return float(0.5 * (std::sqrt(1.0 + s * s) - 1.0));
  const double a = 1.0 / s;  // Beckmann: (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi))
  return float(std::max(0.0, -0.5 * std::erfc(a) + std::exp(-a * a) / (2.0 * a * kSqrtPi)));
}

float MicrofacetDistribution::G1(const Vec3& w, const Vec3& m) const {
  if (dot(w, m) * w.z <= 0) return 0.0f;
  return 1.0f / (1.0f + lambda(w));
}

float MicrofacetDistribution::pdfVisible(const Vec3& w, const Vec3& m) const {
  if (w.z <= 0) return 0.0f;
  return G1(w, m) * std::max(0.0f, dot(w, m)) * D(m) / w.z;
}

Vec3 MicrofacetDistribution::sampleVisible(const Vec3& w, Vec2 u) const {
  return type_ == Type::GGX ? sampleGGXVisible(w, u) : sampleBeckmannVisible(w, u);
}

Vec3 MicrofacetDistribution::sampleGGXVisible(const Vec3& w, Vec2 u) const {
  // Heitz 2018, listing 1: the stretched view direction sees a hemisphere; sample its
  // projected disc, warp the half covered by the hemisphere's shadow, lift, unstretch.
  Vec3 v = normalize(Vec3(ax_ * w.x, ay_ * w.y, w.z));
  float l2 = v.x * v.x + v.y * v.y;
  Vec3 t1 = l2 > 0 ? Vec3(-v.y, v.x, 0) / std::sqrt(l2) : Vec3(1, 0, 0);
  Vec3 t2 = cross(v, t1);
  float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
  float p1 = r * std::cos(phi), p2 = r * std::sin(phi);
  float s = 0.5f * (1.0f + v.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  Vec3 n = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * v;
  return normalize(Vec3(ax_ * n.x, ay_ * n.y, std::max(1e-7f, n.z)));
}

Vec3 MicrofacetDistribution::sampleBeckmannVisible(const Vec3& w, Vec2 u) const {
  // Heitz & d'Eon 2014, section 4: stretch to unit roughness, sample the visible slopes
  // for the stretched direction's elevation, rotate them to its azimuth, unstretch.
  Vec3 v = normalize(Vec3(ax_ * w.x, ay_ * w.y, w.z));
  double sinT = std::sqrt(std::max(0.0, 1.0 - double(v.z) * v.z));
  double cosP = 1, sinP = 0;
  if (sinT > 1e-7) cosP = v.x / sinT, sinP = v.y / sinT;
  double cot = sinT > 1e-7 ? v.z / sinT : 1e30;
  double sx = beckmannVisibleSlopeX(cot, u.x), sy = erfInv(2.0 * u.y - 1.0);
  double x = (cosP * sx - sinP * sy) * ax_, y = (sinP * sx + cosP * sy) * ay_;
  double len = std::sqrt(x * x + y * y + 1.0);
  return {float(-x / len), float(-y / len), float(1.0 / len)};
}

std::string MicrofacetDistribution::describe() const {
  const char* name = type_ == Type::GGX ? "ggx" : "beckmann";
  if (isotropic()) return fmt::format("{} alpha={}", name, ax_);
  return fmt::format("{} alphaU={} alphaV={}", name, ax_, ay_);
}

Vec3 reflectAbout(const Vec3& w, const Vec3& m) { return 2.0f * dot(w, m) * m - w; }

bool refractThrough(const Vec3& w, const Vec3& mIn, float eta, Vec3& out) {
  Vec3 m = mIn;
  float c = dot(w, m);
  if (c < 0) m = -m, c = -c;
  float sin2T = (1.0f - c * c) / (eta * eta);
  if (sin2T >= 1.0f) return false;
  float cosT = std::sqrt(1.0f - sin2T);
  out = -w / eta + (c / eta - cosT) * m;
  return true;
}

}  // namespace haze
