// Stanford PLY: a header of elements and typed properties, then the data as text or
// as packed binary values of either byte order.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "io/mesh_io.h"
#include "io/mesh_io_detail.h"

namespace haze {
namespace {

using meshio::fail;

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

bool parseType(const std::string& s, PlyType& t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},      {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},    {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16},  {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},    {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32},  {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, type] : names)
    if (s == n) {
      t = type;
      return true;
    }
  return false;
}

size_t sizeOf(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

bool isInteger(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

// Whether a value fits its declared type (an ASCII uchar list length of 6e31 does not:
// converting it to size_t was undefined behaviour that fuzzing found).
bool fitsType(PlyType t, double v) {
  switch (t) {
    case PlyType::Int8:
      return v >= -128 && v <= 127;
    case PlyType::UInt8:
      return v >= 0 && v <= 255;
    case PlyType::Int16:
      return v >= -32768 && v <= 32767;
    case PlyType::UInt16:
      return v >= 0 && v <= 65535;
    case PlyType::Int32:
      return v >= -2147483648.0 && v <= 2147483647.0;
    case PlyType::UInt32:
      return v >= 0 && v <= 4294967295.0;
    case PlyType::Float32:
    case PlyType::Float64:
      return true;
  }
  return true;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;
  bool list = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> props;
};

// Reads the values of the body one at a time, as text or binary.
class PlyBody {
 public:
  PlyBody(const std::string& data, size_t pos, int line, PlyFormat f)
      : data_(data), pos_(pos), line_(line), format_(f) {}

  // False at the end of the data; `bad` is set for text that is not a number.
  bool read(PlyType t, double& out, bool& bad) {
    bad = false;
    if (format_ == PlyFormat::Ascii) return readText(t, out, bad);
    size_t n = sizeOf(t);
    if (pos_ > data_.size() || data_.size() - pos_ < n) return false;
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    bool swap =
        (format_ == PlyFormat::BinaryBigEndian) != (std::endian::native == std::endian::big);
    if (swap)
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case PlyType::Int8:
        out = double(int8_t(b[0]));
        break;
      case PlyType::UInt8:
        out = double(b[0]);
        break;
      case PlyType::Int16:
        out = double(load<int16_t>(b));
        break;
      case PlyType::UInt16:
        out = double(load<uint16_t>(b));
        break;
      case PlyType::Int32:
        out = double(load<int32_t>(b));
        break;
      case PlyType::UInt32:
        out = double(load<uint32_t>(b));
        break;
      case PlyType::Float32:
        out = double(load<float>(b));
        break;
      case PlyType::Float64:
        out = load<double>(b);
        break;
    }
    return true;
  }
  // Text: the line of the last value read; binary: 0 (no lines).
  int line() const { return format_ == PlyFormat::Ascii ? line_ : 0; }
  std::string lastToken() const { return token_; }

 private:
  template <typename T>
  static T load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  bool readText(PlyType t, double& out, bool& bad) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= data_.size()) return false;
    size_t b = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    token_ = data_.substr(b, pos_ - b);
    char* end = nullptr;
    out = std::strtod(token_.c_str(), &end);
    bad = end != token_.c_str() + token_.size() ||
          (isInteger(t) && (!std::isfinite(out) || out != std::floor(out)));
    return true;
  }

  const std::string& data_;
  size_t pos_;
  int line_;
  PlyFormat format_;
  std::string token_;
};

struct Header {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t bodyStart = 0;
  int bodyLine = 1;
};

