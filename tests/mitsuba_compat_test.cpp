// Scenes as people write them for Mitsuba: the loader reads what Mitsuba 0.6 reads, as
// leniently as it does where the image does not change (each rule with a small scene
// written for it).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace haze
