// Scenes as people write them for Mitsuba: the loader reads what Mitsuba 0.6 reads, as
// leniently as it does where the image does not change (each rule with a small scene
// written for it).
#include <gtest/gtest.h>

#include <algorithm>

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

}  // namespace
}  // namespace haze
