// Affine transforms as 4x4 matrices, composed as Mitsuba composes <transform> children.
#pragma once
#include <array>

#include "core/vec.h"

namespace haze {

struct Matrix4 {
  std::array<std::array<double, 4>, 4> m{};
  static Matrix4 identity();
  Matrix4 operator*(const Matrix4& o) const;
  Matrix4 inverse(bool* ok = nullptr) const;
  Matrix4 transpose() const;
  double determinant3x3() const;
};

class Transform {
 public:
  Transform() : m_(Matrix4::identity()), inv_(Matrix4::identity()) {}
  explicit Transform(const Matrix4& m);
  Transform(const Matrix4& m, const Matrix4& inv) : m_(m), inv_(inv) {}

  static Transform translate(const Vec3& t);
  static Transform scale(const Vec3& s);
  // Rotation by angleDeg degrees around axis (right-handed).
  static Transform rotate(const Vec3& axis, float angleDeg);
  // Camera-to-world: +z looks at target, +y is up, +x points left (Mitsuba's lookat).
  static Transform lookAt(const Vec3& origin, const Vec3& target, const Vec3& up);

  Transform operator*(const Transform& o) const { return {m_ * o.m_, o.inv_ * inv_}; }
  Transform inverse() const { return {inv_, m_}; }
  const Matrix4& matrix() const { return m_; }
  bool isIdentity() const;
  // False if the linear part is singular or not finite.
  bool isValid() const;

  Vec3 point(const Vec3& p) const;
  Vec3 vector(const Vec3& v) const;
  // Normals transform by the inverse transpose.
  Vec3 normal(const Vec3& n) const;

 private:
  Matrix4 m_, inv_;
};

}  // namespace haze
