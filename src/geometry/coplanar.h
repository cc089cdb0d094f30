// Faces of two shapes that lie in one plane and overlap: where a medium's null boundary
// rests on a surface (a fog box on a floor). Scene::finalize marks such boundaries
// (Shape::touchesSurface) and io/medium_checks.cpp warns about them.
#pragma once
#include <vector>

#include "geometry/shape.h"

namespace haze {

// The distance within which faces count as one plane: how far a ray is spawned off a
// surface anywhere in the scene's bounds.
float coplanarEpsilon(const Bounds3& sceneBounds);

// The surfaces (shapes with a BSDF) among `shapes` that a medium's null boundary touches:
// a face of theirs lies within eps of the plane of one of its faces and overlaps those
// faces. None for a shape that is not a null boundary, or for a boundary of more than 64
// distinct planes (a curved mesh, not a box).
std::vector<const Shape*> surfacesTouching(const Shape& boundary, const std::vector<Shape>& shapes,
                                           float eps);

}  // namespace haze
