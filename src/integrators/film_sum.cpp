#include "integrators/film_sum.h"

#include <cmath>
#include <stdexcept>

namespace haze {

Int128 FilmSum::toFixed(double x) {
  // ldexp scales by a power of two, exactly; the conversion truncates toward zero, the
  // same way on every machine.
  if (!(std::fabs(x) <= kMaxAdd)) x = std::isnan(x) ? 0.0 : std::copysign(kMaxAdd, x);
  return Int128(std::ldexp(x, kFractionBits));
}

double FilmSum::toDouble(Int128 v) { return std::ldexp(double(v), -kFractionBits); }

size_t FilmSum::add(const std::vector<double>& values) {
  if (values.size() != v_.size()) throw std::logic_error("FilmSum::add: size mismatch");
  size_t clamped = 0;
  for (size_t i = 0; i < v_.size(); ++i) {
    if (!(std::fabs(values[i]) <= kMaxAdd)) ++clamped;
    v_[i] += toFixed(values[i]);
  }
  return clamped;
}

void FilmSum::add(const FilmSum& other) {
  if (other.v_.size() != v_.size()) throw std::logic_error("FilmSum::add: size mismatch");
  for (size_t i = 0; i < v_.size(); ++i) v_[i] += other.v_[i];
}

}  // namespace haze
