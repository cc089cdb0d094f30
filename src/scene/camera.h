// Sensors. Camera space as Mitsuba's: +z forward, +y up, +x left; film pixel (0, 0) is
// the top-left corner.
#pragma once
#include <string>

#include "core/transform.h"
#include "core/vec.h"

namespace haze {

class Medium;

class Camera {
 public:
  enum class Kind { Perspective, Orthographic };
  // fovDeg is the horizontal field of view in degrees (perspective only).
  Camera(Kind kind, const Transform& toWorld, int width, int height, float fovXDeg, float nearClip,
         float farClip);
  // filmPos in pixels, continuous: [0, width) x [0, height).
  Ray generateRay(Vec2 filmPos) const;
  std::string describe() const;
  int width() const { return width_; }
  int height() const { return height_; }
  Kind kind() const { return kind_; }
  const Medium* medium = nullptr;

 private:
  Kind kind_;
  Transform toWorld_;
  int width_, height_;
  float fovX_, tanX_, tanY_, near_, far_;
};

// Converts a field of view given along fovAxis into the horizontal one.
float horizontalFov(float fovDeg, const std::string& fovAxis, int width, int height);

}  // namespace haze
