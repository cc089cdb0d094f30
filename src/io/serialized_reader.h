// Mitsuba's .serialized meshes (the `serialized` shape of Mitsuba 0.4 to 0.6 and of
// Mitsuba 2 and 3): one or more zlib-compressed triangle meshes, each behind a small
// header, and a dictionary of their offsets at the end of the file.
//
// Errors are InputErrors as in mesh_io.h: located at `where`, the message naming the
// mesh file (scene.xml:12: meshes/car.serialized: the data of mesh 3 ends early).
#pragma once
#include <string>

#include "core/error.h"
#include "geometry/mesh.h"

namespace haze {

// The mesh at `shapeIndex` (0 for the first) in object space, as in the file: positions,
// the vertex normals (left empty when the file has none, or when its face-normals flag
// asks for flat shading), texture coordinates, indices. Vertex colours are skipped;
// double precision values are converted to float.
TriangleMesh loadSerialized(const std::string& path, int shapeIndex, const SourceLoc& where);

}  // namespace haze
