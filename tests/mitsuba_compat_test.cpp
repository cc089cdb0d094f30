// Scenes as people write them for Mitsuba: the loader reads what Mitsuba 0.6 reads, as
// leniently as it does where the image does not change (each rule with a small scene
// written for it).
#include <gtest/gtest.h>

#include <algorithm>

#include "integrators/integrator.h"
#include "io/vol_io.h"
#include "loader_fixture.h"

namespace haze {
namespace {

using test::LoaderTest;

const char* kCamera = R"(<sensor type="perspective">
  <float name="fov" value="$fov"/>
  <transform name="toWorld"><TAG origin="1, 2, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
  <sampler type="independent"><integer name="sampleCount" value="$spp0"/></sampler>
  <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
</sensor>)";

std::string withTag(const std::string& tag) {
  std::string s = kCamera;
  s.replace(s.find("TAG"), 3, tag);
  return s;
}

// Mitsuba 0.6's scene handler registers <lookat> and <lookAt> for the same element.
TEST_F(LoaderTest, LookAtInBothSpellings) {
  auto a = loadScene(scene(withTag("lookat")), {{"fov", "40"}, {"spp", "3"}});
  auto b = loadScene(scene(withTag("lookAt")), {{"fov", "40"}, {"spp", "3"}});
  Ray ra = a->camera->generateRay({2.5f, 3.5f}), rb = b->camera->generateRay({2.5f, 3.5f});
  EXPECT_EQ(ra.o, rb.o);
  EXPECT_EQ(ra.d, rb.d);
  EXPECT_NEAR(ra.o.y, 2.0f, 0.02f);  // the origin, moved to the near clip plane
  // A zero up is any perpendicular direction, as in Mitsuba (not an error).
  std::string zero = withTag("lookat");
  zero.replace(zero.find("up=\"0, 1, 0\""), 12, "up=\"0, 0, 0\"");
  auto c = loadScene(scene(zero), {{"fov", "40"}, {"spp", "3"}});
  EXPECT_NEAR(c->camera->generateRay({4.0f, 4.0f}).o.y, 2.0f, 0.02f);
}

// $name as Mitsuba substitutes it: each defined key, longest first, replaced wherever
// "$key" occurs as a plain substring ("$spp0" with spp=3 is "30"); an undefined one is
// an error at its line.
TEST_F(LoaderTest, SubstitutionAsMitsubaDoesIt) {
  auto s = loadScene(scene(withTag("lookat")), {{"fov", "40"}, {"spp", "3"}});
  EXPECT_EQ(s->sampleCount, 30);
  // The longer key wins where both match.
  s = loadScene(scene(withTag("lookat")), {{"fov", "40"}, {"spp", "3"}, {"spp0", "7"}});
  EXPECT_EQ(s->sampleCount, 7);
  // -D wins over <default>; a default defines a key for what follows.
  std::string body = "<default name=\"spp\" value=\"5\"/>\n<default name=\"fov\" value=\"30\"/>\n" +
                     withTag("lookat");
  s = loadScene(scene(body), {{"spp", "2"}});
  EXPECT_EQ(s->sampleCount, 20);
  std::string path = scene(withTag("lookat"));
  expectError(path, lineOf("$fov"), {"undefined parameter $fov"}, {{"spp", "1"}});
}

// A parameter haze does not know is one warning at its line ("did you mean" when a
// known name is close), and the scene loads, as in Mitsuba; Mitsuba's parameters that
// haze does not need are warnings that say why. --strict makes both errors.
TEST_F(LoaderTest, UnknownParametersWarnAndLoad) {
  std::string body =
      "<integrator type=\"volpath\">\n  <integer name=\"version\" value=\"2\"/>\n"
      "  <integer name=\"maxDepht\" value=\"4\"/>\n</integrator>\n"
      "<medium type=\"homogeneous\" id=\"m\">\n  <rgb name=\"sigmaS\" value=\"1\"/>\n"
      "  <rgb name=\"sigmaA\" value=\"1\"/>\n"
      "  <string name=\"strategy\" value=\"maximum\"/>\n</medium>";
  std::string err = warningsOf(body);
  std::string path = (dir_ / "scene.xml").string();
  EXPECT_NE(err.find(fmt::format("{}:{}: <integrator type=\"volpath\">: unknown parameter "
                                 "'version'",
                                 path, lineOf("name=\"version\""))),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("'maxDepht' (did you mean 'maxDepth'?)"), std::string::npos) << err;
  EXPECT_NE(err.find(fmt::format("{}:{}: <medium type=\"homogeneous\">: parameter 'strategy' is "
                                 "ignored (haze samples distances",
                                 path, lineOf("strategy"))),
            std::string::npos)
      << err;
  // One line each.
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 4) << err;  // + the default camera's
  // --strict: an error at the first one's line.
  expectError(scene(body), lineOf("name=\"version\""), {"unknown parameter 'version'"}, {}, "",
              {true});
}

