#include "core/transform.h"

#include <cmath>

namespace haze {

Matrix4 Matrix4::identity() {
  Matrix4 r;
  for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0;
  return r;
}

Matrix4 Matrix4::operator*(const Matrix4& o) const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += m[i][k] * o.m[k][j];
      r.m[i][j] = s;
    }
  return r;
}

Matrix4 Matrix4::transpose() const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
  return r;
}

double Matrix4::determinant3x3() const {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// Gauss-Jordan elimination with partial pivoting.
Matrix4 Matrix4::inverse(bool* ok) const {
  double a[4][8];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a[i][j] = m[i][j];
      a[i][j + 4] = (i == j) ? 1.0 : 0.0;
    }
  bool good = true;
  for (int c = 0; c < 4; ++c) {
    int piv = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[piv][c])) piv = r;
    if (std::abs(a[piv][c]) < 1e-300 || !std::isfinite(a[piv][c])) {
      good = false;
      break;
    }
    if (piv != c)
      for (int j = 0; j < 8; ++j) std::swap(a[c][j], a[piv][j]);
    double inv = 1.0 / a[c][c];
    for (int j = 0; j < 8; ++j) a[c][j] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      double f = a[r][c];
      for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
    }
  }
  if (ok) *ok = good;
  Matrix4 r;
  if (!good) return identity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = a[i][j + 4];
  return r;
}

Transform::Transform(const Matrix4& m) : m_(m) {
  bool ok = false;
  inv_ = m.inverse(&ok);
}

Transform Transform::translate(const Vec3& t) {
  Matrix4 m = Matrix4::identity(), inv = Matrix4::identity();
  for (int i = 0; i < 3; ++i) {
    m.m[i][3] = t[i];
    inv.m[i][3] = -t[i];
  }
  return {m, inv};
}

Transform Transform::scale(const Vec3& s) {
  Matrix4 m = Matrix4::identity();
  for (int i = 0; i < 3; ++i) m.m[i][i] = s[i];
  return Transform(m);
}

Transform Transform::rotate(const Vec3& axis, float angleDeg) {
  double len =
      std::sqrt(double(axis.x) * axis.x + double(axis.y) * axis.y + double(axis.z) * axis.z);
  double x = axis.x / len, y = axis.y / len, z = axis.z / len;
  double th = double(angleDeg) * 3.14159265358979323846 / 180.0;
  double c = std::cos(th), s = std::sin(th), t = 1.0 - c;
  Matrix4 m = Matrix4::identity();
  m.m[0][0] = t * x * x + c;
  m.m[0][1] = t * x * y - s * z;
  m.m[0][2] = t * x * z + s * y;
  m.m[1][0] = t * x * y + s * z;
  m.m[1][1] = t * y * y + c;
  m.m[1][2] = t * y * z - s * x;
  m.m[2][0] = t * x * z - s * y;
  m.m[2][1] = t * y * z + s * x;
  m.m[2][2] = t * z * z + c;
  return {m, m.transpose()};
}

Transform Transform::lookAt(const Vec3& origin, const Vec3& target, const Vec3& up) {
  Vec3 dir = normalize(target - origin);
  Vec3 left = normalize(cross(normalize(up), dir));
  Vec3 newUp = cross(dir, left);
  Matrix4 m = Matrix4::identity();
  for (int i = 0; i < 3; ++i) {
    m.m[i][0] = left[i];
    m.m[i][1] = newUp[i];
    m.m[i][2] = dir[i];
    m.m[i][3] = origin[i];
  }
  return Transform(m);
}

bool Transform::isIdentity() const {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (m_.m[i][j] != (i == j ? 1.0 : 0.0)) return false;
  return true;
}

bool Transform::isValid() const {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(m_.m[i][j])) return false;
  double d = m_.determinant3x3();
  return std::isfinite(d) && std::abs(d) > 1e-30;
}

Vec3 Transform::point(const Vec3& p) const {
  double r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = m_.m[i][0] * p.x + m_.m[i][1] * p.y + m_.m[i][2] * p.z + m_.m[i][3];
  double w = r[3] == 0 ? 1.0 : r[3];
  return {float(r[0] / w), float(r[1] / w), float(r[2] / w)};
}

Vec3 Transform::vector(const Vec3& v) const {
  return {float(m_.m[0][0] * v.x + m_.m[0][1] * v.y + m_.m[0][2] * v.z),
          float(m_.m[1][0] * v.x + m_.m[1][1] * v.y + m_.m[1][2] * v.z),
          float(m_.m[2][0] * v.x + m_.m[2][1] * v.y + m_.m[2][2] * v.z)};
}

Vec3 Transform::normal(const Vec3& n) const {
  return {float(inv_.m[0][0] * n.x + inv_.m[1][0] * n.y + inv_.m[2][0] * n.z),
          float(inv_.m[0][1] * n.x + inv_.m[1][1] * n.y + inv_.m[2][1] * n.z),
          float(inv_.m[0][2] * n.x + inv_.m[1][2] * n.y + inv_.m[2][2] * n.z)};
}

}  // namespace haze
