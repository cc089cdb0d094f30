#include "core/spectrum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace haze {

namespace {

constexpr double kCieFirst = 360, kCieStep = 5;
constexpr int kCieCount = 95;  // 360, 365, ..., 830 nm
// Rows x-bar, y-bar, z-bar (the CIE 1931 2-degree standard observer).
constexpr double kCie[3][kCieCount] =
#include "cie1931.inc"
    ;
constexpr double kCieLast = kCieFirst + kCieStep * (kCieCount - 1);

struct XYZ {
  double x = 0, y = 0, z = 0;
};

// Integral over 360-830 nm of f times the colour matching functions, by the trapezoid
// rule on a 0.05 nm grid (f and the table are piecewise linear: the error is far below
// a float's precision).
XYZ integrate(const std::function<double(double)>& f) {
  constexpr double h = 0.05;
  const int n = int(std::lround((kCieLast - kCieFirst) / h));
  XYZ sum;
  for (int i = 0; i <= n; ++i) {
    const double l = kCieFirst + h * i, w = (i == 0 || i == n) ? 0.5 * h : h;
    const double v = f(l);
    if (v == 0) continue;
    const Vec3 c = cieXYZ(l);
    sum.x += w * v * c.x;
    sum.y += w * v * c.y;
    sum.z += w * v * c.z;
  }
  return sum;
}

// The integral of y-bar, by which every spectrum's XYZ is divided.
double yIntegral() {
  static const double v = [] {
    double s = 0;
    for (int i = 0; i + 1 < kCieCount; ++i) s += 0.5 * kCieStep * (kCie[1][i] + kCie[1][i + 1]);
    return s;
  }();
  return v;
}

Vec3 normalised(const XYZ& xyz) {
  const double inv = 1.0 / yIntegral();
  return {float(xyz.x * inv), float(xyz.y * inv), float(xyz.z * inv)};
}

Color clampNegative(const Color& c) {
  return {std::max(c.r, 0.0f), std::max(c.g, 0.0f), std::max(c.b, 0.0f)};
}

}  // namespace

Vec3 cieXYZ(double l) {
  if (!(l >= kCieFirst && l <= kCieLast)) return Vec3(0.0f);
  const double u = (l - kCieFirst) / kCieStep;
  const int i = std::min(int(u), kCieCount - 2);
  const double t = u - i;
  auto at = [&](int row) { return float((1 - t) * kCie[row][i] + t * kCie[row][i + 1]); };
  return {at(0), at(1), at(2)};
}

Vec3 spectrumToXYZ(std::vector<SpectrumSample> s) {
  if (s.empty()) return Vec3(0.0f);
  if (s.size() >= 2) {
    // Mitsuba's zero-extension: non-zero ends fall to 0 over one average spacing.
    const double spacing = (s.back().wavelength - s.front().wavelength) / double(s.size() - 1);
    if (s.front().value != 0) s.insert(s.begin(), {s.front().wavelength - spacing, 0.0});
    if (s.back().value != 0) s.push_back({s.back().wavelength + spacing, 0.0});
  }
  auto eval = [&](double l) {
    if (l < s.front().wavelength || l > s.back().wavelength) return 0.0;
    auto hi = std::upper_bound(s.begin(), s.end(), l,
                               [](double v, const SpectrumSample& p) { return v < p.wavelength; });
    if (hi == s.end()) return s.back().value;
    auto lo = hi - 1;
    const double t = (l - lo->wavelength) / (hi->wavelength - lo->wavelength);
    return (1 - t) * lo->value + t * hi->value;
  };
  return normalised(integrate(eval));
}

Color xyzToLinearSRGB(const Vec3& c) {
  // ITU-R BT.709 / sRGB primaries with the D65 white point.
  return {3.240479f * c.x - 1.537150f * c.y - 0.498535f * c.z,
          -0.969256f * c.x + 1.875991f * c.y + 0.041556f * c.z,
          0.055648f * c.x - 0.204043f * c.y + 1.057311f * c.z};
}

Color spectrumToRGB(const std::vector<SpectrumSample>& samples) {
  return clampNegative(xyzToLinearSRGB(spectrumToXYZ(samples)));
}

double planck(double wavelengthNm, double kelvin) {
  // Planck's law, B = 2 h c^2 / (l^5 (exp(h c / (l k T)) - 1)), per metre of wavelength;
  // the 1e-9 takes it to per nanometre. CODATA 2010 constants, as Mitsuba uses.
  constexpr double c = 299792458.0, h = 6.62606957e-34, k = 1.3806488e-23;
  const double l = wavelengthNm * 1e-9;
  return 2 * h * c * c / (std::pow(l, 5) * std::expm1(h * c / (l * k * kelvin))) * 1e-9;
}

Color blackbodyToRGB(double kelvin, double scale) {
  XYZ xyz = integrate([&](double l) { return planck(l, kelvin); });
  Color rgb = clampNegative(xyzToLinearSRGB(normalised(xyz)));
  return rgb * float(scale);
}

}  // namespace haze
