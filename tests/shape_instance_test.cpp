// Mitsuba's shapegroup and instance (io/plugin_shapes.cpp): a group's shapes appear only
// where instances place them, each with the group's BSDFs; bad groups and instances are
// errors at their line.
#include <gtest/gtest.h>

#include "loader_fixture.h"

namespace haze {
namespace {

using test::LoaderTest;

TEST_F(LoaderTest, InstancesPlaceTheGroupsShapes) {
  auto s = loadScene(
      scene(R"(<bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>
<shape type="shapegroup" id="pair">
  <shape type="rectangle"><ref id="red"/></shape>
  <shape type="sphere"><point name="center" x="0" y="0" z="2"/><float name="radius" value="0.5"/></shape>
</shape>
<shape type="instance"><ref id="pair"/>
  <transform name="toWorld"><translate x="10"/></transform></shape>
<shape type="instance" id="second"><ref id="pair"/>
  <transform name="toWorld"><scale value="2"/><translate y="-5"/></transform></shape>)"),
      {});
  ASSERT_EQ(s->shapes.size(), 4u);  // the group itself adds none
  const Shape& rect = s->shapes[0];
  ASSERT_EQ(rect.kind, Shape::Kind::Triangles);
  Bounds3 b;
  for (const Vec3& p : rect.mesh.positions) b.expand(p);
  EXPECT_NEAR(b.lo.x, 9.0f, 1e-5);
  EXPECT_NEAR(b.hi.x, 11.0f, 1e-5);
  EXPECT_NE(rect.bsdf, nullptr);
  EXPECT_NE(rect.bsdf->describe().find("0.8"), std::string::npos);
  const Shape& ball = s->shapes[3];
  ASSERT_EQ(ball.kind, Shape::Kind::Sphere);
  EXPECT_NEAR(ball.radius, 1.0f, 1e-6);
  EXPECT_NEAR(ball.center.z, 4.0f, 1e-5);
  EXPECT_NEAR(ball.center.y, -5.0f, 1e-5);
  EXPECT_EQ(ball.id, "second");
}

TEST_F(LoaderTest, BadGroupsAndInstances) {
  expectBodyError(R"(<shape type="shapegroup" id="g">
<shape type="rectangle"><emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape>
</shape>)",
                  "<shape type=\"rectangle\">", {"cannot carry an emitter"});
  expectBodyError(R"(<shape type="rectangle" id="r"/>
<shape type="instance"><ref id="r"/></shape>)",
                  "<ref id=\"r\"/></shape>", {"needs one shapegroup", "'rectangle'"});
  expectBodyError(R"(<shape type="instance"/>)", "instance", {"needs one shapegroup"});
  expectBodyError(R"(<shape type="shapegroup" id="g">
<shape type="sphere"/></shape>
<shape type="instance"><ref id="g"/><transform name="toWorld"><scale x="1" y="2" z="1"/></transform></shape>)",
                  "<transform name=\"toWorld\">", {"must be a similarity"});
  expectBodyError(R"(<shape type="shapegroup" id="g"/>)", "shapegroup", {"holds no shape"});
}

}  // namespace
}  // namespace haze
