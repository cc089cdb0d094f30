#include "scene/film.h"

#include <fmt/format.h>

#include <cmath>

namespace haze {
namespace {
// Tent on [-r, r] by inversion of its CDF.
float sampleTent(float u, float r) {
  if (u < 0.5f) return r * (std::sqrt(2.0f * u) - 1.0f);
  return r * (1.0f - std::sqrt(2.0f - 2.0f * u));
}
}  // namespace

Vec2 FilmFilter::sampleOffset(Rng& rng) const {
  switch (kind) {
    case Kind::Box: {
      Vec2 u = rng.next2D();
      return {(u.x - 0.5f) * 2.0f * radius, (u.y - 0.5f) * 2.0f * radius};
    }
    case Kind::Tent: {
      Vec2 u = rng.next2D();
      return {sampleTent(u.x, radius), sampleTent(u.y, radius)};
    }
    case Kind::Gaussian:
    default: {
      // Box-Muller, rejecting draws outside the truncation radius (separable filter).
      for (int tries = 0; tries < 64; ++tries) {
        Vec2 u = rng.next2D();
        float r = stddev * std::sqrt(-2.0f * std::log(1.0f - u.x));
        float phi = 2.0f * kPi * u.y;
        Vec2 o{r * std::cos(phi), r * std::sin(phi)};
        if (std::abs(o.x) <= radius && std::abs(o.y) <= radius) return o;
      }
      return {0, 0};
    }
  }
}

std::string FilmFilter::describe() const {
  switch (kind) {
    case Kind::Box:
      return fmt::format("box(radius={})", radius);
    case Kind::Tent:
      return fmt::format("tent(radius={})", radius);
    default:
      return fmt::format("gaussian(stddev={}, radius={})", stddev, radius);
  }
}

}  // namespace haze
