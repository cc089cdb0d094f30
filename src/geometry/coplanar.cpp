#include "geometry/coplanar.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/accel.h"

namespace haze {

namespace {

// A plane n.x = d (n's first non-zero component positive) and the box of faces in it.
struct FacePlane {
  Vec3 n;
  float d = 0;
  Bounds3 box;
};

std::optional<FacePlane> trianglePlane(const TriangleMesh& m, size_t t) {
  const Vec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]],
             &c = m.positions[m.indices[3 * t + 2]];
  Vec3 n = cross(b - a, c - a);
  float len = length(n);
  if (!(len > 0) || !std::isfinite(len)) return std::nullopt;
  n = n / len;
  float first = n.x != 0 ? n.x : (n.y != 0 ? n.y : n.z);
  if (first < 0) n = -1.0f * n;
  FacePlane p{n, dot(n, a), {}};
  p.box.expand(a);
  p.box.expand(b);
  p.box.expand(c);
  return p;
}

bool samePlane(const FacePlane& a, const FacePlane& b, float eps) {
  return std::abs(dot(a.n, b.n)) > 1.0f - 1e-5f && std::abs(a.d - b.d) <= eps;
}

bool boxesMeet(const Bounds3& a, const Bounds3& b, float eps) {
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] > b.hi[k] + eps || b.lo[k] > a.hi[k] + eps) return false;
  return true;
}

// The distinct planes of a triangle shape's faces, within eps of each other merged; none
// for a sphere or a shape of more than `cap` planes.
std::vector<FacePlane> facePlanes(const Shape& s, float eps, size_t cap = 64) {
  std::vector<FacePlane> planes;
  if (s.kind != Shape::Kind::Triangles) return planes;
  for (size_t t = 0; t < s.mesh.triangleCount(); ++t) {
    std::optional<FacePlane> p = trianglePlane(s.mesh, t);
    if (!p) continue;
    auto same = std::find_if(planes.begin(), planes.end(),
                             [&](const FacePlane& q) { return samePlane(q, *p, eps); });
    if (same != planes.end()) {
      same->box.expand(p->box);
      continue;
    }
    if (planes.size() == cap) return {};
    planes.push_back(*p);
  }
  return planes;
}

// Whether a face of `surface` lies within eps of one of `planes` and overlaps its faces.
bool meetsPlanes(const Shape& surface, const std::vector<FacePlane>& planes, float eps) {
  if (surface.kind != Shape::Kind::Triangles || planes.empty()) return false;
  for (size_t t = 0; t < surface.mesh.triangleCount(); ++t) {
    std::optional<FacePlane> p = trianglePlane(surface.mesh, t);
    if (!p) continue;
    for (const FacePlane& q : planes)
      if (samePlane(q, *p, eps) && boxesMeet(q.box, p->box, eps)) return true;
  }
  return false;
}

}  // namespace

float coplanarEpsilon(const Bounds3& b) { return std::max(rayEpsilon(b.lo), rayEpsilon(b.hi)); }

std::vector<const Shape*> surfacesTouching(const Shape& boundary, const std::vector<Shape>& shapes,
                                           float eps) {
  std::vector<const Shape*> out;
  if (boundary.bsdf || !boundary.isMediumTransition()) return out;
  const std::vector<FacePlane> planes = facePlanes(boundary, eps);
  for (const Shape& s : shapes)
    if (&s != &boundary && s.bsdf && meetsPlanes(s, planes, eps)) out.push_back(&s);
  return out;
}

}  // namespace haze
