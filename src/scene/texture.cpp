#include "scene/texture.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace haze {

namespace {
std::string colorStr(const Color& c) { return fmt::format("({}, {}, {})", c.r, c.g, c.b); }

// Mitsuba's checkerboard index: the coordinate times 2, truncated toward zero, modulo 2
// made positive.
int parity(float x) {
  long i = long(x * 2.0f);
  return int(((i % 2) + 2) % 2);
}
}  // namespace

Color CheckerboardTexture::eval(Vec2 uvIn) const {
  Vec2 uv = uv_.apply(uvIn);
  // color0 where both parities agree, color1 where they differ.
  return parity(uv.x) == parity(uv.y) ? c0_ : c1_;
}

std::string CheckerboardTexture::describe() const {
  return fmt::format("checkerboard color0={} color1={}", colorStr(c0_), colorStr(c1_));
}

BitmapTexture::BitmapTexture(int width, int height, std::vector<Color> texels, Wrap wrapU,
                             Wrap wrapV, bool nearest, const UVTransform& t, std::string name)
    : w_(width),
      h_(height),
      texels_(std::move(texels)),
      wrapU_(wrapU),
      wrapV_(wrapV),
      nearest_(nearest),
      uv_(t),
      name_(std::move(name)) {
  min_ = kInfinity;
  max_ = -kInfinity;
  double sum[3] = {0, 0, 0};
  for (const Color& c : texels_) {
    min_ = std::min(min_, c.minValue());
    max_ = std::max(max_, c.maxValue());
    for (int k = 0; k < 3; ++k) sum[k] += c[k];
  }
  const double n = double(std::max<size_t>(texels_.size(), 1));
  mean_ = Color(float(sum[0] / n), float(sum[1] / n), float(sum[2] / n));
  // Zero and One wrap modes add those values outside the image.
  if (wrapU_ == Wrap::Zero || wrapV_ == Wrap::Zero) min_ = std::min(min_, 0.0f);
  if (wrapU_ == Wrap::One || wrapV_ == Wrap::One) max_ = std::max(max_, 1.0f);
}

namespace {
// Wraps integer coordinate i into [0, n), or returns -1 (Zero) / -2 (One) outside.
long wrapIndex(long i, long n, BitmapTexture::Wrap mode) {
  if (i >= 0 && i < n) return i;
  switch (mode) {
    case BitmapTexture::Wrap::Repeat:
      return ((i % n) + n) % n;
    case BitmapTexture::Wrap::Mirror: {
      long p = ((i % (2 * n)) + 2 * n) % (2 * n);
      return p < n ? p : 2 * n - 1 - p;
    }
    case BitmapTexture::Wrap::Clamp:
      return std::clamp(i, 0L, n - 1);
    case BitmapTexture::Wrap::Zero:
      return -1;
    case BitmapTexture::Wrap::One:
      return -2;
  }
  return -1;
}
}  // namespace

Color BitmapTexture::texel(long x, long y) const {
  long i = wrapIndex(x, w_, wrapU_), j = wrapIndex(y, h_, wrapV_);
  if (i == -2 || j == -2) return Color(1.0f);
  if (i < 0 || j < 0) return Color(0.0f);
  return texels_[size_t(j) * size_t(w_) + size_t(i)];
}

Color BitmapTexture::eval(Vec2 uvIn) const {
  Vec2 uv = uv_.apply(uvIn);
  // Texel centres at (i + 0.5) / width; row 0 at v = 0.
  float x = uv.x * float(w_) - 0.5f, y = uv.y * float(h_) - 0.5f;
  if (!std::isfinite(x) || !std::isfinite(y)) return Color(0.0f);
  float fx = std::floor(x), fy = std::floor(y);
  long x0 = long(fx), y0 = long(fy);
  if (nearest_) return texel(long(std::floor(x + 0.5f)), long(std::floor(y + 0.5f)));
  float tx = x - fx, ty = y - fy;
  return (texel(x0, y0) * (1 - tx) + texel(x0 + 1, y0) * tx) * (1 - ty) +
         (texel(x0, y0 + 1) * (1 - tx) + texel(x0 + 1, y0 + 1) * tx) * ty;
}

std::string BitmapTexture::describe() const {
  return fmt::format("bitmap '{}' {}x{}{}", name_, w_, h_, nearest_ ? " (nearest)" : "");
}

float ScaleTexture::minimum() const {
  float a = inner_->minimum(), b = inner_->maximum();
  float lo = kInfinity;
  for (int k = 0; k < 3; ++k) lo = std::min({lo, a * scale_[k], b * scale_[k]});
  return lo;
}

float ScaleTexture::maximum() const {
  float a = inner_->minimum(), b = inner_->maximum();
  float hi = -kInfinity;
  for (int k = 0; k < 3; ++k) hi = std::max({hi, a * scale_[k], b * scale_[k]});
  return hi;
}

std::string ScaleTexture::describe() const {
  return fmt::format("scale {} of {}", colorStr(scale_), inner_->describe());
}

std::string SpectrumParam::describe() const { return t_ ? t_->describe() : colorStr(c_); }

}  // namespace haze
