// The Mitsuba XML loader and the mesh readers: a scene using every element loads with
// the right values, and every kind of bad input is an InputError "FILE:LINE: ..." at
// the offending line, naming the offending thing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/mesh_io.h"
#include "io/scene_loader.h"
#include "scene/ior.h"

namespace haze {
namespace {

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
                   const std::string& errorFile = "") {
    try {
      loadScene(path, defines);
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
                       const std::vector<std::string>& needles) {
    std::string path = scene(body);
    expectError(path, lineOf(marker), needles);
  }

  fs::path dir_;
  std::string text_;
};

const char* kQuadObj = R"(# a quad and a triangle, two objects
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
const char* kQuadPlyAscii = R"(ply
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

std::string binaryQuadPly(bool bigEndian) {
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

float angleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(normalize(a), normalize(b)), -1.0f, 1.0f)) * 180.0f / kPi;
}

// --- a good scene ---

TEST_F(LoaderTest, GoodSceneHasEveryValue) {
  write("meshes/quad.obj", kQuadObj);
  write("meshes/quad.ply", kQuadPlyAscii);
  write("meshes/binquad.ply", binaryQuadPly(false));
  write("materials.xml", R"(<scene version="0.6.0">
  <bsdf type="dielectric" id="glass"><string name="intIOR" value="water"/></bsdf>
  <default name="albedo" value="0.5"/>
</scene>)");
  std::string path = scene(R"(
  <default name="spp" value="4"/>
  <default name="fov" value="45"/>
  <include filename="materials.xml"/>
  <integrator type="photonmapper">
    <integer name="photons" value="1000"/>
    <string name="estimate" value="beam"/>
  </integrator>
  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="0.1, 0.2, 0.3"/>
    <spectrum name="sigmaA" value="0.05"/>
    <phase type="hg"><float name="g" value="0.5"/></phase>
  </medium>
  <medium type="homogeneous" id="milk">
    <rgb name="sigmaT" value="2 4 6"/>
    <float name="albedo" value="$albedo"/>
    <float name="scale" value="2"/>
  </medium>
  <sensor type="perspective">
    <float name="fov" value="$fov"/>
    <string name="fovAxis" value="x"/>
    <float name="nearClip" value="0.5"/>
    <transform name="toWorld"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="ldrfilm">
      <integer name="width" value="64"/><integer name="height" value="48"/>
      <rfilter type="gaussian"><float name="stddev" value="0.25"/></rfilter>
    </film>
  </sensor>
  <bsdf type="twosided" id="white"><bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf></bsdf>
  <bsdf type="conductor" id="gold"><string name="material" value="Au"/></bsdf>
  <bsdf type="plastic" id="plastic"><srgb name="diffuseReflectance" value="#808080"/></bsdf>
  <shape type="obj" id="objquad">
    <string name="filename" value="meshes/quad.obj"/>
    <ref id="white"/>
  </shape>
  <shape type="ply" id="plyquad">
    <string name="filename" value="meshes/quad.ply"/>
    <boolean name="faceNormals" value="true"/>
    <ref id="gold"/>
  </shape>
  <shape type="ply" id="binquad"><string name="filename" value="meshes/binquad.ply"/></shape>
  <shape type="rectangle" id="lamp">
    <transform name="toWorld"><translate y="3"/></transform>
    <emitter type="area" id="lampLight"><rgb name="radiance" value="5, 4, 3"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube" id="box">
    <ref name="interior" id="milk"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="sphere" id="ball">
    <point name="center" x="1" y="0" z="0"/>
    <float name="radius" value="1"/>
    <transform name="toWorld"><translate x="1"/><scale value="2"/></transform>
    <ref id="glass"/>
  </shape>
  <shape type="disk" id="plate"><ref id="plastic"/></shape>
  <emitter type="point" id="bulb">
    <point name="position" value="0, 1, 0"/>
    <rgb name="intensity" value="10, 20, 30"/>
    <ref id="fog"/>
  </emitter>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="0, 2, 0" target="0, 0, 0" up="1, 0, 0"/></transform>
    <float name="cutoffAngle" value="30"/>
    <medium type="homogeneous"><float name="sigmaS" value="0"/><float name="sigmaA" value="0"/></medium>
  </emitter>
  <emitter type="directional">
    <vector name="direction" x="0" y="-1" z="0"/>
    <spectrum name="irradiance" value="2, 2, 2"/>
  </emitter>
  <emitter type="constant"><float name="radiance" value="0.25"/></emitter>
)");
  auto s = loadScene(path, {{"spp", "16"}});

  // sensor, film, sampler
  ASSERT_TRUE(s->camera);
  EXPECT_EQ(s->film.width, 64);
  EXPECT_EQ(s->film.height, 48);
  EXPECT_TRUE(s->film.ldr);
  EXPECT_EQ(s->film.filter.kind, FilmFilter::Kind::Gaussian);
  EXPECT_FLOAT_EQ(s->film.filter.stddev, 0.25f);
  EXPECT_FLOAT_EQ(s->film.filter.radius, 1.0f);
  EXPECT_EQ(s->sampleCount, 16);  // -D overrides <default>
  Ray centre = s->camera->generateRay({32, 24}), edge = s->camera->generateRay({0, 24});
  EXPECT_NEAR(angleDeg(centre.d, edge.d), 22.5f, 1e-3);  // half of fov = 45 along x
  EXPECT_NEAR(centre.d.z, -1.0f, 1e-6);
  EXPECT_NEAR(centre.o.z, 4.5f, 1e-5);  // nearClip 0.5 along the view
  ASSERT_NE(s->camera->medium, nullptr);
  EXPECT_EQ(s->camera->medium->id, "fog");

  // integrator
  EXPECT_EQ(s->integrator.pluginType(), "photonmapper");
  EXPECT_EQ(s->integrator.getInt("photons", 0), 1000);
  EXPECT_EQ(s->integrator.getString("estimate", ""), "beam");

  // media
  ASSERT_EQ(s->media.size(), 3u);
  const Medium& fog = *s->media[0];
  EXPECT_EQ(fog.id, "fog");
  EXPECT_FLOAT_EQ(fog.sigmaS({}).g, 0.2f);
  EXPECT_FLOAT_EQ(fog.sigmaT({}).b, 0.35f);
  auto* hg = dynamic_cast<const HenyeyGreenstein*>(&fog.phase());
  ASSERT_NE(hg, nullptr);
  EXPECT_FLOAT_EQ(hg->g(), 0.5f);
  const Medium& milk = *s->media[1];
  EXPECT_FLOAT_EQ(milk.sigmaT({}).r, 4.0f);  // 2 x scale 2
  EXPECT_FLOAT_EQ(milk.sigmaT({}).b, 12.0f);
  EXPECT_FLOAT_EQ(milk.sigmaS({}).g, 4.0f);  // albedo 0.5 from the included <default>
  EXPECT_NE(dynamic_cast<const IsotropicPhase*>(&milk.phase()), nullptr);

  // shapes
  ASSERT_EQ(s->shapes.size(), 7u);
  const Shape& objq = s->shapes[0];
  EXPECT_EQ(objq.id, "objquad");
  EXPECT_EQ(objq.mesh.triangleCount(), 3u);
  EXPECT_EQ(objq.mesh.positions.size(), 7u);
  EXPECT_EQ(objq.mesh.normals.size(), 7u);  // second object lacks vn: smooth normals for all
  EXPECT_TRUE(objq.mesh.uvs.empty());       // second object lacks vt
  ASSERT_NE(objq.bsdf, nullptr);
  EXPECT_NE(objq.bsdf->describe().find("twosided"), std::string::npos);
  const Shape& plyq = s->shapes[1];
  EXPECT_EQ(plyq.mesh.triangleCount(), 2u);
  EXPECT_TRUE(plyq.mesh.normals.empty());  // faceNormals
  EXPECT_EQ(plyq.mesh.uvs.size(), 4u);
  EXPECT_EQ(s->shapes[2].mesh.triangleCount(), 2u);
  EXPECT_FLOAT_EQ(s->shapes[2].area(), 4.0f);
  EXPECT_NE(s->shapes[2].bsdf, nullptr);  // default diffuse
  const Shape& lamp = s->shapes[3];
  ASSERT_NE(lamp.areaLight, nullptr);
  EXPECT_EQ(lamp.areaLight->id, "lampLight");
  EXPECT_EQ(lamp.areaLight->medium, s->media[0].get());
  // An emitter's default BSDF is black diffuse, even on a medium boundary (as Mitsuba).
  ASSERT_NE(lamp.bsdf, nullptr);
  EXPECT_NE(lamp.bsdf->describe().find("(0, 0, 0)"), std::string::npos) << lamp.bsdf->describe();
  EXPECT_FLOAT_EQ(lamp.mesh.positions[0].y, 2.0f);  // (-1, -1, 0) moved up by 3
  const Shape& box = s->shapes[4];
  EXPECT_EQ(box.bsdf, nullptr);  // null boundary
  EXPECT_EQ(box.interior, s->media[1].get());
  EXPECT_EQ(box.exterior, s->media[0].get());
  const Shape& ball = s->shapes[5];
  EXPECT_EQ(ball.kind, Shape::Kind::Sphere);
  EXPECT_NEAR(ball.center.x, 4.0f, 1e-5);  // translate then scale: (1,0,0) -> (4,0,0)
  EXPECT_FLOAT_EQ(ball.radius, 2.0f);
  auto* glass = dynamic_cast<const DielectricBSDF*>(ball.bsdf);
  ASSERT_NE(glass, nullptr);
  EXPECT_EQ(glass->id, "glass");
  EXPECT_FLOAT_EQ(glass->eta(), 1.3330f / 1.00028f);

  // emitters: scene order, area light where its shape was
  ASSERT_EQ(s->lights.size(), 5u);
  EXPECT_EQ(s->lights[0].get(), lamp.areaLight);
  const Light& bulb = *s->lights[1];
  EXPECT_EQ(bulb.id, "bulb");
  EXPECT_EQ(bulb.medium, s->media[0].get());
  LightSample ls = bulb.sampleLi({0, 3, 0}, {0.5f, 0.5f}, 0.5f);
  EXPECT_NEAR(ls.Li.g, 20.0f / 4.0f, 1e-4);  // I / d^2 at distance 2
  EXPECT_NEAR(ls.wi.y, -1.0f, 1e-6);
  auto* spot = dynamic_cast<const SpotLight*>(s->lights[2].get());
  ASSERT_NE(spot, nullptr);
  EXPECT_NEAR(spot->cosCutoff(), std::cos(30.0f * kPi / 180.0f), 1e-6);
  // beamWidth defaults to 3/4 of the cutoff: 22.5 degrees.
  EXPECT_EQ(spot->falloff(std::cos(22.4f * kPi / 180.0f)), 1.0f);
  EXPECT_LT(spot->falloff(std::cos(22.6f * kPi / 180.0f)), 1.0f);
  EXPECT_EQ(s->lights[2]->medium, s->media[2].get());
  LightSample ds = s->lights[3]->sampleLi({0, 0, 0}, {0.5f, 0.5f}, 0.5f);
  EXPECT_NEAR(ds.wi.y, 1.0f, 1e-6);
  EXPECT_FLOAT_EQ(ds.Li.r, 2.0f);
  EXPECT_EQ(s->environment, s->lights[4].get());
  EXPECT_FLOAT_EQ(s->environment->Le({}, {0, 0, 1}).g, 0.25f);
}