// Wrong types, out-of-range values and refused parameters stay errors without --strict.
TEST_F(LoaderTest, RefusedParametersStayErrors) {
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"densityMultiplier\" value=\"2\"/>"
      "<float name=\"sigmaT\" value=\"1\"/><float name=\"albedo\" value=\"1\"/></medium>",
      "densityMultiplier", {"'densityMultiplier'", "renamed 'scale'"});
  expectBodyError("<shape type=\"sphere\">\n<string name=\"radius\" value=\"2\"/></shape>",
                  "radius", {"'radius'", "must be a float"});
}

// Mitsuba's diffuse reads diffuseReflectance before reflectance; a g on a homogeneous
// medium scales sigmaS by 1 - g (Mitsuba's similarity relation).
TEST_F(LoaderTest, DiffuseReflectanceAliasAndMediumG) {
  auto s =
      loadScene(scene("<bsdf type=\"diffuse\" id=\"b\"><rgb name=\"diffuseReflectance\" "
                      "value=\"0.25\"/></bsdf>"));
  ASSERT_EQ(s->bsdfs.size(), 1u);
  Color f = s->bsdfs[0]->eval({0, 0, 1}, {0, 0, 1}, TransportMode::Radiance);
  EXPECT_NEAR(f.g, 0.25f / kPi, 1e-6f);
  s =
      loadScene(scene("<medium type=\"homogeneous\" id=\"m\"><float name=\"sigmaS\" value=\"2\"/>"
                      "<float name=\"sigmaA\" value=\"1\"/><float name=\"g\" value=\"0.5\"/>"
                      "</medium>"));
  ASSERT_EQ(s->media.size(), 1u);
  EXPECT_NEAR(s->media[0]->maxSigmaT(), 2.0f, 1e-6f);  // 2 (1 - 0.5) + 1
}

// A Mitsuba 3 scene: snake_case names mapped to 0.6's, Mitsuba 3's defaults; it renders
// what the same scene written for 0.6 renders.
const char* kMitsuba3 = R"(<scene version="3.0.0">
  <integrator type="volpath"><integer name="max_depth" value="7"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="35"/>
    <transform name="to_world"><lookat origin="0, 1, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="9"/></sampler>
    <film type="hdrfilm"><integer name="width" value="12"/><integer name="height" value="10"/></film>
  </sensor>
  <shape type="sphere">
    <ref id="light"/>
    <float name="radius" value="0.5"/>
  </shape>
  <shape type="cube">
    <bsdf type="dielectric"><float name="int_ior" value="1.33"/></bsdf>
    <medium type="homogeneous" name="interior"><rgb name="sigma_t" value="2"/></medium>
  </shape>
  <medium type="homogeneous" id="fog">
    <phase type="hg"/>
  </medium>
  <emitter type="area" id="light"><rgb name="radiance" value="3"/></emitter>
</scene>
)";

