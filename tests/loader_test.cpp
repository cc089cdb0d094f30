// The Mitsuba XML loader: a scene using every element loads with the right values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "io/mesh_io.h"
#include "loader_fixture.h"
#include "scene/ior.h"

namespace haze {
namespace {

using namespace test;
namespace fs = std::filesystem;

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

}  // namespace
}  // namespace haze
