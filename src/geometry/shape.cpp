#include "geometry/shape.h"

#include <algorithm>

#include "core/sampling.h"

namespace haze {

void Shape::finalize() {
  cdf_.clear();
  if (kind == Kind::Sphere) {
    area_ = 4.0f * kPi * radius * radius;
    return;
  }
  double total = 0;
  cdf_.reserve(mesh.triangleCount());
  for (size_t i = 0; i < mesh.triangleCount(); ++i) {
    total += mesh.triangleArea(i);
    cdf_.push_back(float(total));
  }
  area_ = float(total);
}

Shape::AreaSample Shape::sampleArea(Vec2 u, float uSel) const {
  if (kind == Kind::Sphere) {
    Vec3 d = sampleUniformSphere(u);
    return {center + d * radius, flipNormals ? -d : d};
  }
  float target = uSel * area_;
  size_t tri = size_t(std::upper_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin());
  tri = std::min(tri, cdf_.size() - 1);
  const uint32_t* idx = &mesh.indices[3 * tri];
  const Vec3 &a = mesh.positions[idx[0]], &b = mesh.positions[idx[1]], &c = mesh.positions[idx[2]];
  Vec2 bc = sampleUniformTriangle(u);
  Vec3 p = a * bc.x + b * bc.y + c * (1.0f - bc.x - bc.y);
  Vec3 n = normalize(cross(b - a, c - a));
  // Orient the normal as Accel::intersect does: the interpolated normal decides the side.
  if (!mesh.normals.empty()) {
    Vec3 ns = mesh.normals[idx[0]] * bc.x + mesh.normals[idx[1]] * bc.y +
              mesh.normals[idx[2]] * (1.0f - bc.x - bc.y);
    if (dot(ns, n) < 0) n = -n;
  }
  return {p, n};
}

}  // namespace haze