Header readHeader(const std::string& data, const SourceLoc& where, const std::string& path) {
  Header h;
  size_t pos = 0;
  int line = 0;
  bool haveFormat = false;
  for (;;) {
    if (pos >= data.size()) fail(where, path, line, "the PLY header has no 'end_header'");
    size_t eol = data.find('\n', pos);
    if (eol == std::string::npos) eol = data.size();
    std::string text = data.substr(pos, eol - pos);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    pos = eol + 1;
    ++line;
    std::istringstream ss(text);
    std::string key;
    ss >> key;
    if (line == 1) {
      if (key != "ply") fail(where, path, 1, "not a PLY file (the first line is not 'ply')");
      continue;
    }
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string f, version;
      ss >> f >> version;
      if (f == "ascii")
        h.format = PlyFormat::Ascii;
      else if (f == "binary_little_endian")
        h.format = PlyFormat::BinaryLittleEndian;
      else if (f == "binary_big_endian")
        h.format = PlyFormat::BinaryBigEndian;
      else
        fail(where, path, line, fmt::format("unknown PLY format '{}'", f));
      haveFormat = true;
    } else if (key == "element") {
      PlyElement e;
      std::string count, rest;
      ss >> e.name >> count;
      char* end = nullptr;
      unsigned long long n = std::strtoull(count.c_str(), &end, 10);
      if (e.name.empty() || count.empty() || *end != '\0' || count[0] == '-' || (ss >> rest))
        fail(where, path, line, "expected 'element NAME COUNT'");
      e.count = size_t(n);
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) fail(where, path, line, "a property before any element");
      PlyProperty p;
      std::string type, rest;
      ss >> type;
      if (type == "list") {
        std::string countType, itemType;
        ss >> countType >> itemType >> p.name;
        p.list = true;
        if (!parseType(countType, p.countType) || !isInteger(p.countType))
          fail(where, path, line, fmt::format("bad list count type '{}'", countType));
        type = itemType;
      } else {
        ss >> p.name;
      }
      if (!parseType(type, p.type)) fail(where, path, line, fmt::format("unknown type '{}'", type));
      if (p.name.empty() || (ss >> rest)) fail(where, path, line, "malformed property line");
      h.elements.back().props.push_back(p);
    } else if (key == "end_header") {
      break;
    } else {
      fail(where, path, line, fmt::format("unknown PLY header line '{}'", text));
    }
  }
  if (!haveFormat) fail(where, path, line, "the PLY header has no 'format' line");
  h.bodyStart = std::min(pos, data.size());
  h.bodyLine = line + 1;
  return h;
}

int findProp(const PlyElement& e, std::initializer_list<const char*> names) {
  for (const char* n : names)
    for (size_t i = 0; i < e.props.size(); ++i)
      if (!e.props[i].list && e.props[i].name == n) return int(i);
  return -1;
}

}  // namespace