TEST_F(LoaderTest, Mitsuba3SceneLoads) {
  auto s = loadScene(write("m3.xml", kMitsuba3));
  EXPECT_EQ(s->sampleCount, 9);
  EXPECT_EQ(s->film.width, 12);
  auto integrator = makeIntegrator(s->integrator);
  bool depth = false;
  for (const auto& [n, v] : integrator->parameters()) depth |= n == "maxDepth" && v == "7";
  EXPECT_TRUE(depth);
  // The area emitter, referenced before its definition, lights the sphere: one light.
  ASSERT_EQ(s->lights.size(), 1u);
  ASSERT_EQ(s->media.size(), 2u);
  // sigma_t 2 with Mitsuba 3's default albedo 0.75; a medium with neither: 1 and 0.75.
  EXPECT_EQ(s->media[0]->sigmaT({0, 0, 0}), Color(2.0f));
  EXPECT_EQ(s->media[1]->sigmaT({0, 0, 0}), Color(1.0f));
  auto* hg = dynamic_cast<const HenyeyGreenstein*>(&s->media[1]->phase());
  ASSERT_NE(hg, nullptr);
  EXPECT_FLOAT_EQ(hg->g(), 0.8f);  // Mitsuba 3's default
  // The camera is the one the 0.6 names give.
  std::string v06 = kMitsuba3;
  for (auto [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"3.0.0", "0.6.0"}, {"to_world", "toWorld"}, {"sample_count", "sampleCount"}})
    v06.replace(v06.find(a), a.size(), b);
  std::string sensor =
      v06.substr(v06.find("<sensor"), v06.find("</sensor>") + 9 - v06.find("<sensor"));
  auto t = loadScene(write("m06.xml", "<scene version=\"0.6.0\">\n" + sensor + "\n</scene>\n"));
  Ray a = s->camera->generateRay({3.5f, 2.5f}), b = t->camera->generateRay({3.5f, 2.5f});
  EXPECT_EQ(a.o, b.o);
  EXPECT_EQ(a.d, b.d);
}

// Mitsuba 3's heterogeneous medium: the density is the sigma_t volume, the albedo a
// value (0.75 when not given), and a gridvolume fills the unit cube times to_world
// unless use_grid_bbox takes the file's box.
TEST_F(LoaderTest, Mitsuba3HeterogeneousMedium) {
  GridData g;
  g.nx = g.ny = g.nz = 2;
  g.box = Bounds3{Vec3(-1.0f), Vec3(1.0f)};
  g.values.assign(8, 2.0f);
  writeVol((dir_ / "d.vol").string(), g);
  auto medium = [&](const char* extra) {
    return fmt::format(R"(<scene version="3.0.0">
  <medium type="heterogeneous" id="m">
    <volume type="gridvolume" name="sigma_t"><string name="filename" value="d.vol"/>{}</volume>
    <float name="scale" value="1.5"/>
  </medium>
</scene>
)",
                       extra);
  };
  auto unit = loadScene(write("h1.xml", medium("")));
  ASSERT_EQ(unit->media.size(), 1u);
  const Medium& m = *unit->media[0];
  EXPECT_NEAR(m.sigmaT({0.5f, 0.5f, 0.5f}).g, 3.0f, 1e-5f);
  EXPECT_EQ(m.sigmaT({-0.5f, -0.5f, -0.5f}), Color(0.0f));  // outside the unit cube
  EXPECT_NEAR(m.sigmaS({0.5f, 0.5f, 0.5f}).g, 0.75f * 3.0f, 1e-5f);
  auto file =
      loadScene(write("h2.xml", medium("<boolean name=\"use_grid_bbox\" value=\"true\"/>")));
  EXPECT_NEAR(file->media[0]->sigmaT({-0.5f, -0.5f, -0.5f}).g, 3.0f, 1e-5f);
  // An RGB grid is a coloured sigma_t, without a warning.
  g.channels = 3;
  g.values.clear();
  for (int i = 0; i < 8; ++i) g.values.insert(g.values.end(), {1.0f, 2.0f, 3.0f});
  writeVol((dir_ / "d.vol").string(), g);
  EXPECT_EQ(warningsOfFile(write("h3.xml", medium(""))).find("channels"), std::string::npos);
  auto rgb = loadScene(write("h3.xml", medium("")));
  Color st = rgb->media[0]->sigmaT({0.5f, 0.5f, 0.5f});
  EXPECT_NEAR(st.r, 1.5f, 1e-5f);
  EXPECT_NEAR(st.g, 3.0f, 1e-5f);
  EXPECT_NEAR(st.b, 4.5f, 1e-5f);
}

