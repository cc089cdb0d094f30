#include "scene/bump_map.h"

#include <algorithm>
#include <cmath>

#include "geometry/accel.h"

namespace haze {

// --- the rules every tilted normal follows ---

float PerturbedNormalBSDF::shadowing(const Vec3& wi, const BSDFContext& ctx) const {
  // Estevez et al. 2019: the tilt taken as a GGX roughness, alpha^2 = min(tan^2 theta_n /
  // 8, 1) with theta_n the angle between the tilted and the untilted normal, and Smith's
  // masking of the light's direction against the untilted surface, 2 / (1 + sqrt(1 +
  // alpha^2 tan^2 theta_i)), as Mitsuba 3 computes it.
  auto tan2 = [](float c) {
    float c2 = c * c;
    return c2 > 0 ? std::max(0.0f, 1.0f - c2) / c2 : kInfinity;
  };
  const float alpha2 = std::min(0.125f * tan2(ctx.base.z), 1.0f);
  return 2.0f / (1.0f + std::sqrt(1.0f + alpha2 * tan2(dot(wi, ctx.base))));
}

Color PerturbedNormalBSDF::eval(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  if (!sameSide(wi, ctx)) return Color(0.0f);
  Color f = inner_->eval(wo, wi, ctx);
  return rules_.shadowing ? f * shadowing(wi, ctx) : f;
}

float PerturbedNormalBSDF::pdf(const Vec3& wo, const Vec3& wi, const BSDFContext& ctx) const {
  return sameSide(wi, ctx) ? inner_->pdf(wo, wi, ctx) : 0.0f;
}

bool PerturbedNormalBSDF::sample(const Vec3& wo, Vec2 u, float uLobe, const BSDFContext& ctx,
                                 BSDFSample& out) const {
  if (!inner_->sample(wo, u, uLobe, ctx, out) || !sameSide(out.wi, ctx)) return false;
  if (rules_.shadowing) out.weight *= shadowing(out.wi, ctx);
  out.passedThrough = false;  // a tilted sheet is a vertex: shadow rays stop at it
  return true;
}

Vec3 PerturbedNormalBSDF::shadingNormal(const SurfaceHit& hit, const Vec3& wo) const {
  const Vec3 n = inner_->perturbsNormal() ? inner_->shadingNormal(hit, wo) : hit.ns;
  Vec3 t = tilted(hit, n);
  // Mitsuba 3: a tilted normal the viewer sees from behind is mirrored about the
  // untilted one ((x, y, z) -> (-x, -y, z) in its frame).
  if (rules_.flipInvalidNormals && dot(wo, n) * dot(wo, t) <= 0)
    t = normalize(n * (2.0f * dot(t, n)) - t);
  return t;
}

// --- bumpmap ---

Vec2 BumpMapBSDF::gradient(Vec2 uv) const {
  // A step small against any texel, large against float rounding of uv near 1.
  constexpr float h = 1e-4f;
  auto d = [&](float du, float dv) {
    return displacement_->eval({uv.x + du, uv.y + dv}).luminance();
  };
  return {scale_ * (d(h, 0) - d(-h, 0)) / (2 * h), scale_ * (d(0, h) - d(0, -h)) / (2 * h)};
}

Vec3 BumpMapBSDF::tilted(const SurfaceHit& hit, const Vec3& n) const {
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
  return "bumpmap(" + displacement_->describe() + ", " + inner().describe() + ")";
}

// --- normalmap ---

Vec3 NormalMapBSDF::tilted(const SurfaceHit& hit, const Vec3& n) const {
  const Color c = normals_->eval(hit.uv);
  Vec3 local(2.0f * c.r - 1.0f, 2.0f * c.g - 1.0f, 2.0f * c.b - 1.0f);
  float len = length(local);
  if (!(len > 0) || !std::isfinite(len)) return n;
  return normalize(tangentFrame(hit, n).toWorld(local / len));
}

std::string NormalMapBSDF::describe() const {
  return "normalmap(" + normals_->describe() + ", " + inner().describe() + ")";
}

}  // namespace haze
