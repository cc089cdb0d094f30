// Shared fixture of the loader tests: scenes written to a per-test temporary
// directory, and the check that loading fails with "FILE:LINE: ...".
#pragma once
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "io/scene_loader.h"

namespace haze::test {

namespace fs = std::filesystem;

class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           fmt::format("haze_loader_{}_{}_{}", getpid(), info->test_suite_name(), info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // A scene file whose <scene> element holds `body`.
  std::string scene(const std::string& body, const std::string& name = "scene.xml") {
    text_ = "<?xml version=\"1.0\"?>\n<scene version=\"0.6.0\">\n" + body + "\n</scene>\n";
    return write(name, text_);
  }
  // A scene of one heterogeneous medium whose density is a volume of `type` read from
  // `file` (the bad-volume-file tests).
  std::string densityFileScene(const std::string& type, const std::string& file) {
    return scene("<medium type=\"heterogeneous\" id=\"m\">\n<volume type=\"" + type +
                 "\" name=\"density\">\n  <string name=\"filename\" value=\"" + file +
                 "\"/>\n</volume></medium>");
  }
  // 1-based line of the first occurrence of `needle` in the last scene() text.
  int lineOf(const std::string& needle) const { return lineIn(text_, needle); }
  static int lineIn(const std::string& text, const std::string& needle) {
    size_t pos = text.find(needle);
    EXPECT_NE(pos, std::string::npos) << needle;
    return 1 + int(std::count(text.begin(), text.begin() + long(pos), '\n'));
  }

  // loadScene must fail with "path:line: ..." mentioning every needle.
  // loadScene(path) must fail with "errorFile:line: ..." (errorFile: path unless given).
  void expectError(const std::string& path, int line, const std::vector<std::string>& needles,
                   const std::map<std::string, std::string>& defines = {},
                   const std::string& errorFile = "", const LoadOptions& options = {}) {
    try {
      loadScene(path, defines, options);
      ADD_FAILURE() << "no error; expected one at " << path << ":" << line;
    } catch (const InputError& e) {
      std::string msg = e.what();
      std::string prefix = fmt::format("{}:{}: ", errorFile.empty() ? path : errorFile, line);
      EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "message: " << msg << "\nexpected prefix: " << prefix;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      for (const auto& n : needles)
        EXPECT_NE(msg.find(n), std::string::npos) << msg << "\nlacks: " << n;
    }
  }
  // The same for a one-element body: the error is at the line of `marker`.
  void expectBodyError(const std::string& body, const std::string& marker,
                       const std::vector<std::string>& needles, const LoadOptions& options = {}) {
    std::string path = scene(body);
    expectError(path, lineOf(marker), needles, {}, "", options);
  }
  // Loads `body` (which must load) and returns what it wrote on stderr: the warnings.
  std::string warningsOf(const std::string& body,
                         const std::map<std::string, std::string>& defines = {}) {
    return warningsOfFile(scene(body), defines);
  }
  std::string warningsOfFile(const std::string& path,
                             const std::map<std::string, std::string>& defines = {}) {
    ::testing::internal::CaptureStderr();
    try {
      loadScene(path, defines);
    } catch (const InputError& e) {
      ::testing::internal::GetCapturedStderr();
      ADD_FAILURE() << "unexpected error: " << e.what();
      return "";
    }
    return ::testing::internal::GetCapturedStderr();
  }

  fs::path dir_;
  std::string text_;
};

// Small meshes shared by the loader and mesh tests.
// A white furnace: the medium with id "m" (given as XML) inside a unit sphere under a
// constant environment of radiance 1, seen whole by a res x res pinhole camera.
inline std::string furnaceXml(const std::string& medium, int res) {
  return medium + fmt::format(R"(
<shape type="sphere"><float name="radius" value="1"/><ref name="interior" id="m"/></shape>
<emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
<sensor type="perspective"><float name="fov" value="24"/>
  <transform name="toWorld"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
  <film type="hdrfilm"><integer name="width" value="{0}"/><integer name="height" value="{0}"/>
  <rfilter type="box"/></film></sensor>)",
                              res);
}

inline const char* kQuadObj = R"(# a quad and a triangle, two objects
o first
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1 4/4/1
o second
v 0 0 1
v 1 0 1
v 0 1 1
f 5 6 7
)";

// One quad in PLY, with normals and uvs, ascii.
inline const char* kQuadPlyAscii = R"(ply
format ascii 1.0
comment a unit quad
element vertex 4
property float x
property float y
property float z
property float nx
property float ny
property float nz
property float u
property float v
element face 1
property list uchar int vertex_indices
property uchar flags
end_header
0 0 0 0 0 1 0 0
1 0 0 0 0 1 1 0
1 1 0 0 0 1 1 1
0 1 0 0 0 1 0 1
4 0 1 2 3 7
)";

inline std::string binaryQuadPly(bool bigEndian) {
  std::string h = fmt::format(
      "ply\nformat {} 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty double quality\nelement face 2\nproperty list uchar uint "
      "vertex_index\nend_header\n",
      bigEndian ? "binary_big_endian" : "binary_little_endian");
  auto put = [&](const void* p, size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if (bigEndian) std::reverse(b.begin(), b.end());
    h += b;
  };
  const float v[4][3] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  for (const auto& p : v) {
    for (float c : p) put(&c, 4);
    double q = 0.5;
    put(&q, 8);
  }
  const uint32_t faces[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& f : faces) {
    h += char(3);
    for (uint32_t i : f) put(&i, 4);
  }
  return h;
}

}  // namespace haze::test
