// RGB radiometric quantity (radiance, power, coefficients, throughput).
#pragma once
#include <algorithm>
#include <cmath>

namespace haze {

struct Color {
  float r = 0, g = 0, b = 0;
  constexpr Color() = default;
  constexpr explicit Color(float v) : r(v), g(v), b(v) {}
  constexpr Color(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
  float& operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
  constexpr Color operator+(const Color& o) const { return {r + o.r, g + o.g, b + o.b}; }
  constexpr Color operator-(const Color& o) const { return {r - o.r, g - o.g, b - o.b}; }
  constexpr Color operator*(const Color& o) const { return {r * o.r, g * o.g, b * o.b}; }
  constexpr Color operator/(const Color& o) const { return {r / o.r, g / o.g, b / o.b}; }
  constexpr Color operator*(float s) const { return {r * s, g * s, b * s}; }
  constexpr Color operator/(float s) const { return *this * (1.0f / s); }
  Color& operator+=(const Color& o) { return *this = *this + o; }
  Color& operator*=(const Color& o) { return *this = *this * o; }
  Color& operator*=(float s) { return *this = *this * s; }
  constexpr bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }
  constexpr bool isBlack() const { return r == 0 && g == 0 && b == 0; }
  constexpr float maxValue() const { return std::max(r, std::max(g, b)); }
  constexpr float minValue() const { return std::min(r, std::min(g, b)); }
  constexpr float average() const { return (r + g + b) * (1.0f / 3.0f); }
  // Rec. 709 luminance.
  constexpr float luminance() const { return 0.212671f * r + 0.715160f * g + 0.072169f * b; }
  bool isFinite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
  bool isValid() const { return isFinite() && r >= 0 && g >= 0 && b >= 0; }
};

constexpr Color operator*(float s, const Color& c) { return c * s; }
inline Color exp(const Color& c) { return {std::exp(c.r), std::exp(c.g), std::exp(c.b)}; }

}  // namespace haze
