#include "scene/bump_map.h"

#include <cmath>

#include "geometry/accel.h"

namespace haze {

Vec2 BumpMapBSDF::gradient(Vec2 uv) const {
  // A step small against any texel, large against float rounding of uv near 1.
  constexpr float h = 1e-4f;
  auto d = [&](float du, float dv) {
    return displacement_->eval({uv.x + du, uv.y + dv}).luminance();
  };
  return {scale_ * (d(h, 0) - d(-h, 0)) / (2 * h), scale_ * (d(0, h) - d(0, -h)) / (2 * h)};
}

Vec3 BumpMapBSDF::shadingNormal(const SurfaceHit& hit) const {
  const Vec3 n = inner_->perturbsNormal() ? inner_->shadingNormal(hit) : hit.ns;
  SurfaceDerivatives dp = surfaceDerivatives(hit);
  Vec2 g = gradient(hit.uv);
  // Blinn's displaced surface p + D(u, v) n, its normal's derivative left out: the
  // tangents keep their components in the tangent plane and gain dD/du, dD/dv along n.
  Vec3 pu = dp.dpdu + n * (g.x - dot(n, dp.dpdu));
  Vec3 pv = dp.dpdv + n * (g.y - dot(n, dp.dpdv));
  Vec3 c = cross(pu, pv);
  float len = length(c);
  if (!(len > 0) || !std::isfinite(len)) return n;
  c = c / len;
  return dot(c, hit.ng) < 0 ? -c : c;  // on the outside, where ng points
}

std::string BumpMapBSDF::describe() const {
  return "bumpmap(" + displacement_->describe() + ", " + inner_->describe() + ")";
}

}  // namespace haze
