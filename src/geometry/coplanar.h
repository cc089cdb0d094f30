// Faces of two shapes that lie in one plane and overlap: where a medium's null boundary
// rests on a surface (a fog box on a floor). Scene::finalize marks such boundaries
// (Shape::touchesSurface) and io/medium_checks.cpp warns about them.
#pragma once
#include <vector>

#include "geometry/shape.h"

namespace haze {

// A plane n.x = d (n's first non-zero component positive) and the box of faces in it.
struct FacePlane {
  Vec3 n;
  float d = 0;
  Bounds3 box;
};

// The distinct planes of a triangle shape's faces, within eps of each other merged; none
// for a sphere or a shape of more than `cap` planes (a curved mesh, not a box).
std::vector<FacePlane> facePlanes(const Shape& s, float eps, size_t cap = 64);

// Whether a face of `surface` lies within eps of one of `planes` and overlaps its faces.
bool meetsPlanes(const Shape& surface, const std::vector<FacePlane>& planes, float eps);

// The distance within which the check treats faces as one plane: how far a ray is
// spawned off a surface anywhere in the scene's bounds.
float coplanarEpsilon(const Bounds3& sceneBounds);

}  // namespace haze
