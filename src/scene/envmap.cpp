#include "scene/envmap.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/sampling.h"

namespace haze {

// --- PiecewiseConstant1D ---

PiecewiseConstant1D::PiecewiseConstant1D(std::vector<float> weights) : w_(std::move(weights)) {
  size_t n = w_.size();
  cdf_.assign(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) cdf_[i + 1] = cdf_[i] + double(w_[i]);
  total_ = cdf_[n];
  mean_ = n > 0 ? total_ / double(n) : 0.0;
  for (size_t i = 1; i <= n; ++i) cdf_[i] = total_ > 0 ? cdf_[i] / total_ : double(i) / double(n);
  if (n > 0) cdf_[n] = 1.0;
}

float PiecewiseConstant1D::sample(float u, int* cell, float* pdf) const {
  const long n = long(w_.size());
  // The cell with cdf[i] <= u < cdf[i + 1]: never one of zero width.
  long i = long(std::upper_bound(cdf_.begin(), cdf_.end(), double(u)) - cdf_.begin()) - 1;
  i = std::clamp(i, 0L, n - 1);
  double width = cdf_[size_t(i) + 1] - cdf_[size_t(i)];
  double du = width > 0 ? std::clamp((double(u) - cdf_[size_t(i)]) / width, 0.0, 1.0) : 0.5;
  *cell = int(i);
  *pdf = this->pdf(int(i));
  // The largest float below 1 at most, so that the point stays in its cell's texel.
  return std::min(float((double(i) + du) / double(n)), 0x1.fffffep-1f);
}

// --- EnvironmentMap ---

namespace {
constexpr double kTwoPiSquared = 2.0 * M_PI * M_PI;  // d omega = 2 pi^2 sin(theta) du dv
}  // namespace

EnvironmentMap::EnvironmentMap(int width, int height, std::vector<Color> pixels,
                               const Transform& toWorld, std::string name)
    : w_(width), h_(height), px_(std::move(pixels)), name_(std::move(name)) {
  ex_ = normalize(toWorld.vector({1, 0, 0}));
  ey_ = normalize(toWorld.vector({0, 1, 0}));
  ez_ = normalize(toWorld.vector({0, 0, 1}));
  buildDistribution();
  computeIntegral();
}

Vec2 EnvironmentMap::uvOf(const Vec3& d) {
  // atan2 of (sin, cos) rather than acos(d.y): the same angle, accurate at the poles.
  float u = std::atan2(d.x, -d.z) * (0.5f * kInvPi);
  float v = std::atan2(std::sqrt(d.x * d.x + d.z * d.z), d.y) * kInvPi;
  return {u, v};
}

Vec3 EnvironmentMap::directionOf(Vec2 uv) {
  float phi = 2.0f * kPi * uv.x, theta = kPi * uv.y;
  float sinT = std::sin(theta);
  return {std::sin(phi) * sinT, std::cos(theta), -std::cos(phi) * sinT};
}

Vec3 EnvironmentMap::toLocal(const Vec3& w) const {
  return {dot(w, ex_), dot(w, ey_), dot(w, ez_)};
}
Vec3 EnvironmentMap::toWorld(const Vec3& l) const { return ex_ * l.x + ey_ * l.y + ez_ * l.z; }

Color EnvironmentMap::lookup(Vec2 uv) const {
  float x = uv.x * float(w_) - 0.5f, y = uv.y * float(h_) - 0.5f;
  if (!std::isfinite(x) || !std::isfinite(y)) return Color(0.0f);
  float fx = std::floor(x), fy = std::floor(y);
  float dx = x - fx, dy = y - fy;
  // Whole periods off first, so that the int conversion cannot overflow.
  long ix = long(fx - float(w_) * std::floor(fx / float(w_)));
  int x0 = int(((ix % w_) + w_) % w_), x1 = (x0 + 1) % w_;
  int iy = int(std::clamp(fy, -1.0f, float(h_)));
  int y0 = std::clamp(iy, 0, h_ - 1), y1 = std::clamp(iy + 1, 0, h_ - 1);
  return (texel(x0, y0) * (1 - dx) + texel(x1, y0) * dx) * (1 - dy) +
         (texel(x0, y1) * (1 - dx) + texel(x1, y1) * dx) * dy;
}

void EnvironmentMap::buildDistribution() {
  // Each texel's weight is the mean luminance of the bilinear image over the texel (so it
  // is positive wherever the radiance is: every direction that gives light can be
  // sampled, as photon emission needs), times sin(theta) at the texel's centre, the
  // solid angle the texel covers (Pharr, Jakob & Humphreys, "Physically Based
  // Rendering", 3rd ed., 14.2.4). Over a texel, the bilinear interpolant's mean is
  // sum_{a, b} k_a k_b L(x + a, y + b) with k = (1/8, 3/4, 1/8) for a = -1, 0, 1.
  std::vector<float> lum(px_.size());
  for (size_t i = 0; i < px_.size(); ++i) lum[i] = px_[i].luminance();
  const float k[3] = {0.125f, 0.75f, 0.125f};
  std::vector<float> rowWeights(size_t(h_), 0.0f);
  cols_.clear();
  cols_.reserve(size_t(h_));
  for (int y = 0; y < h_; ++y) {
    std::vector<float> f(size_t(w_), 0.0f);
    float sinT = std::sin(kPi * (float(y) + 0.5f) / float(h_));
    double rowSum = 0;
    for (int x = 0; x < w_; ++x) {
      float m = 0;
      for (int b = -1; b <= 1; ++b) {
        int yy = std::clamp(y + b, 0, h_ - 1);
        for (int a = -1; a <= 1; ++a) {
          int xx = (x + a + w_) % w_;
          m += k[a + 1] * k[b + 1] * lum[size_t(yy) * size_t(w_) + size_t(xx)];
        }
      }
      f[size_t(x)] = m * sinT;
      rowSum += double(f[size_t(x)]);
    }
    rowWeights[size_t(y)] = float(rowSum);
    cols_.emplace_back(std::move(f));
  }
  rows_ = PiecewiseConstant1D(std::move(rowWeights));
}

void EnvironmentMap::computeIntegral() {
  // Over a row of the periodic bilinear image, the integral in u is the mean of the row's
  // texels; between texel centres in v it is linear, and constant beyond the first and
  // last centres (clamped). So the integral of Le d omega = 2 pi^2 Le sin(pi v) du dv is
  // a sum of closed forms of (a + b v) sin(pi v) in double precision.
  std::vector<std::array<double, 3>> mean(size_t(h_), {0.0, 0.0, 0.0});
  for (int y = 0; y < h_; ++y) {
    for (int x = 0; x < w_; ++x)
      for (int c = 0; c < 3; ++c) mean[size_t(y)][size_t(c)] += double(texel(x, y)[c]);
    for (int c = 0; c < 3; ++c) mean[size_t(y)][size_t(c)] /= double(w_);
  }
  const double pi = M_PI;
  auto prim = [&](double v) { return (std::sin(pi * v) - pi * v * std::cos(pi * v)) / (pi * pi); };
  // The integral over [a, b] of (ma + (mb - ma)(v - a)/(b - a)) sin(pi v) dv.
  auto piece = [&](double a, double b, double ma, double mb) {
    double s0 = (std::cos(pi * a) - std::cos(pi * b)) / pi;
    double s1 = prim(b) - prim(a) - a * s0;
    return ma * s0 + (mb - ma) / (b - a) * s1;
  };
  double sum[3] = {0, 0, 0};
  auto centre = [&](int y) { return (double(y) + 0.5) / double(h_); };
  for (int c = 0; c < 3; ++c) {
    const auto m = [&](int y) { return mean[size_t(y)][size_t(c)]; };
    sum[c] += piece(0.0, centre(0), m(0), m(0));
    for (int y = 0; y + 1 < h_; ++y) sum[c] += piece(centre(y), centre(y + 1), m(y), m(y + 1));
    sum[c] += piece(centre(h_ - 1), 1.0, m(h_ - 1), m(h_ - 1));
  }
  integral_ = Color(float(kTwoPiSquared * sum[0]), float(kTwoPiSquared * sum[1]),
                    float(kTwoPiSquared * sum[2]));
}

float EnvironmentMap::pdfUV(Vec2 uv) const {
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return 0.0f;
  float fx = std::floor((uv.x - std::floor(uv.x)) * float(w_));
  int x = std::clamp(int(fx), 0, w_ - 1);
  int y = std::clamp(int(std::floor(uv.y * float(h_))), 0, h_ - 1);
  return rows_.pdf(y) * cols_[size_t(y)].pdf(x);
}

Vec3 EnvironmentMap::sampleDirection(Vec2 u, float* pdf) const {
  int row, col;
  float pdfRow, pdfCol;
  float v = rows_.sample(u.y, &row, &pdfRow);
  float uu = cols_[size_t(row)].sample(u.x, &col, &pdfCol);
  float sinT = std::sin(kPi * v);
  *pdf = sinT > 0 ? float(double(pdfRow) * double(pdfCol) / (kTwoPiSquared * sinT)) : 0.0f;
  return toWorld(directionOf({uu, v}));
}

float EnvironmentMap::pdfDirection(const Vec3& wi) const {
  Vec3 l = toLocal(wi);
  float len = length(l);
  float sinT = std::sqrt(l.x * l.x + l.z * l.z) / len;
  if (!(sinT > 0)) return 0.0f;
  return float(double(pdfUV(uvOf(l))) / (kTwoPiSquared * sinT));
}

LightSample EnvironmentMap::sampleLi(const Vec3&, Vec2 u, float) const {
  LightSample s;
  float pdf;
  s.wi = sampleDirection(u, &pdf);
  s.dist = kInfinity;
  if (!(pdf > 0)) return s;  // pdf 0 marks the sample void
  s.Li = radianceFrom(s.wi);
  s.pdf = pdf;
  return s;
}

float EnvironmentMap::pdfLi(const Vec3&, const Vec3& wi, const Vec3&, const Vec3&) const {
  return pdfDirection(wi);
}

Color EnvironmentMap::Le(const Vec3&, const Vec3& w) const { return radianceFrom(-w); }

void EnvironmentMap::preprocess(const Bounds3& b) {
  center_ = b.empty() ? Vec3(0.0f) : b.center();
  radius_ = std::max(b.boundingRadius(), 1e-3f) * 1.01f;
}

EmissionSample EnvironmentMap::sampleEmission(Vec2 uPos, Vec2 uDir, float) const {
  // As the constant environment: a direction from the map's distribution, then a point
  // on the disc of the scene's bounding sphere that faces it, behind the scene.
  float pdf;
  Vec3 wi = sampleDirection(uDir, &pdf);
  Vec3 d = -wi;
  Frame f(d);
  Vec2 disk = sampleConcentricDisk(uPos);
  Vec3 o = center_ + (f.s * disk.x + f.t * disk.y) * radius_ - d * radius_;
  // weight = L / (pdf_dir * pdf_pos), pdf_pos = 1 / (pi R^2).
  Color weight = pdf > 0 ? radianceFrom(wi) * (kPi * radius_ * radius_ / pdf) : Color(0.0f);
  return {{o, d}, weight};
}

Color EnvironmentMap::power() const { return integral_ * (kPi * radius_ * radius_); }

std::string EnvironmentMap::describe() const {
  return fmt::format("envmap '{}' {}x{}, radiance integral ({}, {}, {}) W/m^2", name_, w_, h_,
                     integral_.r, integral_.g, integral_.b);
}

}  // namespace haze