// Files are found beside the file naming them, beside the main scene (an included
// fragment naming "meshes/..." as Mitsuba's file resolver finds it), and in Mitsuba 3's
// <path> folders.
TEST_F(LoaderTest, FilesResolveBesideTheSceneAndInPathFolders) {
  write("meshes/quad.obj", test::kQuadObj);
  write("fragments/shapes.xml",
        "<scene version=\"0.6.0\"><shape type=\"obj\"><string name=\"filename\" "
        "value=\"meshes/quad.obj\"/></shape></scene>\n");
  auto s = loadScene(scene("<include filename=\"fragments/shapes.xml\"/>"));
  EXPECT_EQ(s->shapes.size(), 1u);
  write("common/parts/sphere.xml", "<scene version=\"3.0.0\"><shape type=\"sphere\"/></scene>\n");
  write("deep/m3.xml",
        "<scene version=\"3.0.0\">\n<path value=\"../common\"/>\n"
        "<include filename=\"parts/sphere.xml\"/>\n</scene>\n");
  s = loadScene((dir_ / "deep" / "m3.xml").string());
  EXPECT_EQ(s->shapes.size(), 1u);
  // The folder is forgotten after the load.
  write("deep/m3b.xml",
        "<scene version=\"3.0.0\">\n<include filename=\"parts/sphere.xml\"/>\n</scene>\n");
  expectError((dir_ / "deep" / "m3b.xml").string(), 2, {"'parts/sphere.xml' not found"});
}

// Integrators haze lacks render with the one that converges to the same image; a
// wrapper renders the integrator inside it.
TEST_F(LoaderTest, ForeignIntegratorsAreSubstituted) {
  struct Case {
    const char* xml;
    const char* name;
    const char* param;  // "name = value" that haze's integrator must show
  } cases[] = {
      {"<integrator type=\"path\"><integer name=\"maxDepth\" value=\"4\"/></integrator>", "volpath",
       "maxDepth=4"},
      {"<integrator type=\"direct\"><integer name=\"shadingSamples\" value=\"4\"/></integrator>",
       "volpath", "maxDepth=2"},
      {"<integrator type=\"sppm\"><integer name=\"photonCount\" value=\"1234\"/></integrator>",
       "photonmapper", "volumePhotons=1234"},
      {"<integrator type=\"vrl\"><integer name=\"beams\" value=\"1\"/></integrator>", "volpath",
       "maxDepth=-1"},
      {"<integrator type=\"adaptive\"><float name=\"maxError\" value=\"0.1\"/>"
       "<integrator type=\"volpath\"><integer name=\"maxDepth\" value=\"3\"/></integrator>"
       "</integrator>",
       "volpath", "maxDepth=3"},
  };
  for (const Case& c : cases) {
    ::testing::internal::CaptureStderr();
    auto s = loadScene(scene(c.xml));
    auto integrator = makeIntegrator(s->integrator);
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(integrator->name(), c.name) << c.xml;
    std::string shown;
    for (const auto& [n, v] : integrator->parameters()) shown += n + "=" + v + " ";
    EXPECT_NE(shown.find(c.param), std::string::npos) << c.xml << ": " << shown;
    EXPECT_NE(err.find("haze"), std::string::npos) << c.xml << ": no warning";
  }
  // --strict: a name haze does not know is an error.
  expectBodyError("<integrator type=\"vrl\"/>", "vrl", {"unknown integrator type 'vrl'"}, {true});
}

// Grid densities a little below 0 (a simulator's rounding) clamp to 0 with one warning
// giving the minimum; far below 0 they stay an error, which gives the rule.
TEST_F(LoaderTest, SlightlyNegativeDensitiesClampToZero) {
  GridData g;
  g.nx = g.ny = g.nz = 2;
  g.box = Bounds3{Vec3(0.0f), Vec3(1.0f)};
  g.values = {1, 0.5f, -0.004f, 0, 0.25f, 1, 0.75f, 0.5f};
  writeVol((dir_ / "a.vol").string(), g);
  std::string err = warningsOfFile(densityFileScene("gridvolume", "a.vol"));
  EXPECT_NE(err.find("1 values below 0 (the lowest -0.004) are taken as 0"), std::string::npos)
      << err;
  g.values[2] = -0.5f;
  writeVol((dir_ / "a.vol").string(), g);
  expectError(densityFileScene("gridvolume", "a.vol"), 3, {"a density must be >= 0"});
  // Three channels in a Mitsuba 0.6 file: a coloured sigma_t, as Mitsuba 3 reads it, with
  // a warning (0.6 refuses it).
  g.channels = 3;
  g.values.assign(24, 0.5f);
  writeVol((dir_ / "a.vol").string(), g);
  err = warningsOfFile(densityFileScene("gridvolume", "a.vol"));
  EXPECT_NE(err.find("has 3 channels: haze takes it as a coloured sigma_t"), std::string::npos)
      << err;
}

