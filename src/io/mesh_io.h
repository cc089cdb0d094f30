// Triangle mesh files: Wavefront OBJ (through tinyobjloader) and Stanford PLY (ascii,
// binary little and big endian). Both return the mesh in object space, as in the file.
//
// Errors are InputErrors located at `where` (the scene file line that names the mesh)
// whose message names the mesh file and, where known, its line:
//   scene.xml:12: meshes/bunny.obj:7: face refers to vertex 9, but the file has 8
// With an empty `where` the mesh file itself is the location.
#pragma once
#include <string>

#include "core/error.h"
#include "geometry/mesh.h"

namespace haze {

// Merges every object and group of the file into one mesh; polygons are triangulated.
// Vertices are shared per distinct (v, vt, vn) triple. Normals and texture coordinates
// are kept when every face corner has them, dropped otherwise.
TriangleMesh loadObj(const std::string& path, const SourceLoc& where);

// vertex: x y z, optional nx ny nz and u v (or s t, texture_u texture_v, texture_s
// texture_t); face: vertex_indices (or vertex_index), polygons split into fans. Every
// other element and property is skipped.
TriangleMesh loadPly(const std::string& path, const SourceLoc& where);

// Smooth vertex normals, as Mitsuba computes for meshes that have none: each
// triangle's normal weighted by its angle at the vertex, summed over every vertex at
// the same position (so seams in the texture coordinates stay smooth).
void computeSmoothNormals(TriangleMesh& mesh);

}  // namespace haze
