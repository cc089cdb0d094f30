// Triangle meshes in world space, and the analytic shapes' tessellations.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/transform.h"
#include "core/vec.h"

namespace haze {

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;      // empty, or one per vertex
  std::vector<Vec2> uvs;          // empty, or one per vertex
  std::vector<uint32_t> indices;  // three per triangle

  size_t triangleCount() const { return indices.size() / 3; }
  void applyTransform(const Transform& t);
  void flip();  // reverses the winding and the vertex normals
  // Empty string if valid, else what is wrong (out-of-range index, non-finite vertex).
  std::string validate() const;
  float triangleArea(size_t tri) const;
};

// Mitsuba's unit shapes, before toWorld.
TriangleMesh makeRectangle();  // [-1,1]^2 at z = 0, normal +z
TriangleMesh makeCube();       // [-1,1]^3, normals outward
// Unit disk at z = 0, normal +z, without uvs: a disk shape takes Mitsuba's polar ones
// (Shape::disk).
TriangleMesh makeDisk(int segments = 128);
// Open unit tube (radius 1 around the z axis, z in [0, 1], no end caps), normals
// outward; u = phi / (2 pi), v = z. The seam's vertices are duplicated so that u runs
// from 0 to 1; segments >= 3 around, rings >= 1 along the axis.
TriangleMesh makeCylinder(int segments = 128, int rings = 1);

}  // namespace haze