// Mitsuba 0.3 files as Mitsuba's upgrade (upgrade_0.4.0.xsl) reads them: <camera> and
// <luminaire> are <sensor> and <emitter>, a luminaire's intensity is its radiance or
// irradiance, exrfilm is hdrfilm, and the camera's x is mirrored; mapSmallerSide (default
// true) is fovAxis smaller.
TEST_F(LoaderTest, Mitsuba03FilesAreUpgraded) {
  const char* v03 = R"(<scene version="0.3.0">
  <camera type="perspective">
    <float name="fov" value="40"/>
    <transform name="toWorld"><lookAt origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <film type="exrfilm"><integer name="width" value="16"/><integer name="height" value="8"/></film>
  </camera>
  <shape type="rectangle"><luminaire type="area"><rgb name="intensity" value="2"/></luminaire></shape>
  <luminaire type="directional"><vector name="direction" x="0" y="-1" z="0"/><rgb name="intensity" value="3"/></luminaire>
</scene>
)";
  const char* v06 = R"(<scene version="0.6.0">
  <sensor type="perspective">
    <float name="fov" value="40"/><string name="fovAxis" value="smaller"/>
    <transform name="toWorld"><scale x="-1"/><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="8"/></film>
  </sensor>
  <shape type="rectangle"><emitter type="area"><rgb name="radiance" value="2"/></emitter></shape>
  <emitter type="directional"><vector name="direction" x="0" y="-1" z="0"/><rgb name="irradiance" value="3"/></emitter>
</scene>
)";
  ::testing::internal::CaptureStderr();
  auto a = loadScene(write("v03.xml", v03));
  std::string err = ::testing::internal::GetCapturedStderr();
  auto b = loadScene(write("v06.xml", v06));
  EXPECT_EQ(err.find("warning: " + (dir_ / "v03.xml").string() + ":"), std::string::npos) << err;
  ASSERT_EQ(a->lights.size(), 2u);
  ASSERT_EQ(b->lights.size(), 2u);
  EXPECT_EQ(a->film.width, 16);
  for (Vec2 px : {Vec2{1.5f, 2.5f}, Vec2{14.5f, 6.5f}}) {
    Ray ra = a->camera->generateRay(px), rb = b->camera->generateRay(px);
    EXPECT_EQ(ra.o, rb.o);
    EXPECT_EQ(ra.d, rb.d);
  }
  for (size_t i = 0; i < 2; ++i) EXPECT_EQ(a->lights[i]->power(), b->lights[i]->power()) << i;
}

// <alias id as> gives an object a second id; <null id> makes references to it add
// nothing.
TEST_F(LoaderTest, AliasAndNull) {
  auto s =
      loadScene(scene("<bsdf type=\"diffuse\" id=\"white\"/>\n<alias id=\"white\" as=\"paper\"/>\n"
                      "<null id=\"off\"/>\n"
                      "<shape type=\"sphere\"><ref id=\"paper\"/><ref id=\"off\"/></shape>"));
  ASSERT_EQ(s->shapes.size(), 1u);
  ASSERT_EQ(s->bsdfs.size(), 1u);
  EXPECT_EQ(s->shapes[0].bsdf, s->bsdfs[0].get());
  expectBodyError("<alias id=\"nothing\" as=\"x\"/>", "alias", {"unknown id 'nothing'"});
}

// Values directly in <scene> (Mitsuba 0.6 reads them as the scene's own properties)
// are ignored with a warning.
TEST_F(LoaderTest, SceneLevelValuesWarn) {
  std::string err = warningsOf("<integer name=\"samples\" value=\"4\"/>");
  EXPECT_NE(err.find(":3: <integer> at scene level is ignored"), std::string::npos) << err;
}

}  // namespace
}  // namespace haze