TEST_F(LoaderTest, TransformOrderAndDefaults) {
  std::string path = scene(R"(
  <emitter type="point">
    <transform name="toWorld"><translate x="1"/><scale value="2"/></transform>
  </emitter>
  <emitter type="point">
    <transform name="toWorld"><rotate z="1" angle="90"/><translate value="0, 0, 3"/></transform>
  </emitter>
  <shape type="sphere"/>)");
  auto s = loadScene(path);
  ASSERT_EQ(s->lights.size(), 2u);
  auto position = [&](int i) {
    LightSample ls = s->lights[i]->sampleLi({0, 0, 0}, {0.5f, 0.5f}, 0.5f);
    return ls.wi * ls.dist;
  };
  // translate then scale: the origin goes to (1,0,0) then (2,0,0).
  EXPECT_NEAR(position(0).x, 2.0f, 1e-6);
  EXPECT_NEAR(position(1).z, 3.0f, 1e-6);
  EXPECT_NEAR(position(1).x, 0.0f, 1e-6);
  // No sensor: Mitsuba's default camera and film, default integrator and sampler.
  ASSERT_TRUE(s->camera);
  EXPECT_EQ(s->film.width, 768);
  EXPECT_EQ(s->film.height, 576);
  EXPECT_EQ(s->film.filter.kind, FilmFilter::Kind::Gaussian);
  EXPECT_EQ(s->sampleCount, 4);
  EXPECT_EQ(s->integrator.pluginType(), "volpath");
  EXPECT_EQ(s->shapes[0].radius, 1.0f);
  EXPECT_NE(s->shapes[0].bsdf, nullptr);
}

