#include "scene/camera.h"

#include <fmt/format.h>

#include <cmath>

namespace haze {

float horizontalFov(float fovDeg, const std::string& axis, int width, int height) {
  double aspect = double(width) / double(height);
  double t = std::tan(fovDeg * M_PI / 360.0);
  double tx = t;
  if (axis == "y" || (axis == "smaller" && aspect > 1) || (axis == "larger" && aspect < 1)) {
    tx = t * aspect;
  } else if (axis == "diagonal") {
    // tan(diag/2) = sqrt(tx^2 + ty^2) with ty = tx / aspect.
    tx = t * aspect / std::sqrt(1.0 + aspect * aspect);
  }
  return float(2.0 * std::atan(tx) * 180.0 / M_PI);
}

Camera::Camera(Kind kind, const Transform& toWorld, int width, int height, float fovXDeg,
               float nearClip, float farClip)
    : kind_(kind),
      toWorld_(toWorld),
      width_(width),
      height_(height),
      fovX_(fovXDeg),
      near_(nearClip),
      far_(farClip) {
  float aspect = float(width) / float(height);
  tanX_ = std::tan(fovXDeg * kPi / 360.0f);
  tanY_ = tanX_ / aspect;
  if (kind == Kind::Orthographic) {
    tanX_ = 1.0f;
    tanY_ = 1.0f / aspect;
  }
}

Ray Camera::generateRay(Vec2 filmPos) const {
  // Screen coordinates in [-1, 1], x to the right of the image, y up.
  float sx = 2.0f * filmPos.x / float(width_) - 1.0f;
  float sy = 1.0f - 2.0f * filmPos.y / float(height_);
  Ray r;
  if (kind_ == Kind::Perspective) {
    Vec3 dLocal = normalize(Vec3(-sx * tanX_, sy * tanY_, 1.0f));
    Vec3 dWorld = toWorld_.vector(dLocal);
    float len = length(dWorld);
    Vec3 d = dWorld / len;
    Vec3 o = toWorld_.point({0, 0, 0});
    // Clip planes are distances along the camera's z axis.
    float scale = len / dLocal.z;
    r.o = o + d * (near_ * scale);
    r.d = d;
    r.tMax = (far_ - near_) * scale;
  } else {
    Vec3 oLocal(-sx * tanX_, sy * tanY_, near_);
    Vec3 d = normalize(toWorld_.vector({0, 0, 1}));
    r.o = toWorld_.point(oLocal);
    r.d = d;
    r.tMax = (far_ - near_) * length(toWorld_.vector({0, 0, 1}));
  }
  return r;
}

std::string Camera::describe() const {
  Vec3 o = toWorld_.point({0, 0, 0});
  Vec3 d = normalize(toWorld_.vector({0, 0, 1}));
  if (kind_ == Kind::Perspective)
    return fmt::format(
        "perspective {}x{} fov(x)={:.4g} origin=({}, {}, {}) dir=({:.4g}, {:.4g}, "
        "{:.4g}) nearClip={} farClip={}",
        width_, height_, fovX_, o.x, o.y, o.z, d.x, d.y, d.z, near_, far_);
  return fmt::format("orthographic {}x{} origin=({}, {}, {}) dir=({:.4g}, {:.4g}, {:.4g})", width_,
                     height_, o.x, o.y, o.z, d.x, d.y, d.z);
}

}  // namespace haze