TriangleMesh loadPly(const std::string& path, const SourceLoc& where) {
  std::string data = meshio::readFile(path, where);
  Header h = readHeader(data, where, path);

  const PlyElement* vertexElem = nullptr;
  for (const auto& e : h.elements)
    if (e.name == "vertex") vertexElem = &e;
  if (!vertexElem) fail(where, path, 0, "the PLY file has no 'vertex' element");
  size_t vertexCount = vertexElem->count;
  if (vertexCount > 0xFFFFFFFFull) fail(where, path, 0, "too many vertices");

  TriangleMesh mesh;
  PlyBody body(data, h.bodyStart, h.bodyLine, h.format);
  bool sawFaces = false;
  for (const auto& e : h.elements) {
    bool isVertex = &e == vertexElem, isFace = e.name == "face";
    int px = -1, py = -1, pz = -1, pnx = -1, pny = -1, pnz = -1, pu = -1, pv = -1, pidx = -1;
    if (isVertex) {
      px = findProp(e, {"x"}), py = findProp(e, {"y"}), pz = findProp(e, {"z"});
      if (px < 0 || py < 0 || pz < 0)
        fail(where, path, 0, "the 'vertex' element lacks an x, y or z property");
      pnx = findProp(e, {"nx"}), pny = findProp(e, {"ny"}), pnz = findProp(e, {"nz"});
      if (pnx < 0 || pny < 0 || pnz < 0) pnx = pny = pnz = -1;
      pu = findProp(e, {"u", "s", "texture_u", "texture_s"});
      pv = findProp(e, {"v", "t", "texture_v", "texture_t"});
      if (pu < 0 || pv < 0) pu = pv = -1;
      mesh.positions.reserve(std::min(e.count, data.size()));
      if (pnx >= 0) mesh.normals.reserve(std::min(e.count, data.size()));
      if (pu >= 0) mesh.uvs.reserve(std::min(e.count, data.size()));
    }
    if (isFace) {
      sawFaces = true;
      for (size_t i = 0; i < e.props.size(); ++i)
        if (e.props[i].list &&
            (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
          pidx = int(i);
      if (pidx < 0) fail(where, path, 0, "the 'face' element has no vertex_indices list");
    }
    // An element without properties holds nothing to read, however many items it
    // claims (looping over 2^63 empty items was a hang that fuzzing found).
    if (e.props.empty()) continue;
    std::vector<double> values(e.props.size());
    std::vector<uint32_t> face;
    for (size_t item = 0; item < e.count; ++item) {
      auto itemNote = [&]() {
        return body.line() > 0 ? std::string()
                               : fmt::format(" ({} {} of {})", e.name, item, e.count);
      };
      auto get = [&](PlyType t) {
        double v = 0;
        bool bad = false;
        if (!body.read(t, v, bad))
          fail(where, path, body.line(),
               fmt::format("the file ends early, in element '{}' ({} of {})", e.name, item,
                           e.count));
        if (bad)
          fail(where, path, body.line(),
               fmt::format("'{}' is not a valid {} value", body.lastToken(),
                           isInteger(t) ? "integer" : "number"));
        if (!fitsType(t, v))
          fail(where, path, body.line(),
               fmt::format("'{}' is out of the range of its integer type", body.lastToken()));
        return v;
      };
      for (size_t p = 0; p < e.props.size(); ++p) {
        const PlyProperty& prop = e.props[p];
        if (!prop.list) {
          values[p] = get(prop.type);
          continue;
        }
        double n = get(prop.countType);
        if (n < 0)
          fail(where, path, body.line(), fmt::format("negative list length{}", itemNote()));
        bool indices = isFace && int(p) == pidx;
        if (indices) face.clear();
        for (size_t k = 0; k < size_t(n); ++k) {
          double v = get(prop.type);
          if (!indices) continue;
          if (v < 0 || v >= double(vertexCount))
            fail(where, path, body.line(),
                 fmt::format("face refers to vertex {}, but the file has {}{}", v, vertexCount,
                             itemNote()));
          face.push_back(uint32_t(v));
        }
      }
      if (isVertex) {
        Vec3 pos = Vec3(float(values[px]), float(values[py]), float(values[pz]));
        if (!isFinite(pos))
          fail(where, path, body.line(),
               fmt::format("vertex {} is not finite{}", item, itemNote()));
        mesh.positions.push_back(pos);
        if (pnx >= 0) {
          Vec3 n = Vec3(float(values[pnx]), float(values[pny]), float(values[pnz]));
          if (!isFinite(n))
            fail(where, path, body.line(),
                 fmt::format("normal of vertex {} is not finite{}", item, itemNote()));
          mesh.normals.push_back(n);
        }
        if (pu >= 0) mesh.uvs.emplace_back(float(values[pu]), float(values[pv]));
      } else if (isFace) {
        if (face.size() < 3)
          fail(where, path, body.line(),
               fmt::format("a face with {} vertices{}", face.size(), itemNote()));
        for (size_t k = 1; k + 1 < face.size(); ++k)
          mesh.indices.insert(mesh.indices.end(), {face[0], face[k], face[k + 1]});
      }
    }
  }
  if (!sawFaces)
    fail(where, path, 0, "the PLY file has no 'face' element (point clouds are not meshes)");
  meshio::finish(mesh, where, path);
  return mesh;
}

}  // namespace haze