TEST_F(LoaderTest, FocalLengthAndFovAxis) {
  std::string path = scene(R"(
  <sensor type="perspective">
    <string name="focalLength" value="35mm"/>
    <film type="hdrfilm"><integer name="width" value="300"/><integer name="height" value="200"/></film>
  </sensor>)");
  auto s = loadScene(path);
  // 35 mm on 36 x 24 mm film, 3:2 frame: the horizontal fov is 2 atan(18 / 35).
  Ray c = s->camera->generateRay({150, 100}), e = s->camera->generateRay({0, 100});
  EXPECT_NEAR(angleDeg(c.d, e.d), std::atan(18.0f / 35.0f) * 180.0f / kPi, 1e-3);

  path = scene(R"(
  <sensor type="perspective">
    <float name="fov" value="40"/><string name="fovAxis" value="y"/>
    <film type="hdrfilm"><integer name="width" value="300"/><integer name="height" value="200"/></film>
  </sensor>)");
  s = loadScene(path);
  c = s->camera->generateRay({150, 100});
  e = s->camera->generateRay({150, 0});
  EXPECT_NEAR(angleDeg(c.d, e.d), 20.0f, 1e-3);
}

TEST_F(LoaderTest, OrthographicSensorAndSamplerWarnings) {
  std::string path = scene(R"(
  <sensor type="orthographic">
    <transform name="toWorld"><scale x="2" y="2"/><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="ldsampler"><integer name="sampleCount" value="8"/><integer name="dimension" value="4"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="20"/><integer name="height" value="20"/>
      <string name="pixelFormat" value="rgb"/>
      <rfilter type="mitchell"><float name="B" value="0.3"/></rfilter>
    </film>
  </sensor>)");
  auto s = loadScene(path);
  EXPECT_EQ(s->camera->kind(), Camera::Kind::Orthographic);
  EXPECT_EQ(s->sampleCount, 8);
  EXPECT_EQ(s->film.filter.kind, FilmFilter::Kind::Gaussian);
}

