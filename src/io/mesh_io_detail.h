// Helpers shared by the mesh readers (mesh_io.cpp, ply_reader.cpp); not a public API.
#pragma once
#include <string>

#include "core/error.h"
#include "geometry/mesh.h"

namespace haze::meshio {

// Throws the InputError described in mesh_io.h; line 0: no line known.
[[noreturn]] void fail(const SourceLoc& where, const std::string& path, int line,
                       const std::string& what);
// The whole file, or an error naming it.
std::string readFile(const std::string& path, const SourceLoc& where);
// Common checks once a mesh is read: has triangles, valid indices and finite values;
// zero-length vertex normals are dropped (with a warning).
void finish(TriangleMesh& mesh, const SourceLoc& where, const std::string& path);

}  // namespace haze::meshio
