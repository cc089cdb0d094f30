#include "io/mesh_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "core/log.h"
#include "core/memory.h"
#include "io/mesh_io_detail.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
#pragma GCC diagnostic pop

namespace haze {

namespace meshio {

void fail(const SourceLoc& where, const std::string& path, int line, const std::string& what) {
  std::string at = line > 0 ? fmt::format("{}:{}", path, line) : path;
  if (where.file.empty()) throw InputError(SourceLoc{path, line}, what);
  throw InputError(where, fmt::format("{}: {}", at, what));
}

std::string readFile(const std::string& path, const SourceLoc& where) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(where, path, 0, fmt::format("cannot open mesh file: {}", std::strerror(errno)));
  // Loading holds the text, the parser's arrays, the mesh and its BVH: about four times
  // the file. Refuse at once what could not fit, rather than run out of memory.
  std::string shortfall = fileMemoryShortfall(path, 4);
  if (!shortfall.empty()) fail(where, path, 0, "the mesh file " + shortfall);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(where, path, 0, "cannot read mesh file");
  return ss.str();
}

void finish(TriangleMesh& mesh, const SourceLoc& where, const std::string& path) {
  if (mesh.triangleCount() == 0) fail(where, path, 0, "the mesh has no triangles");
  for (const auto& n : mesh.normals)
    if (isFinite(n) && lengthSquared(n) == 0.0f) {
      logWarning(fmt::format("{}: {} has zero-length vertex normals; computing smooth normals",
                             where.file.empty() ? path : where.str(), path));
      mesh.normals.clear();
      break;
    }
  std::string bad = mesh.validate();
  if (!bad.empty()) fail(where, path, 0, bad);
}

}  // namespace meshio

namespace {

using meshio::fail;

// Strict number: the whole token, finite.
bool parseFinite(const char* b, const char* e, double& out) {
  std::string tok(b, e);
  char* end = nullptr;
  errno = 0;
  out = std::strtod(tok.c_str(), &end);
  return !tok.empty() && end == tok.c_str() + tok.size() && std::isfinite(out) &&
         std::abs(out) <= 3.4e38;
}

bool parseIndex(const std::string& s, long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0;
}

// tinyobjloader accepts what it cannot parse as 0 and only warns about indices out of
// range; this pass finds those problems first, with their line numbers. It also blanks
// every line haze does not read (anything but v, vt, vn and f), so that tinyobjloader
// never parses them: its readers of other lines (skin weights "vw", "mtllib" files)
// are beyond what haze checks (fuzzing found "vw" converting a huge number to int).
void checkObjText(std::string& text, const SourceLoc& where, const std::string& path) {
  long counts[3] = {0, 0, 0};  // v, vt, vn
  long maxIndex[3] = {0, 0, 0};
  int maxLine[3] = {0, 0, 0};
  const char* kindName[3] = {"vertex", "texture coordinate", "normal"};
  int line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    ++line;
    // Lines end at \n, \r or \r\n, as tinyobjloader reads them.
    size_t eol = text.find_first_of("\r\n", pos);
    if (eol == std::string::npos) eol = text.size();
    size_t next = eol + (text.compare(eol, 2, "\r\n") == 0 ? 2 : 1);
    std::vector<std::pair<const char*, const char*>> toks;
    const char* p = text.data() + pos;
    const char* end = text.data() + eol;
    const size_t lineStart = pos;
    pos = next;
    if (std::memchr(p, '\0', size_t(end - p)))
      fail(where, path, line, "a NUL byte: an OBJ file is text");
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      if (p >= end || *p == '#') break;
      const char* b = p;
      while (p < end && *p != ' ' && *p != '\t') ++p;
      toks.emplace_back(b, p);
    }
    if (toks.empty()) continue;
    std::string key(toks[0].first, toks[0].second);
    int need = key == "v" ? 3 : key == "vn" ? 3 : key == "vt" ? 1 : 0;
    if (need > 0) {
      if (int(toks.size()) - 1 < need)
        fail(where, path, line, fmt::format("'{}' needs {} numbers", key, need));
      size_t n = key == "vt" ? std::min<size_t>(toks.size() - 1, 2) : 3;
      for (size_t i = 1; i <= n; ++i) {
        double v;
        if (!parseFinite(toks[i].first, toks[i].second, v))
          fail(where, path, line,
               fmt::format("'{}' is not a finite number",
                           std::string(toks[i].first, toks[i].second)));
      }
      counts[key == "v" ? 0 : key == "vt" ? 1 : 2]++;
      continue;
    }
    if (key != "f") {
      std::fill(text.begin() + long(lineStart), text.begin() + long(eol), ' ');
      continue;
    }
    if (toks.size() < 4) fail(where, path, line, "a face needs at least 3 vertices");
    for (size_t i = 1; i < toks.size(); ++i) {
      std::string corner(toks[i].first, toks[i].second);
      std::string part[3];
      size_t s1 = corner.find('/');
      part[0] = corner.substr(0, s1);
      if (s1 != std::string::npos) {
        size_t s2 = corner.find('/', s1 + 1);
        part[1] = corner.substr(s1 + 1, s2 == std::string::npos ? s2 : s2 - s1 - 1);
        if (s2 != std::string::npos) part[2] = corner.substr(s2 + 1);
      }
      for (int k = 0; k < 3; ++k) {
        if (part[k].empty()) {
          if (k == 0) fail(where, path, line, fmt::format("bad face corner '{}'", corner));
          continue;
        }
        long idx;
        if (!parseIndex(part[k], idx) || idx == 0)
          fail(where, path, line,
               fmt::format("bad {} index '{}' in face corner '{}'", kindName[k], part[k], corner));
        if (idx < 0) {
          if (-idx > counts[k])
            fail(where, path, line,
                 fmt::format("face refers to {} {} (relative), but only {} precede it", kindName[k],
                             idx, counts[k]));
        } else if (idx > maxIndex[k]) {
          maxIndex[k] = idx;
          maxLine[k] = line;
        }
      }
    }
  }
  for (int k = 0; k < 3; ++k)
    if (maxIndex[k] > counts[k])
      fail(where, path, maxLine[k],
           fmt::format("face refers to {} {}, but the file has {}", kindName[k], maxIndex[k],
                       counts[k]));
}

