#include "geometry/mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace haze {

void TriangleMesh::applyTransform(const Transform& t) {
  for (auto& p : positions) p = t.point(p);
  for (auto& n : normals) n = normalize(t.normal(n));
  // A mirroring transform flips the winding; keep geometric normals on the side the
  // transformed vertex normals (or the transformed face normals) point to.
  if (t.matrix().determinant3x3() < 0) {
    for (size_t i = 0; i < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
  }
}

void TriangleMesh::flip() {
  for (size_t i = 0; i < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
  for (auto& n : normals) n = -n;
}

std::string TriangleMesh::validate() const {
  if (indices.size() % 3 != 0) return "index count is not a multiple of 3";
  for (size_t i = 0; i < positions.size(); ++i)
    if (!isFinite(positions[i])) return fmt::format("vertex {} is not finite", i);
  for (size_t i = 0; i < normals.size(); ++i)
    if (!isFinite(normals[i])) return fmt::format("normal {} is not finite", i);
  if (!normals.empty() && normals.size() != positions.size())
    return "normal count differs from vertex count";
  if (!uvs.empty() && uvs.size() != positions.size())
    return "texture coordinate count differs from vertex count";
  for (size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= positions.size())
      return fmt::format("face index {} out of range (mesh has {} vertices)", indices[i],
                         positions.size());
  return {};
}

float TriangleMesh::triangleArea(size_t tri) const {
  const Vec3& a = positions[indices[3 * tri]];
  const Vec3& b = positions[indices[3 * tri + 1]];
  const Vec3& c = positions[indices[3 * tri + 2]];
  return 0.5f * length(cross(b - a, c - a));
}

TriangleMesh makeRectangle() {
  TriangleMesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TriangleMesh makeCube() {
  TriangleMesh m;
  // Six faces, each with its own four vertices so that normals are flat.
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (int s = -1; s <= 1; s += 2) {
      Vec3 n = axes[a] * float(s);
      Vec3 u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
      if (s < 0) std::swap(u, v);
      uint32_t base = uint32_t(m.positions.size());
      const float cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        m.positions.push_back(n + u * cu[k] + v * cv[k]);
        m.normals.push_back(n);
        m.uvs.push_back({(cu[k] + 1) * 0.5f, (cv[k] + 1) * 0.5f});
      }
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  return m;
}

TriangleMesh makeDisk(int segments) {
  TriangleMesh m;
  m.positions.push_back({0, 0, 0});
  m.normals.push_back({0, 0, 1});
  for (int i = 0; i < segments; ++i) {
    float phi = 2.0f * kPi * float(i) / float(segments);
    m.positions.push_back({std::cos(phi), std::sin(phi), 0});
    m.normals.push_back({0, 0, 1});
  }
  for (int i = 0; i < segments; ++i) {
    uint32_t a = 1 + uint32_t(i), b = 1 + uint32_t((i + 1) % segments);
    m.indices.insert(m.indices.end(), {0u, a, b});
  }
  return m;
}

TriangleMesh makeCylinder(int segments, int rings) {
  segments = std::max(segments, 3);
  rings = std::max(rings, 1);
  TriangleMesh m;
  const uint32_t columns = uint32_t(segments) + 1;  // the last column repeats the first
  for (int j = 0; j <= rings; ++j) {
    float v = float(j) / float(rings);
    for (int i = 0; i <= segments; ++i) {
      float u = float(i) / float(segments);
      // The seam column takes the first one's position exactly (cos and sin of 2 pi
      // are not exactly 1 and 0 in float).
      float phi = 2.0f * kPi * float(i % segments) / float(segments);
      Vec3 n(std::cos(phi), std::sin(phi), 0);
      m.positions.push_back({n.x, n.y, v});
      m.normals.push_back(n);
      m.uvs.push_back({u, v});
    }
  }
  // Counter-clockwise seen from outside: (a, b, c) with b one step in phi, c one up.
  for (uint32_t j = 0; j < uint32_t(rings); ++j)
    for (uint32_t i = 0; i < uint32_t(segments); ++i) {
      uint32_t a = j * columns + i, b = a + 1, c = b + columns, d = a + columns;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

}  // namespace haze
