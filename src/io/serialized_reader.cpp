// Mitsuba's .serialized mesh format, as Mitsuba 0.6 reads it (src/librender/trimesh.cpp,
// TriMesh::loadCompressed and readOffsetDictionary) and as Mitsuba 3 documents it
// (src/shapes/serialized.cpp). Everything is little endian. Each mesh is
//   uint16 0x041C (the format identifier), uint16 version (3, or 4 which adds a name),
// then a zlib stream of
//   uint32 flags: 0x0001 vertex normals, 0x0002 texture coordinates, 0x0008 vertex
//                 colours, 0x0010 face normals, 0x1000 single / 0x2000 double precision
//   (version 4) the shape's name, UTF-8, NUL-terminated
//   uint64 vertex count, uint64 triangle count
//   positions (xyz), normals (xyz), texture coordinates (uv), colours (rgb), each only
//   when its flag is set, as float or double
//   triangles: three uint32 indices each (uint64 when there are more than 2^32 vertices)
// and the file ends with an offset dictionary: each mesh's offset in the file (uint64 in
// version 4, uint32 in version 3), then the number of meshes as a uint32.
#include "io/serialized_reader.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/memory.h"
#include "io/mesh_io_detail.h"

namespace haze {
namespace {

constexpr uint16_t kIdentifier = 0x041C;
constexpr uint32_t kHasNormals = 0x0001, kHasTexcoords = 0x0002, kHasColors = 0x0008,
                   kFaceNormals = 0x0010, kDoublePrecision = 0x2000;
// DEFLATE expands at most 1032-fold (a 258-byte match in two bits), so a stream can
// never hold more than this many bytes per compressed byte.
constexpr double kMaxInflation = 1032;
// The longest name read (Mitsuba's names are object names of a few bytes).
constexpr size_t kMaxName = 1 << 20;

uint16_t le16(const unsigned char* p) { return uint16_t(p[0] | p[1] << 8); }
uint32_t le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint64_t le64(const unsigned char* p) { return uint64_t(le32(p)) | uint64_t(le32(p + 4)) << 32; }

// A double as float; finite values beyond float's range become infinite (and are then
// rejected as non-finite), rather than converted with undefined behaviour.
float narrow(double d) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (d > kMax) return std::numeric_limits<float>::infinity();
  if (d < -kMax) return -std::numeric_limits<float>::infinity();
  return float(d);
}

// What an error names: the file, the scene line, the mesh and (once read) its counts.
struct Context {
  const std::string& path;
  const SourceLoc& where;
  int index = 0;
  bool counted = false;
  uint64_t vertices = 0, triangles = 0;