struct TripleHash {
  size_t operator()(const std::array<int, 3>& k) const {
    uint64_t h = uint64_t(uint32_t(k[0])) * 0x9E3779B97F4A7C15ull;
    h ^= uint64_t(uint32_t(k[1])) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= uint64_t(uint32_t(k[2])) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return size_t(h);
  }
};

}  // namespace

TriangleMesh loadObj(const std::string& path, const SourceLoc& where) {
  std::string text = meshio::readFile(path, where);
  checkObjText(text, where, path);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(text);
  // No MaterialReader: materials (mtllib) are not read.
  bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, true);
  if (!ok || !err.empty()) {
    std::string msg = err.substr(0, err.find('\n'));
    fail(where, path, 0, msg.empty() ? "cannot parse the OBJ file" : msg);
  }

  // The text check above gives line numbers; this one guarantees what is indexed
  // exists, whatever tinyobjloader made of the text.
  const long nv = long(attrib.vertices.size() / 3), nn = long(attrib.normals.size() / 3),
             nt = long(attrib.texcoords.size() / 2);
  for (auto x : attrib.vertices)
    if (!std::isfinite(double(x))) fail(where, path, 0, "a vertex coordinate is not finite");
  bool allNormals = true, allUvs = true;
  for (const auto& s : shapes)
    for (const auto& idx : s.mesh.indices) {
      if (idx.vertex_index < 0 || idx.vertex_index >= nv || idx.normal_index >= nn ||
          idx.texcoord_index >= nt)
        fail(where, path, 0, "a face index is out of range");
      allNormals = allNormals && idx.normal_index >= 0;
      allUvs = allUvs && idx.texcoord_index >= 0;
    }

  TriangleMesh mesh;
  std::unordered_map<std::array<int, 3>, uint32_t, TripleHash> remap;
  for (const auto& s : shapes) {
    size_t offset = 0;
    for (unsigned char fv : s.mesh.num_face_vertices) {
      if (fv != 3) fail(where, path, 0, "a face could not be triangulated");
      for (size_t c = 0; c < 3; ++c) {
        const tinyobj::index_t& idx = s.mesh.indices[offset + c];
        std::array<int, 3> key = {idx.vertex_index, allUvs ? idx.texcoord_index : -1,
                                  allNormals ? idx.normal_index : -1};
        auto [it, inserted] = remap.emplace(key, uint32_t(mesh.positions.size()));
        if (inserted) {
          size_t v = size_t(key[0]);
          mesh.positions.emplace_back(float(attrib.vertices[3 * v]),
                                      float(attrib.vertices[3 * v + 1]),
                                      float(attrib.vertices[3 * v + 2]));
          if (allNormals) {
            size_t n = size_t(key[2]);
            mesh.normals.emplace_back(float(attrib.normals[3 * n]),
                                      float(attrib.normals[3 * n + 1]),
                                      float(attrib.normals[3 * n + 2]));
          }
          if (allUvs) {
            size_t t = size_t(key[1]);
            mesh.uvs.emplace_back(float(attrib.texcoords[2 * t]),
                                  float(attrib.texcoords[2 * t + 1]));
          }
        }
        mesh.indices.push_back(it->second);
      }
      offset += fv;
    }
  }
  meshio::finish(mesh, where, path);
  return mesh;
}

void computeSmoothNormals(TriangleMesh& mesh) {
  // Vertices at bit-identical positions share one normal.
  struct PosHash {
    size_t operator()(const Vec3& p) const {
      uint32_t b[3];
      std::memcpy(b, &p, sizeof b);
      return size_t(b[0] * 73856093u ^ b[1] * 19349663u ^ b[2] * 83492791u);
    }
  };
  std::unordered_map<Vec3, uint32_t, PosHash> group;
  std::vector<uint32_t> groupOf(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    groupOf[i] = group.emplace(mesh.positions[i], uint32_t(group.size())).first->second;
  std::vector<Vec3> sum(group.size(), Vec3(0.0f));
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t* idx = &mesh.indices[3 * t];
    Vec3 p[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]};
    Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
    float len = length(n);
    if (!(len > 0)) continue;
    n = n / len;
    for (int c = 0; c < 3; ++c) {
      Vec3 a = p[(c + 1) % 3] - p[c], b = p[(c + 2) % 3] - p[c];
      float la = length(a), lb = length(b);
      if (!(la > 0 && lb > 0)) continue;
      float cosAngle = std::clamp(dot(a, b) / (la * lb), -1.0f, 1.0f);
      sum[groupOf[idx[c]]] += n * std::acos(cosAngle);
    }
  }
  mesh.normals.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    Vec3 n = sum[groupOf[i]];
    float len = length(n);
    // A vertex only on degenerate triangles: any unit vector keeps the mesh valid; the
    // renderer falls back to the geometric normal where the interpolation cancels.
    mesh.normals[i] = len > 0 ? n / len : Vec3(0, 0, 1);
  }
}

}  // namespace haze