TEST_F(LoaderTest, ConductorsAndNamedIORs) {
  std::string path = scene(R"(
  <bsdf type="conductor" id="mirror"><string name="material" value="none"/></bsdf>
  <bsdf type="conductor" id="custom"><rgb name="eta" value="0.2, 0.9, 1.1"/><spectrum name="k" value="3"/></bsdf>
  <bsdf type="thindielectric" id="thin"><float name="intIOR" value="1.5"/><string name="extIOR" value="1.2"/></bsdf>
  <bsdf type="null" id="nothing"/>
  <shape type="rectangle"><ref id="nothing"/></shape>)");
  auto s = loadScene(path);
  EXPECT_EQ(s->bsdfs.size(), 3u);
  EXPECT_EQ(s->shapes[0].bsdf, nullptr);  // an invisible shape
  EXPECT_EQ(*lookupNamedIOR("BK7"), 1.5046f);
  EXPECT_EQ(*lookupNamedIOR("carbon dioxide"), 1.00045f);
  EXPECT_FALSE(lookupNamedIOR("unobtainium"));
}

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

TEST_F(LoaderTest, PlyBadIndexAndAsciiLine) {
  std::string bad = kQuadPlyAscii;
  bad.replace(bad.find("4 0 1 2 3 7"), 11, "4 0 1 2 9 7");
  write("bad.ply", bad);
  std::string path =
      scene("<shape type=\"ply\"><string name=\"filename\" value=\"bad.ply\"/></shape>");
  expectError(path, lineOf("filename"),
              {fmt::format("bad.ply:{}:", lineIn(bad, "4 0 1 2 9")), "vertex 9"});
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

TEST_F(LoaderTest, MissingMeshFile) {
  std::string path = scene(
      "<shape type=\"obj\">\n\n  <string name=\"filename\" value=\"nowhere.obj\"/>\n</shape>");
  expectError(path, lineOf("nowhere"), {"nowhere.obj", "not found"});
}

// --- structure: XML, elements, ids, substitution, includes ---

TEST_F(LoaderTest, MalformedXml) {
  std::string path =
      write("bad.xml", "<scene version=\"0.6.0\">\n  <shape type=\"obj\">\n</scene>\n");
  expectError(path, 3, {"malformed XML"});
}

TEST_F(LoaderTest, UnknownElement) {
  expectBodyError("  <shap type=\"cube\"/>", "<shap", {"unknown element <shap>", "'shape'"});
  expectBodyError("<shape type=\"cube\">\n  <flot name=\"x\" value=\"1\"/>\n</shape>", "<flot",
                  {"<flot>", "'float'"});
  expectBodyError(
      "<shape type=\"cube\"><transform name=\"toWorld\">\n<rotat angle=\"3\"/></transform></shape>",
      "<rotat", {"<rotat>", "'rotate'"});
}

TEST_F(LoaderTest, UnknownAndUnsupportedPluginTypes) {
  expectBodyError("<bsdf type=\"difuse\"/>", "difuse", {"unknown bsdf type 'difuse'", "'diffuse'"});
  expectBodyError("<bsdf type=\"roughconductor\"/>", "rough",
                  {"unsupported bsdf type 'roughconductor'", "conductor"});
  expectBodyError("<shape type=\"serialized\"/>", "serialized", {"unsupported shape type"});
  expectBodyError("<sensor type=\"thinlens\"/>", "thinlens", {"unsupported sensor type"});
  expectBodyError("<emitter type=\"envmap\"/>", "envmap", {"unsupported emitter type"});
  expectBodyError("<medium type=\"heterogeneous\"/>", "hetero",
                  {"heterogeneous media are not supported yet"});
  expectBodyError("<medium type=\"homogeneous\">\n<phase type=\"rayleigh\"/></medium>", "rayleigh",
                  {"unsupported phase type"});
  expectBodyError("<bsdf type=\"diffuse\">\n<texture type=\"bitmap\" name=\"reflectance\"/></bsdf>",
                  "<texture", {"textures are not supported yet"});
}

TEST_F(LoaderTest, UnknownParameterWithSuggestion) {
  expectBodyError("<shape type=\"sphere\">\n  <float name=\"radus\" value=\"2\"/>\n</shape>",
                  "radus", {"unknown parameter 'radus'", "'radius'"});
  expectBodyError("<emitter type=\"spot\">\n<float name=\"cutoffangle\" value=\"2\"/></emitter>",
                  "cutoffangle", {"'cutoffangle'", "'cutoffAngle'"});
}

TEST_F(LoaderTest, WrongValueType) {
  expectBodyError("<sensor type=\"perspective\">\n  <string name=\"fov\" value=\"45\"/>\n</sensor>",
                  "name=\"fov\"", {"'fov'", "must be a float"});
  expectBodyError("<shape type=\"cube\">\n<integer name=\"flipNormals\" value=\"1\"/></shape>",
                  "flipNormals", {"'flipNormals'", "boolean"});
  expectBodyError("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"4five\"/></sensor>",
                  "4five", {"'4five' is not a number"});
  expectBodyError(
      "<sampler type=\"independent\">\n<integer name=\"sampleCount\" value=\"4.5\"/></sampler>",
      "4.5", {"not an integer"});
  expectBodyError("<shape type=\"cube\">\n<boolean name=\"flipNormals\" value=\"yes\"/></shape>",
                  "yes", {"not a boolean"});
}

TEST_F(LoaderTest, MissingRequiredValue) {
  expectBodyError("<shape type=\"rectangle\">\n  <emitter type=\"area\"/>\n</shape>", "<emitter",
                  {"'radiance'", "is required"});
  expectBodyError("<shape type=\"cube\">\n<float name=\"x\"/></shape>", "<float",
                  {"<float> needs a 'value' attribute"});
  expectBodyError("<shape type=\"obj\"/>", "<shape", {"'filename'", "is required"});
  expectBodyError(
      "<medium type=\"homogeneous\" id=\"m\">\n<rgb name=\"sigmaS\" value=\"1\"/></medium>",
      "<medium", {"needs sigmaS and sigmaA, or sigmaT and albedo"});
  expectBodyError(
      "<shape type=\"cube\"><transform name=\"toWorld\">\n<rotate x=\"1\"/></transform></shape>",
      "<rotate", {"'angle'"});
}

TEST_F(LoaderTest, NonFiniteAndNegativeValues) {
  expectBodyError(
      "<medium type=\"homogeneous\">\n<rgb name=\"sigmaS\" value=\"nan, 1, 1\"/>\n"
      "<rgb name=\"sigmaA\" value=\"1\"/></medium>",
      "nan", {"'nan' is not a finite number"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/>\n"
      "<float name=\"sigmaA\" value=\"inf\"/></medium>",
      "inf", {"'inf'", "finite"});
  expectBodyError("<emitter type=\"point\">\n<float name=\"intensity\" value=\"1e400\"/></emitter>",
                  "1e400", {"'1e400'", "finite"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/>\n"
      "<rgb name=\"sigmaA\" value=\"1, -1, 1\"/></medium>",
      "-1", {"'sigmaA'", "must not be negative"});
  expectBodyError(
      "<shape type=\"cube\"><emitter type=\"area\">\n"
      "<rgb name=\"radiance\" value=\"-3\"/></emitter></shape>",
      "-3", {"'radiance'", "must not be negative"});
  expectBodyError("<emitter type=\"spot\">\n<spectrum name=\"intensity\" value=\"-2\"/></emitter>",
                  "-2", {"'intensity'", "negative"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaT\" value=\"1\"/>\n"
      "<float name=\"albedo\" value=\"1.5\"/></medium>",
      "1.5", {"'albedo'", "[0, 1]"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/>\n"
      "<float name=\"albedo\" value=\"0.5\"/></medium>",
      "albedo", {"'albedo'", "cannot be mixed"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/><float name=\"sigmaA\" "
      "value=\"1\"/>\n"
      "<float name=\"scale\" value=\"-1\"/></medium>",
      "scale", {"'scale'"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<string name=\"material\" value=\"Ketchup\"/></medium>",
      "Ketchup", {"named medium materials are not supported"});
  expectBodyError(
      "<medium type=\"homogeneous\"><float name=\"sigmaT\" value=\"1\"/><float name=\"albedo\" "
      "value=\"1\"/>\n"
      "<phase type=\"hg\"><float name=\"g\" value=\"1\"/></phase></medium>",
      "name=\"g\"", {"'g'", "(-1, 1)"});
  expectBodyError(
      "<bsdf type=\"diffuse\">\n<rgb name=\"reflectance\" value=\"0.5, 1.2, 0.5\"/></bsdf>", "1.2",
      {"'reflectance'", "[0, 1]"});
  expectBodyError("<spectrum name=\"x\" value=\"1\"/>", "spectrum", {"at scene level"});
  expectBodyError(
      "<bsdf type=\"diffuse\">\n<spectrum name=\"reflectance\" value=\"400:0.1, 700:0.2\"/></bsdf>",
      "400:", {"wavelength:value spectra are not supported"});
}

TEST_F(LoaderTest, IorMustBePositive) {
  expectBodyError("<bsdf type=\"dielectric\">\n<float name=\"intIOR\" value=\"0\"/></bsdf>",
                  "intIOR", {"'intIOR'", "must be positive"});
  expectBodyError("<bsdf type=\"plastic\">\n<string name=\"extIOR\" value=\"-1.3\"/></bsdf>",
                  "extIOR", {"'extIOR'", "must be positive"});
  expectBodyError("<bsdf type=\"dielectric\">\n<string name=\"intIOR\" value=\"diamont\"/></bsdf>",
                  "diamont", {"'intIOR'", "'diamond'"});
  expectBodyError("<bsdf type=\"conductor\">\n<string name=\"material\" value=\"Cuu\"/></bsdf>",
                  "Cuu", {"'material'", "'Cu'"});
}

TEST_F(LoaderTest, FieldOfViewRange) {
  for (const char* fov : {"0", "180", "-10", "200"})
    expectBodyError(fmt::format("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"{}\"/>"
                                "</sensor>",
                                fov),
                    "name=\"fov\"", {"'fov'", "(0, 180)"});
  expectBodyError(
      "<sensor type=\"perspective\">\n<float name=\"fov\" value=\"30\"/>\n"
      "<string name=\"fovAxis\" value=\"z\"/></sensor>",
      "fovAxis", {"'fovAxis'", "diagonal"});
  expectBodyError("<sensor type=\"perspective\">\n<float name=\"nearClip\" value=\"0\"/></sensor>",
                  "nearClip", {"'nearClip'"});
  expectBodyError(
      "<sensor type=\"perspective\">\n<float name=\"farClip\" value=\"0.001\"/></sensor>",
      "farClip", {"'farClip'", "nearClip"});
  expectBodyError(
      "<sensor type=\"perspective\"><transform name=\"toWorld\">\n<scale "
      "value=\"2\"/></transform></sensor>",
      "<transform", {"'toWorld'", "scale"});
}

TEST_F(LoaderTest, FilmSize) {
  expectBodyError(
      "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
      "<integer name=\"width\" value=\"0\"/></film></sensor>",
      "width", {"'width'", "absurd film size"});
  expectBodyError(
      "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
      "<integer name=\"height\" value=\"100000\"/></film></sensor>",
      "height", {"'height'", "absurd film size"});
  expectBodyError(
      "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
      "<integer name=\"width\" value=\"16384\"/>\n<integer name=\"height\" value=\"16384\"/>"
      "</film></sensor>",
      "name=\"height\"", {"absurd film size"});
}

TEST_F(LoaderTest, References) {
  expectBodyError(
      "<shape type=\"cube\">\n  <ref id=\"whte\"/>\n</shape>\n<bsdf type=\"diffuse\" "
      "id=\"white\"/>",
      "whte", {"unknown id 'whte'"});
  expectBodyError(
      "<bsdf type=\"diffuse\" id=\"white\"/>\n<shape type=\"cube\">\n  <ref "
      "id=\"wite\"/>\n</shape>",
      "wite", {"unknown id 'wite'", "'white'"});
  std::string path = scene(
      "<bsdf type=\"diffuse\" id=\"a\"/>\n<medium type=\"homogeneous\" id=\"a\">\n"
      "<float name=\"sigmaS\" value=\"1\"/><float name=\"sigmaA\" value=\"1\"/></medium>");
  expectError(path, lineOf("<medium"),
              {"duplicate id 'a'", fmt::format("{}:{}", path, lineOf("<bsdf"))});
  expectBodyError(
      "<bsdf type=\"diffuse\" id=\"white\"/>\n<sensor type=\"perspective\">\n  <ref "
      "id=\"white\"/>\n</sensor>",
      "<ref", {"cannot contain", "white"});
  expectBodyError(
      "<medium type=\"homogeneous\" id=\"m\"><float name=\"sigmaS\" value=\"1\"/>"
      "<float name=\"sigmaA\" value=\"1\"/></medium>\n<shape type=\"cube\">\n<ref "
      "id=\"m\"/></shape>",
      "<ref", {"name=\"interior\""});
}

TEST_F(LoaderTest, DegenerateLookAt) {
  expectBodyError(
      "<sensor type=\"perspective\"><transform name=\"toWorld\">\n"
      "<lookat origin=\"1, 2, 3\" target=\"1, 2, 3\" up=\"0, 1, 0\"/></transform></sensor>",
      "<lookat", {"origin and target are the same point"});
  expectBodyError(
      "<sensor type=\"perspective\"><transform name=\"toWorld\">\n"
      "<lookat origin=\"0, 0, 0\" target=\"0, 5, 0\" up=\"0, 1, 0\"/></transform></sensor>",
      "<lookat", {"up", "parallel to the view direction"});
  expectBodyError(
      "<shape type=\"cube\"><transform name=\"toWorld\">\n<scale x=\"0\"/></transform></shape>",
      "<transform", {"singular"});
  expectBodyError(
      "<shape type=\"sphere\"><transform name=\"toWorld\">\n<scale x=\"2\"/></transform></shape>",
      "<transform", {"'toWorld'", "similarity"});
}

TEST_F(LoaderTest, Substitution) {
  std::string path =
      scene("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"$fov\"/></sensor>");
  expectError(path, lineOf("$fov"), {"undefined parameter $fov", "-D fov="});
  auto s = loadScene(path, {{"fov", "30"}});
  EXPECT_TRUE(s->camera);
  expectError(path, lineOf("$fov"), {"'abc' is not a number"}, {{"fov", "abc"}});
}

TEST_F(LoaderTest, IncludeLoop) {
  std::string a =
      write("a.xml", "<scene version=\"0.6.0\">\n  <include filename=\"sub/b.xml\"/>\n</scene>\n");
  std::string b = write(
      "sub/b.xml", "<scene version=\"0.6.0\">\n\n  <include filename=\"../a.xml\"/>\n</scene>\n");
  // Loading a: b's line 3 includes a again.
  expectError(a, 3, {"include loop", "a.xml"}, {}, b);
  // A file including itself.
  std::string self =
      write("self.xml", "<scene version=\"0.6.0\">\n<include filename=\"self.xml\"/>\n</scene>\n");
  expectError(self, 2, {"include loop", "self.xml"});
}

TEST_F(LoaderTest, IncludeMissingAndMalformed) {
  std::string path = scene("<include filename=\"missing.xml\"/>");
  expectError(path, lineOf("<include"), {"'missing.xml' not found"});
  std::string inc =
      write("inc.xml", "<scene version=\"0.6.0\">\n<bsdf type=\"diffuse\">\n</scene>");
  path = scene("<include filename=\"inc.xml\"/>");
  expectError(path, 3, {"malformed XML"}, {}, inc);
}

TEST_F(LoaderTest, StructuralErrors) {
  expectBodyError("<integrator type=\"volpath\">\n<integrator type=\"path\"/></integrator>",
                  "\"path\"", {"nested integrators are not supported"});
  expectBodyError("<emitter type=\"area\">\n<rgb name=\"radiance\" value=\"1\"/></emitter>",
                  "<emitter", {"area emitters must be nested in a shape"});
  expectBodyError("<shape type=\"cube\">\n<emitter type=\"point\"/></shape>", "<emitter",
                  {"only area emitters"});
  expectBodyError("<emitter type=\"constant\"/>\n<emitter type=\"constant\" id=\"two\"/>", "two",
                  {"only one environment"});
  expectBodyError("<sensor type=\"perspective\"/>\n<sensor type=\"perspective\" id=\"two\"/>",
                  "two", {"more than one <sensor>"});
  expectBodyError(
      "<shape type=\"cube\">\n<bsdf type=\"null\"/>\n<emitter type=\"area\">"
      "<rgb name=\"radiance\" value=\"1\"/></emitter></shape>",
      "null", {"cannot have a null bsdf"});
  expectBodyError("<bsdf type=\"twosided\"/>", "twosided", {"exactly one bsdf"});
  expectBodyError(
      "<shape type=\"cube\">\n<bsdf type=\"diffuse\"/>\n<bsdf type=\"diffuse\" "
      "id=\"two\"/></shape>",
      "two", {"more than one <bsdf>"});
  expectBodyError("<shape type=\"cube\" nam=\"x\"/>", "<shape",
                  {"unknown attribute 'nam'", "'name'"});
  expectBodyError("<emitter type=\"point\">\n<point name=\"position\" value=\"1, 2\"/></emitter>",
                  "position", {"three numbers"});
  std::string path = write("v2.xml", "<scene version=\"2.1.0\">\n</scene>\n");
  expectError(path, 1, {"Mitsuba 2.1.0"});
  path = write("root.xml", "<shape type=\"cube\"/>\n");
  expectError(path, 1, {"expected <scene>"});
}

TEST_F(LoaderTest, ShippedTestScenes) {
  std::string dir = std::string(HAZE_SOURCE_DIR) + "/tests/data/";
  auto s = loadScene(dir + "fog_spot.xml");
  ASSERT_TRUE(s->camera);
  EXPECT_NE(s->camera->medium, nullptr);
  EXPECT_EQ(s->lights.size(), 2u);
  EXPECT_NE(s->lights[0]->medium, nullptr);
  s = loadScene(dir + "meshes.xml", {{"mesh", "quad.ply"}});
  EXPECT_EQ(s->shapes.size(), 2u);
  EXPECT_EQ(s->shapes[0].mesh.triangleCount(), 2u);
}

}  // namespace
}  // namespace haze
