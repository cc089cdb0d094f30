// The .serialized mesh reader (io/serialized_reader.h) on files written here with
// zlib: every version, precision and optional array, several meshes in one file, bad
// files of every kind, and the <shape type="serialized"> plugin.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>

#include "io/serialized_reader.h"
#include "loader_fixture.h"

namespace haze {
namespace {

using namespace test;

// --- a small writer of the format (see the comment atop serialized_reader.cpp) ---

struct Spec {
  int version = 4;
  bool dbl = false;
  std::string name = "quad";
  std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<Vec3> normals, colors;
  std::vector<Vec2> uvs;
  std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  uint32_t extraFlags = 0;
  std::optional<uint64_t> vertexCount, triangleCount;  // what the header claims
  std::optional<double> firstX;                        // positions[0].x, as a double
};

void put(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += char((v >> (8 * i)) & 0xFF);
}
void putReal(std::string& out, double v, bool dbl) {
  if (dbl)
    put(out, std::bit_cast<uint64_t>(v), 8);
  else
    put(out, std::bit_cast<uint32_t>(float(v)), 4);
}

std::string rawBody(const Spec& s) {
  uint32_t flags = (s.dbl ? 0x2000u : 0x1000u) | s.extraFlags;
  if (!s.normals.empty()) flags |= 0x0001;
  if (!s.uvs.empty()) flags |= 0x0002;
  if (!s.colors.empty()) flags |= 0x0008;
  std::string out;
  put(out, flags, 4);
  if (s.version == 4) out += s.name + '\0';
  put(out, s.vertexCount.value_or(s.positions.size()), 8);
  put(out, s.triangleCount.value_or(s.indices.size() / 3), 8);
  auto vec3s = [&](const std::vector<Vec3>& v, bool positions) {
    for (size_t i = 0; i < v.size(); ++i) {
      putReal(out, positions && i == 0 && s.firstX ? *s.firstX : double(v[i].x), s.dbl);
      putReal(out, v[i].y, s.dbl);
      putReal(out, v[i].z, s.dbl);
    }
  };
  vec3s(s.positions, true);
  vec3s(s.normals, false);
  for (const Vec2& t : s.uvs) {
    putReal(out, t.x, s.dbl);
    putReal(out, t.y, s.dbl);
  }
  vec3s(s.colors, false);
  for (uint32_t i : s.indices) put(out, i, 4);
  return out;
}

std::string deflate(const std::string& raw) {
  uLongf size = compressBound(uLong(raw.size()));
  std::string out(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                      reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 9),
            Z_OK);
  out.resize(size);
  return out;
}

std::string header(int version) {
  std::string out;
  put(out, 0x041C, 2);
  put(out, uint64_t(version), 2);
  return out;
}

// The meshes one after another, then the offset dictionary (in the first's version).
std::string serialized(const std::vector<Spec>& specs) {
  std::string out;
  std::vector<uint64_t> offsets;
  for (const Spec& s : specs) {
    offsets.push_back(out.size());
    out += header(s.version) + deflate(rawBody(s));
  }
  for (uint64_t o : offsets) put(out, o, specs[0].version == 4 ? 8 : 4);
  put(out, specs.size(), 4);
  return out;
}

class Serialized : public LoaderTest {
 protected:
  // loadSerialized must fail with "scene.xml:7: FILE: ..." holding every needle.
  void expectBad(const std::string& name, const std::string& bytes,
                 const std::vector<std::string>& needles, int index = 0) {
    std::string path = write(name, bytes);
    try {
      loadSerialized(path, index, {"scene.xml", 7});
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      std::string msg = e.what();
      EXPECT_EQ(msg.rfind("scene.xml:7: " + path + ": ", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << msg;
    }
  }
};

const std::vector<uint32_t> kQuadIndices = {0, 1, 2, 0, 2, 3};

// --- good files ---

TEST_F(Serialized, EveryVersionAndPrecision) {
  for (int version : {3, 4})
    for (bool dbl : {false, true}) {
      SCOPED_TRACE(fmt::format("version {}, {}", version, dbl ? "double" : "single"));
      Spec s;
      s.version = version;
      s.dbl = dbl;
      s.positions = {{0.1f, 0, 0}, {1, 0.2f, 0}, {1, 1, 0.3f}, {-2, 1, 0}};
      TriangleMesh m = loadSerialized(write("m.serialized", serialized({s})), 0, {});
      EXPECT_EQ(m.positions.size(), 4u);
      for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(m.positions[i].x, s.positions[i].x);
        EXPECT_EQ(m.positions[i].y, s.positions[i].y);
        EXPECT_EQ(m.positions[i].z, s.positions[i].z);
      }
      EXPECT_TRUE(m.normals.empty());
      EXPECT_TRUE(m.uvs.empty());
      EXPECT_EQ(m.indices, kQuadIndices);
    }
}

TEST_F(Serialized, DoublesAreRoundedToFloat) {
  Spec s;
  s.dbl = true;
  s.firstX = 0.1;  // not a float: the nearest float comes back
  TriangleMesh m = loadSerialized(write("d.serialized", serialized({s})), 0, {});
  EXPECT_EQ(m.positions[0].x, 0.1f);
}

TEST_F(Serialized, NormalsUvsAndColors) {
  for (bool dbl : {false, true}) {
    Spec s;
    s.dbl = dbl;
    s.normals = {{0, 0, 1}, {0, 0.6f, 0.8f}, {0, 0, 1}, {1, 0, 0}};
    s.uvs = {{0, 0}, {1, 0}, {1, 1}, {0.25f, 0.75f}};
    s.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    TriangleMesh m = loadSerialized(write("n.serialized", serialized({s})), 0, {});
    ASSERT_EQ(m.normals.size(), 4u);
    ASSERT_EQ(m.uvs.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(m.normals[i].x, s.normals[i].x);
      EXPECT_EQ(m.normals[i].y, s.normals[i].y);
      EXPECT_EQ(m.normals[i].z, s.normals[i].z);
      EXPECT_EQ(m.uvs[i].x, s.uvs[i].x);
      EXPECT_EQ(m.uvs[i].y, s.uvs[i].y);
    }
    EXPECT_EQ(m.indices, kQuadIndices);  // the colours were skipped, not read as indices
    // Only uvs, only colours.
    Spec u = s;
    u.normals.clear();
    u.colors.clear();
    m = loadSerialized(write("u.serialized", serialized({u})), 0, {});
    EXPECT_TRUE(m.normals.empty());
    ASSERT_EQ(m.uvs.size(), 4u);
    EXPECT_EQ(m.uvs[3].y, 0.75f);
    Spec c = s;
    c.normals.clear();
    c.uvs.clear();
    m = loadSerialized(write("c.serialized", serialized({c})), 0, {});
    EXPECT_TRUE(m.uvs.empty());
    EXPECT_EQ(m.indices, kQuadIndices);
  }
}

TEST_F(Serialized, FaceNormalsFlagLeavesNoNormals) {
  Spec s;
  s.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  s.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  s.extraFlags = 0x0010;
  TriangleMesh m = loadSerialized(write("f.serialized", serialized({s})), 0, {});
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(m.uvs.size(), 4u);  // what follows the normals is still read in its place
  EXPECT_EQ(m.indices, kQuadIndices);
}

TEST_F(Serialized, TwoMeshesInOneFile) {
  for (int version : {3, 4}) {
    Spec a, b;
    a.version = b.version = version;
    b.name = "triangle";
    b.positions = {{5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
    b.indices = {0, 2, 1};
    b.uvs = {{0, 0}, {1, 0}, {0, 1}};
    std::string path = write("two.serialized", serialized({a, b}));
    TriangleMesh m0 = loadSerialized(path, 0, {});
    EXPECT_EQ(m0.positions.size(), 4u);
    EXPECT_EQ(m0.indices, kQuadIndices);
    EXPECT_TRUE(m0.uvs.empty());
    TriangleMesh m1 = loadSerialized(path, 1, {});
    ASSERT_EQ(m1.positions.size(), 3u);
    EXPECT_EQ(m1.positions[1].x, 6.0f);
    EXPECT_EQ(m1.indices, (std::vector<uint32_t>{0, 2, 1}));
    EXPECT_EQ(m1.uvs.size(), 3u);
    expectBad("two.serialized", serialized({a, b}), {"shapeIndex 2", "holds 2 meshes"}, 2);
  }
}

// --- bad files: one line each, naming the file ---

TEST_F(Serialized, BadHeaders) {
  std::string good = serialized({Spec()});
  expectBad("short.serialized", good.substr(0, 3), {"too short"});
  expectBad("empty.serialized", "", {"too short"});
  std::string id = good;
  id[0] = 'P';
  expectBad("id.serialized", id, {"not a Mitsuba .serialized mesh", "0x0450"});
  std::string old = good;
  std::swap(old[0], old[1]);
  expectBad("old.serialized", old, {"old Mitsuba"});
  std::string v2 = good;
  v2[2] = 2;
  expectBad("v2.serialized", v2, {"version 2", "3 and 4"});
}

TEST_F(Serialized, CorruptOrTruncatedData) {
  // A deflate block of the reserved type 3, behind a valid zlib header.
  expectBad("block.serialized", header(4) + std::string("\x78\x9c\x07\x00\x00\x00", 6),
            {"corrupt", "zlib"});
  // A wrong checksum at the end of the stream.
  std::string good = serialized({Spec()});
  std::string sum = good;
  sum[sum.size() - 8 - 4 - 1] ^= 0x55;  // the last byte of the stream's Adler-32
  expectBad("sum.serialized", sum, {"corrupt", "check"});
  // Cut inside the compressed data.
  expectBad("cut.serialized", good.substr(0, 20), {"ends early"});
  // A triangle count the data does not hold, and an absurd one.
  Spec more;
  more.triangleCount = 5;
  expectBad("more.serialized", serialized({more}),
            {"mesh 0 ends early", "triangle indices", "5 triangles"});
  Spec huge;
  huge.vertexCount = uint64_t(1) << 60;
  expectBad("huge.serialized", serialized({huge}), {"claims", "more than the rest of the file"});
  huge.vertexCount.reset();
  huge.triangleCount = ~uint64_t(0);
  expectBad("huge2.serialized", serialized({huge}), {"claims", "more than the rest of the file"});
  Spec none;
  none.indices.clear();
  expectBad("none.serialized", serialized({none}), {"no triangles"});
}

TEST_F(Serialized, BadValues) {
  Spec bad;
  bad.indices = {0, 1, 7};
  expectBad("index.serialized", serialized({bad}), {"face index 7", "4 vertices"});
  Spec nan;
  nan.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  expectBad("nan.serialized", serialized({nan}), {"vertex 1 is not finite"});
  Spec big;
  big.dbl = true;
  big.firstX = 1e300;  // beyond float
  expectBad("big.serialized", serialized({big}), {"vertex 0 is not finite"});
  Spec uv;
  uv.uvs = {{0, 0}, {1, 0}, {1, std::numeric_limits<float>::infinity()}, {0, 1}};
  expectBad("uv.serialized", serialized({uv}), {"texture coordinate 2 is not finite"});
}

TEST_F(Serialized, ShapeIndexOutOfRange) {
  std::string one = serialized({Spec()});
  expectBad("one.serialized", one, {"shapeIndex 1 is out of range", "holds 1 mesh"}, 1);
  // Without a dictionary (a bare mesh): only shape 0.
  std::string bare = header(4) + deflate(rawBody(Spec()));
  EXPECT_EQ(loadSerialized(write("bare.serialized", bare), 0, {}).triangleCount(), 2u);
  expectBad("bare.serialized", bare, {"shapeIndex 1", "no mesh dictionary"}, 1);
  // A dictionary entry past the end of the file.
  Spec a;
  std::string two = serialized({a, a});
  two[two.size() - 4 - 1] = char(0x7F);  // the offset's top byte
  expectBad("past.serialized", two, {"mesh 1", "past the end"}, 1);
  expectBad("neg.serialized", one, {"negative"}, -1);
}

// --- the plugin ---

TEST_F(Serialized, LoadsAsAShape) {
  Spec a, b;
  b.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  b.indices = {0, 1, 2};
  write("meshes/two.serialized", serialized({a, b}));
  std::string path = scene(R"(
  <shape type="serialized">
    <string name="filename" value="meshes/two.serialized"/>
  </shape>
  <shape type="serialized">
    <string name="filename" value="meshes/two.serialized"/>
    <integer name="shapeIndex" value="1"/>
    <transform name="toWorld"><translate x="1"/></transform>
  </shape>
  <shape type="serialized">
    <string name="filename" value="meshes/two.serialized"/>
    <boolean name="faceNormals" value="true"/>
  </shape>)");
  auto s = loadScene(path, {});
  ASSERT_EQ(s->shapes.size(), 3u);
  const TriangleMesh& m0 = s->shapes[0].mesh;
  EXPECT_EQ(m0.triangleCount(), 2u);
  ASSERT_EQ(m0.normals.size(), 4u);  // none in the file: smooth ones
  EXPECT_NEAR(m0.normals[0].z, 1.0f, 1e-6);
  const TriangleMesh& m1 = s->shapes[1].mesh;
  ASSERT_EQ(m1.positions.size(), 3u);
  EXPECT_EQ(m1.positions[1].x, 3.0f);
  EXPECT_TRUE(s->shapes[2].mesh.normals.empty());

  // Mitsuba 3's names.
  std::string m3 = write("m3.xml", R"(<scene version="3.0.0">
  <shape type="serialized">
    <string name="filename" value="meshes/two.serialized"/>
    <integer name="shape_index" value="1"/>
    <boolean name="face_normals" value="true"/>
  </shape>
</scene>
)");
  auto s3 = loadScene(m3, {});
  ASSERT_EQ(s3->shapes.size(), 1u);
  EXPECT_EQ(s3->shapes[0].mesh.positions.size(), 3u);
  EXPECT_TRUE(s3->shapes[0].mesh.normals.empty());
}

TEST_F(Serialized, PluginErrorsAndMaxSmoothAngle) {
  Spec s;
  s.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}};
  write("n.serialized", serialized({s}));
  // maxSmoothAngle: one warning line; the file's normals are replaced by smooth ones.
  std::string body =
      "<shape type=\"serialized\">\n<string name=\"filename\" value=\"n.serialized\"/>\n"
      "<float name=\"maxSmoothAngle\" value=\"30\"/>\n</shape>";
  std::string warnings = warningsOf(body);
  size_t at = warnings.find("maxSmoothAngle");
  ASSERT_NE(at, std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("maxSmoothAngle", at + 1), std::string::npos) << warnings;
  EXPECT_NE(warnings.find(":5: <shape type=\"serialized\">: parameter 'maxSmoothAngle' is not "
                          "honoured"),
            std::string::npos)
      << warnings;
  expectBodyError(body, "maxSmoothAngle", {"maxSmoothAngle", "--strict"}, {.strict = true});
  auto sc = loadScene(scene(body), {});
  ASSERT_EQ(sc->shapes[0].mesh.normals.size(), 4u);
  EXPECT_NEAR(sc->shapes[0].mesh.normals[3].z, 1.0f, 1e-6);
  expectBodyError(
      "<shape type=\"serialized\">\n<string name=\"filename\" value=\"n.serialized\"/>\n"
      "<integer name=\"shapeIndex\" value=\"-1\"/>\n</shape>",
      "shapeIndex", {"shapeIndex", "-1"});
  expectBodyError(
      "<shape type=\"serialized\">\n<string name=\"filename\" value=\"n.serialized\"/>\n"
      "<integer name=\"shapeIndex\" value=\"3\"/>\n</shape>",
      "filename", {"n.serialized", "shapeIndex 3 is out of range", "holds 1 mesh"});
  expectBodyError(
      "<shape type=\"serialized\">\n<string name=\"filename\" value=\"missing.serialized\"/>\n"
      "</shape>",
      "filename", {"missing.serialized", "not found"});
  expectBodyError(
      "<shape type=\"serialized\">\n<string name=\"filename\" value=\"n.serialized\"/>\n"
      "<boolean name=\"faceNormals\" value=\"true\"/>\n"
      "<float name=\"maxSmoothAngle\" value=\"30\"/>\n</shape>",
      "maxSmoothAngle", {"faceNormals"});
}

}  // namespace
}  // namespace haze