  [[noreturn]] void fail(const std::string& what) const { meshio::fail(where, path, 0, what); }
  [[noreturn]] void endsEarly(const char* what, bool truncated) const {
    std::string claims =
        counted ? fmt::format(" (it claims {} vertices and {} triangles)", vertices, triangles)
                : "";
    if (truncated) fail(fmt::format("the file ends early, in mesh {}'s {}{}", index, what, claims));
    fail(fmt::format("the data of mesh {} ends early, in its {}{}", index, what, claims));
  }
};

// The decompressed bytes of one mesh, read in order through a small buffer, so that
// nothing is allocated beyond what the stream really holds.
class Inflater {
 public:
  Inflater(const Context& ctx, const unsigned char* data, size_t size)
      : ctx_(ctx), next_(data), left_(size), buf_(1 << 16) {
    // 15 + 32: a zlib stream (as Mitsuba writes) or a gzip one, told apart by its header.
    if (inflateInit2(&zs_, 15 + 32) != Z_OK) ctx_.fail("cannot start the zlib decompressor");
  }
  ~Inflater() { inflateEnd(&zs_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  void read(void* out, size_t n, const char* what) {
    auto* o = static_cast<unsigned char*>(out);
    while (n > 0) {
      if (pos_ == end_ && !fill()) ctx_.endsEarly(what, truncated_);
      size_t k = std::min(n, end_ - pos_);
      std::memcpy(o, buf_.data() + pos_, k);
      pos_ += k;
      o += k;
      n -= k;
    }
  }
  uint32_t u32(const char* what) {
    unsigned char b[4];
    read(b, 4, what);
    return le32(b);
  }
  uint64_t u64(const char* what) {
    unsigned char b[8];
    read(b, 8, what);
    return le64(b);
  }
  // Reads the stream to its end, so that zlib checks its checksum (what is left after
  // the mesh is bounded as the mesh was).
  void finish() {
    while (fill()) pos_ = end_;
    if (truncated_) ctx_.endsEarly("checksum (the end of its compressed data)", true);
  }
  // At most how many more bytes the stream can yield.
  double maxBytesLeft() const {
    return kMaxInflation * double(left_ + zs_.avail_in) + double(end_ - pos_) + 65536.0;
  }

 private:
  // Decompresses the next piece into the buffer; false at the end of the stream or of
  // the file (truncated_ then says which).
  bool fill() {
    pos_ = end_ = 0;
    while (end_ == 0) {
      if (streamEnd_) return false;
      if (zs_.avail_in == 0 && left_ > 0) {
        size_t k = std::min<size_t>(left_, size_t(1) << 30);
        zs_.next_in = const_cast<unsigned char*>(next_);
        zs_.avail_in = uInt(k);
        next_ += k;
        left_ -= k;
      }
      zs_.next_out = buf_.data();
      zs_.avail_out = uInt(buf_.size());
      int rc = inflate(&zs_, Z_NO_FLUSH);
      end_ = buf_.size() - zs_.avail_out;
      if (rc == Z_STREAM_END) {
        streamEnd_ = true;
      } else if (rc == Z_BUF_ERROR && end_ == 0) {
        truncated_ = true;  // no input left, and the stream is not finished
        streamEnd_ = true;
      } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
        ctx_.fail(fmt::format("the compressed data of mesh {} is corrupt (zlib: {})", ctx_.index,
                              zs_.msg ? zs_.msg : zError(rc)));
      }
    }
    return true;
  }

  const Context& ctx_;
  z_stream zs_{};
  const unsigned char* next_;  // input not yet handed to zlib
  size_t left_;
  std::vector<unsigned char> buf_;
  size_t pos_ = 0, end_ = 0;
  bool streamEnd_ = false, truncated_ = false;
};

// Reads `count` reals (float, or double with `dbl`) and passes each to put() as float.
template <typename Put>
void readReals(Inflater& in, uint64_t count, bool dbl, const char* what, Put put) {
  const size_t size = dbl ? 8 : 4;
  unsigned char buf[1 << 15];
  while (count > 0) {
    size_t n = size_t(std::min<uint64_t>(count, sizeof buf / size));
    in.read(buf, n * size, what);
    for (size_t i = 0; i < n; ++i) {
      const unsigned char* p = buf + i * size;
      put(dbl ? narrow(std::bit_cast<double>(le64(p))) : std::bit_cast<float>(le32(p)));
    }
    count -= n;
  }
}

std::vector<Vec3> readVec3s(Inflater& in, uint64_t count, bool dbl, const char* what) {
  std::vector<Vec3> v;
  float c[3];
  int k = 0;
  readReals(in, 3 * count, dbl, what, [&](float x) {
    c[k++] = x;
    if (k == 3) {
      v.emplace_back(c[0], c[1], c[2]);
      k = 0;
    }
  });
  return v;
}

// The header at `offset`: checks the identifier and returns the version.
uint16_t readHeader(const Context& ctx, const std::string& data, uint64_t offset) {
  std::string mesh = offset == 0 ? "" : fmt::format("mesh {} (at byte {}): ", ctx.index, offset);
  if (data.size() < 4 || offset > data.size() - 4)
    ctx.fail(mesh + "too short for a .serialized header (4 bytes)");
  const auto* p = reinterpret_cast<const unsigned char*>(data.data()) + offset;
  uint16_t id = le16(p), version = le16(p + 2);
  if (id == 0x1C04)
    ctx.fail(mesh +
             "written by an old Mitsuba (identifier 0x1C04): re-export it with Mitsuba 0.4 "
             "or later");
  if (id != kIdentifier)
    ctx.fail(fmt::format("{}not a Mitsuba .serialized mesh (identifier 0x{:04X}, not 0x041C)", mesh,
                         id));
  if (version != 3 && version != 4)
    ctx.fail(fmt::format("{}.serialized version {}; haze reads versions 3 and 4", mesh, version));
  return version;
}

// Where mesh `index` (> 0) starts, from the dictionary at the end of the file.
uint64_t meshOffset(const Context& ctx, const std::string& data, uint16_t version) {
  const size_t entry = version == 4 ? 8 : 4;
  const auto* end = reinterpret_cast<const unsigned char*>(data.data()) + data.size();
  uint32_t count = data.size() >= 8 ? le32(end - 4) : 0;
  // The dictionary is valid if it fits behind the first header (as Mitsuba's
  // readOffsetDictionary checks); without one, the file holds a single mesh.
  if (count == 0 || uint64_t(count) * entry > data.size() - 8)
    ctx.fail(
        fmt::format("shapeIndex {} is out of range: the file has no mesh dictionary at its "
                    "end, so it holds 1 mesh (shapeIndex 0)",
                    ctx.index));
  if (uint64_t(ctx.index) >= count)
    ctx.fail(fmt::format("shapeIndex {} is out of range: the file holds {}", ctx.index,
                         count == 1
                             ? "1 mesh (shapeIndex 0)"
                             : fmt::format("{} meshes (shapeIndex 0 to {})", count, count - 1)));
  const unsigned char* e = end - 4 - entry * (count - uint64_t(ctx.index));
  uint64_t offset = version == 4 ? le64(e) : le32(e);
  if (offset > data.size() - 4)
    ctx.fail(
        fmt::format("the mesh dictionary places mesh {} at byte {}, past the end of the "
                    "file ({} bytes)",
                    ctx.index, offset, data.size()));
  return offset;
}

}  // namespace

TriangleMesh loadSerialized(const std::string& path, int shapeIndex, const SourceLoc& where) {
  Context ctx{path, where, shapeIndex};
  if (shapeIndex < 0) ctx.fail(fmt::format("shapeIndex {} is negative", shapeIndex));
  const std::string data = meshio::readFile(path, where);
  uint16_t version = readHeader(ctx, data, 0);
  uint64_t offset = 0;
  if (shapeIndex > 0) {
    offset = meshOffset(ctx, data, version);
    version = readHeader(ctx, data, offset);
  }
  Inflater in(ctx, reinterpret_cast<const unsigned char*>(data.data()) + offset + 4,
              data.size() - offset - 4);

  const uint32_t flags = in.u32("header");
  if (version == 4) {
    size_t n = 0;
    for (char c = 1; c != 0; ++n) {
      if (n == kMaxName)
        ctx.fail(fmt::format("the name of mesh {} runs past {} bytes without its end (a NUL)",
                             shapeIndex, kMaxName));
      in.read(&c, 1, "name");
    }
  }
  ctx.vertices = in.u64("header");
  ctx.triangles = in.u64("header");
  ctx.counted = true;
  const uint64_t nv = ctx.vertices, nt = ctx.triangles;
  const bool dbl = flags & kDoublePrecision;
  const bool normals = flags & kHasNormals, uvs = flags & kHasTexcoords,
             colors = flags & kHasColors;

  // The counts against what the rest of the file can hold, before anything is allocated.
  const double real = dbl ? 8 : 4;
  const double perVertex = real * (3 + (normals ? 3 : 0) + (uvs ? 2 : 0) + (colors ? 3 : 0));
  const double need = double(nv) * perVertex + double(nt) * 3 * (nv > 0xFFFFFFFFull ? 8 : 4);
  if (need > in.maxBytesLeft())
    ctx.fail(
        fmt::format("mesh {} claims {} vertices and {} triangles, more than the rest of the "
                    "file can hold",
                    shapeIndex, nv, nt));
  if (nv > 0xFFFFFFFFull)
    ctx.fail(fmt::format("mesh {} has {} vertices; haze indexes at most 2^32", shapeIndex, nv));
  const double meshBytes = double(nv) * (12 + (normals ? 12 : 0) + (uvs ? 8 : 0)) + double(nt) * 12;
  // The mesh, then its BVH (and smooth normals) beside it: about twice its arrays.
  std::string shortfall = memoryShortfall(uint64_t(2 * meshBytes));
  if (!shortfall.empty())
    ctx.fail(
        fmt::format("mesh {} ({} vertices, {} triangles) needs {}", shapeIndex, nv, nt, shortfall));

  TriangleMesh mesh;
  mesh.positions = readVec3s(in, nv, dbl, "vertex positions");
  if (normals) {
    mesh.normals = readVec3s(in, nv, dbl, "vertex normals");
    // Flat shading asked for by the file (Mitsuba's faceNormals): no vertex normals.
    if (flags & kFaceNormals) mesh.normals.clear();
  }
  if (uvs) {
    float u = 0;
    bool first = true;
    readReals(in, 2 * nv, dbl, "texture coordinates", [&](float x) {
      if (first)
        u = x;
      else
        mesh.uvs.emplace_back(u, x);
      first = !first;
    });
  }
  if (colors) readReals(in, 3 * nv, dbl, "vertex colours", [](float) {});
  unsigned char buf[1 << 15];
  for (uint64_t left = 3 * nt; left > 0;) {
    size_t n = size_t(std::min<uint64_t>(left, sizeof buf / 4));
    in.read(buf, 4 * n, "triangle indices");
    for (size_t i = 0; i < n; ++i) mesh.indices.push_back(le32(buf + 4 * i));
    left -= n;
  }
  in.finish();

  for (size_t i = 0; i < mesh.uvs.size(); ++i)
    if (!std::isfinite(mesh.uvs[i].x) || !std::isfinite(mesh.uvs[i].y))
      ctx.fail(fmt::format("texture coordinate {} is not finite", i));
  meshio::finish(mesh, where, path);
  return mesh;
}

}  // namespace haze
