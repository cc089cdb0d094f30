// OBJ and PLY readers: round trips, and bad meshes reported at the right line.
#include "io/mesh_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "loader_fixture.h"

namespace haze {
namespace {

using namespace test;
namespace fs = std::filesystem;

// --- meshes ---

TEST_F(LoaderTest, PlyAsciiAndBinaryRoundTrip) {
  TriangleMesh a = loadPly(write("a.ply", kQuadPlyAscii), {});
  EXPECT_EQ(a.triangleCount(), 2u);
  EXPECT_EQ(a.positions.size(), 4u);
  EXPECT_EQ(a.normals.size(), 4u);
  ASSERT_EQ(a.uvs.size(), 4u);
  EXPECT_FLOAT_EQ(a.uvs[2].x, 1.0f);
  EXPECT_EQ(a.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  for (bool big : {false, true}) {
    TriangleMesh b = loadPly(write(big ? "be.ply" : "le.ply", binaryQuadPly(big)), {});
    EXPECT_EQ(b.triangleCount(), 2u);
    ASSERT_EQ(b.positions.size(), 4u);
    EXPECT_FLOAT_EQ(b.positions[2].x, 2.0f);
    EXPECT_FLOAT_EQ(b.positions[2].y, 2.0f);
    EXPECT_TRUE(b.normals.empty());
    EXPECT_EQ(b.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  }
}

TEST_F(LoaderTest, ObjMergesAndDedupes) {
  TriangleMesh m = loadObj(write("q.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"
                                 "g other\nf -4 -2 -1\n"),
                           {});
  EXPECT_EQ(m.triangleCount(), 3u);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_TRUE(m.normals.empty());
  computeSmoothNormals(m);
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_NEAR(m.normals[0].z, 1.0f, 1e-6);
}

TEST_F(LoaderTest, TruncatedBinaryPly) {
  std::string full = binaryQuadPly(false);
  std::string ply = write("cut.ply", full.substr(0, full.size() - 7));
  try {
    loadPly(ply, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    std::string msg = e.what();
    EXPECT_EQ(msg.rfind(ply + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("ends early"), std::string::npos) << msg;
  }
  // And through a scene: at the filename line, naming the mesh file.
  std::string path =
      scene("<shape type=\"ply\">\n<string name=\"filename\" value=\"cut.ply\"/>\n</shape>");
  expectError(path, lineOf("filename"), {"cut.ply", "ends early", "face"});
}

TEST_F(LoaderTest, PlyElementWithoutPropertiesIsSkippedWhateverItsCount) {
  // 2^64 - 1 items of nothing: there is nothing to read, so nothing to loop over (a
  // hang that fuzzing found).
  std::string ply = kQuadPlyAscii;
  ply.replace(ply.find("element vertex"), 0, "element nothing 18446744073709551615\n");
  TriangleMesh m = loadPly(write("empty-element.ply", ply), {});
  EXPECT_EQ(m.triangleCount(), 2u);
}

TEST_F(LoaderTest, PlyBadIndexAndAsciiLine) {
  std::string bad = kQuadPlyAscii;
  bad.replace(bad.find("4 0 1 2 3 7"), 11, "4 0 1 2 9 7");
  write("bad.ply", bad);
  std::string path =
      scene("<shape type=\"ply\"><string name=\"filename\" value=\"bad.ply\"/></shape>");
  expectError(path, lineOf("filename"),
              {fmt::format("bad.ply:{}:", lineIn(bad, "4 0 1 2 9")), "vertex 9"});
}

TEST_F(LoaderTest, PlyAsciiValueOutOfItsTypeIsAnError) {
  // The face's list length is a uchar: 300 does not fit, nor does 6e31 (converting that
  // to a count was undefined behaviour that fuzzing found).
  for (const char* len : {"300", "60001990900016047592109716275198"}) {
    std::string bad = kQuadPlyAscii;
    bad.replace(bad.find("4 0 1 2 3 7"), 1, len);
    write("range.ply", bad);
    std::string path =
        scene("<shape type=\"ply\"><string name=\"filename\" value=\"range.ply\"/></shape>");
    expectError(path, lineOf("filename"),
                {fmt::format("range.ply:{}:", lineIn(bad, std::string(len) + " 0 1 2 3")),
                 "out of the range of its integer type"});
  }
}

TEST_F(LoaderTest, ObjOutOfRangeIndex) {
  write("bad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1 2 7\n");
  std::string path =
      scene("<shape type=\"obj\">\n  <string name=\"filename\" value=\"bad.obj\"/>\n</shape>");
  expectError(path, lineOf("filename"), {"bad.obj:5:", "vertex 7", "has 3"});
}

TEST_F(LoaderTest, ObjNonFiniteVertex) {
  write("nan.obj", "v 0 0 0\nv 1 nan 0\nv 1 1 0\nf 1 2 3\n");
  std::string path =
      scene("<shape type=\"obj\"><string name=\"filename\" value=\"nan.obj\"/></shape>");
  expectError(path, lineOf("filename"), {"nan.obj:2:", "'nan'", "finite"});
}

TEST_F(LoaderTest, ObjLinesHazeDoesNotReadAreSkippedAndNulIsRefused) {
  // Skin weights, lines, points, material files, groups: none is a triangle, and their
  // numbers are never parsed (a huge "vw" joint id was undefined behaviour in
  // tinyobjloader; fuzzing found it).
  TriangleMesh m = loadObj(write("extra.obj",
                                 "vw 0 99999999999999999999999999999999999999 1\n"
                                 "mtllib nowhere.mtl\nusemtl x\nl 1 99999999999999999999\n"
                                 "p 99999999999999999999\no a\ns 1\n"
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                           {});
  EXPECT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(m.positions.size(), 3u);
  write("nul.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0 \0 7\nf 1 2 3\n", 36));
  std::string path =
      scene("<shape type=\"obj\"><string name=\"filename\" value=\"nul.obj\"/></shape>");
  expectError(path, lineOf("filename"), {"nul.obj:3:", "NUL byte"});
}

TEST_F(LoaderTest, MissingMeshFile) {
  std::string path = scene(
      "<shape type=\"obj\">\n\n  <string name=\"filename\" value=\"nowhere.obj\"/>\n</shape>");
  expectError(path, lineOf("nowhere"), {"nowhere.obj", "not found"});
}

}  // namespace
}  // namespace haze
