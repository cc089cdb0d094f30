// Mitsuba's cylinder: the tessellated unit tube (makeCylinder) and the <shape
// type="cylinder"> loader (p0, p1, radius, then toWorld), in 0.6 and Mitsuba 3 files.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/mesh.h"
#include "loader_fixture.h"

namespace haze {
namespace {

using namespace test;

class Cylinder : public LoaderTest {};

// The geometric (winding) normal of triangle t.
Vec3 faceNormal(const TriangleMesh& m, size_t t) {
  const Vec3& a = m.positions[m.indices[3 * t]];
  const Vec3& b = m.positions[m.indices[3 * t + 1]];
  const Vec3& c = m.positions[m.indices[3 * t + 2]];
  return cross(b - a, c - a);
}

double meshArea(const TriangleMesh& m) {
  double area = 0;
  for (size_t t = 0; t < m.triangleCount(); ++t) area += m.triangleArea(t);
  return area;
}

// An n-gon inscribed in the circle has perimeter 2 n sin(pi / n) r: the tube's area
// falls short of 2 pi r h by the factor sin(x) / x, x = pi / n, 1 - x^2 / 6 to first order.
double tessellatedFraction(int segments) {
  double x = kPi / segments;
  return std::sin(x) / x;
}

TEST_F(Cylinder, UnitTubeAreaApproachesTwoPiRH) {
  for (int segments : {8, 32, 128, 512}) {
    TriangleMesh m = makeCylinder(segments, 3);
    EXPECT_TRUE(m.validate().empty()) << m.validate();
    EXPECT_EQ(m.triangleCount(), size_t(2 * segments * 3));
    double exact = 2 * kPi;  // r = 1, h = 1
    double area = meshArea(m);
    EXPECT_LT(area, exact);
    EXPECT_NEAR(area / exact, tessellatedFraction(segments), 1e-5) << segments;
    EXPECT_LT(1 - area / exact, 1.01 * kPi * kPi / (6.0 * segments * segments)) << segments;
  }
  // The default: 128 segments, within 1e-4 of 2 pi.
  EXPECT_NEAR(meshArea(makeCylinder()), 2 * kPi, 2 * kPi * 1.1e-4);
}

TEST_F(Cylinder, UnitTubeNormalsAreUnitOutwardAndWindingAgrees) {
  TriangleMesh m = makeCylinder(24, 2);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    const Vec3& n = m.normals[i];
    EXPECT_NEAR(length(n), 1.0f, 1e-6f);
    EXPECT_NEAR(n.z, 0.0f, 1e-7f);                      // perpendicular to the axis
    EXPECT_NEAR(std::hypot(p.x, p.y), 1.0f, 1e-6f);     // on the unit tube
    EXPECT_GT(dot(n, Vec3(p.x, p.y, 0)), 0.999f) << i;  // outward
    EXPECT_TRUE(p.z >= 0.0f && p.z <= 1.0f) << p.z;     // no end caps
  }
  for (size_t t = 0; t < m.triangleCount(); ++t) {
    Vec3 g = faceNormal(m, t);
    const Vec3& p = m.positions[m.indices[3 * t]];
    EXPECT_GT(dot(g, Vec3(p.x, p.y, 0)), 0.0f) << "triangle " << t << " faces inward";
  }
}

TEST_F(Cylinder, UnitTubeTextureCoordinates) {
  const int segments = 16, rings = 4;
  TriangleMesh m = makeCylinder(segments, rings);
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  // The seam's vertices are duplicated: (segments + 1) columns, (rings + 1) rows.
  EXPECT_EQ(m.positions.size(), size_t((segments + 1) * (rings + 1)));
  float uMin = 1, uMax = 0, vMin = 1, vMax = 0;
  for (size_t i = 0; i < m.uvs.size(); ++i) {
    Vec2 uv = m.uvs[i];
    const Vec3& p = m.positions[i];
    uMin = std::min(uMin, uv.x), uMax = std::max(uMax, uv.x);
    vMin = std::min(vMin, uv.y), vMax = std::max(vMax, uv.y);
    EXPECT_NEAR(uv.y, p.z, 1e-6f);  // v along the axis
    // u = phi / (2 pi), phi from +x toward +y (the seam has u = 0 and 1 at phi = 0).
    float phi = std::atan2(p.y, p.x);
    if (phi < 0) phi += 2 * kPi;
    float u = phi / (2 * kPi);
    if (uv.x > 0.999f && u < 0.001f) u = 1;
    EXPECT_NEAR(uv.x, u, 1e-5f) << i;
  }
  EXPECT_EQ(uMin, 0.0f);
  EXPECT_EQ(uMax, 1.0f);
  EXPECT_EQ(vMin, 0.0f);
  EXPECT_EQ(vMax, 1.0f);
  // Within a triangle, u never jumps across the seam.
  for (size_t t = 0; t < m.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      float a = m.uvs[m.indices[3 * t + k]].x, b = m.uvs[m.indices[3 * t + (k + 1) % 3]].x;
      EXPECT_LE(std::abs(a - b), 1.0f / segments + 1e-6f) << "triangle " << t;
    }
}

const char* kCylinderBody = R"(<shape type="cylinder">
  <point name="p0" x="1" y="2" z="3"/>
  <point name="p1" x="1" y="2" z="5"/>
  <float name="radius" value="0.5"/>
</shape>
<shape type="cylinder">
  <point name="p0" value="0, 0, 0"/>
  <point name="p1" value="2, 0, 0"/>
  <float name="radius" value="0.25"/>
  <transform name="%TOWORLD%"><translate y="10"/></transform>
</shape>
<shape type="cylinder">
  <point name="p0" value="0, 0, 0"/>
  <point name="p1" value="1, 1, 1"/>
  <float name="radius" value="0.5"/>
  <boolean name="%FLIP%" value="true"/>
</shape>
<shape type="cylinder"/>)";

std::string withNames(std::string body, bool mitsuba3) {
  auto put = [&](const std::string& key, const std::string& value) {
    size_t at = body.find(key);
    body.replace(at, key.size(), value);
  };
  put("%TOWORLD%", mitsuba3 ? "to_world" : "toWorld");
  put("%FLIP%", mitsuba3 ? "flip_normals" : "flipNormals");
  return body;
}

Bounds3 boundsOf(const Shape& s) {
  Bounds3 b;
  for (const Vec3& p : s.mesh.positions) b.expand(p);
  return b;
}

void expectBounds(const Shape& s, Vec3 lo, Vec3 hi, float tol) {
  Bounds3 b = boundsOf(s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.lo[i], lo[i], tol) << s.id << " axis " << i;
    EXPECT_NEAR(b.hi[i], hi[i], tol) << s.id << " axis " << i;
  }
}

TEST_F(Cylinder, LoadsFromMitsuba06AndMitsuba3Scenes) {
  for (bool mitsuba3 : {false, true}) {
    SCOPED_TRACE(mitsuba3 ? "Mitsuba 3" : "Mitsuba 0.6");
    std::string body = withNames(kCylinderBody, mitsuba3);
    std::string path = mitsuba3
                           ? write("v3.xml", "<scene version=\"3.0.0\">\n" + body + "\n</scene>\n")
                           : scene(body);
    std::unique_ptr<Scene> s;
    try {
      ::testing::internal::CaptureStderr();
      s = loadScene(path, {}, {true});  // strict: every parameter is read
      std::string warnings = ::testing::internal::GetCapturedStderr();
      EXPECT_EQ(warnings.find("cylinder"), std::string::npos) << warnings;  // (no sensor: one)
    } catch (const InputError& e) {
      ::testing::internal::GetCapturedStderr();
      FAIL() << e.what();
    }
    ASSERT_EQ(s->shapes.size(), 4u);
    for (const Shape& sh : s->shapes) {
      EXPECT_EQ(sh.type, "cylinder");
      EXPECT_EQ(sh.kind, Shape::Kind::Triangles);
      EXPECT_TRUE(sh.mesh.validate().empty());
    }

    // Along z: the tessellation's vertices at phi = 0, 90, 180, 270 degrees reach the
    // bounding box of the exact tube.
    const Shape& a = s->shapes[0];
    expectBounds(a, {0.5f, 1.5f, 3}, {1.5f, 2.5f, 5}, 1e-5f);
    EXPECT_NEAR(a.area(), 2 * kPi * 0.5 * 2, 2 * kPi * 1.1e-4);

    // Along x, then moved by toWorld. Mitsuba's frame for +x puts u = 0 at -y and
    // u = 1/4 at -z.
    const Shape& b = s->shapes[1];
    expectBounds(b, {0, 9.75f, -0.25f}, {2, 10.25f, 0.25f}, 1e-5f);
    for (size_t i = 0; i < b.mesh.positions.size(); ++i) {
      Vec3 r = b.mesh.positions[i] - Vec3(0, 10, 0);
      Vec2 uv = b.mesh.uvs[i];
      EXPECT_NEAR(uv.y, r.x / 2, 1e-5f);
      if (uv.x == 0.0f || uv.x == 1.0f) {
        EXPECT_NEAR(r.y, -0.25f, 1e-5f);
        EXPECT_NEAR(r.z, 0.0f, 1e-5f);
      }
      if (uv.x == 0.25f) {
        EXPECT_NEAR(r.y, 0.0f, 1e-5f);
        EXPECT_NEAR(r.z, -0.25f, 1e-5f);
      }
    }

    // Along the diagonal, flipped: the box is p0 and p1 widened by
    // r sqrt(1 - a_i^2) = 0.5 sqrt(2/3) on each axis, to the tessellation's error; the
    // normals are unit, perpendicular to the axis and point inward.
    const Shape& c = s->shapes[2];
    float w = 0.5f * std::sqrt(2.0f / 3.0f);
    expectBounds(c, Vec3(-w), Vec3(1 + w), 0.5f * (1 - std::cos(kPi / 128)) + 1e-5f);
    Vec3 axis = normalize(Vec3(1, 1, 1));
    for (size_t i = 0; i < c.mesh.positions.size(); ++i) {
      const Vec3& p = c.mesh.positions[i];
      const Vec3& n = c.mesh.normals[i];
      Vec3 radial = p - axis * dot(p, axis);
      EXPECT_NEAR(length(radial), 0.5f, 1e-5f);
      EXPECT_NEAR(length(n), 1.0f, 1e-5f);
      EXPECT_NEAR(dot(n, axis), 0.0f, 1e-5f);
      EXPECT_LT(dot(n, radial), -0.499f) << i;
    }
    for (size_t t = 0; t < c.mesh.triangleCount(); ++t) {
      const Vec3& p = c.mesh.positions[c.mesh.indices[3 * t]];
      EXPECT_LT(dot(faceNormal(c.mesh, t), p - axis * dot(p, axis)), 0.0f) << t;
    }

    // The defaults: radius 1, from the origin to (0, 0, 1).
    expectBounds(s->shapes[3], {-1, -1, 0}, {1, 1, 1}, 1e-5f);
    Bounds3 all = s->bounds;
    EXPECT_NEAR(all.lo.x, -1, 1e-5f);
    EXPECT_NEAR(all.hi.y, 10.25f, 1e-5f);
    EXPECT_NEAR(all.hi.z, 5, 1e-5f);
  }
}

TEST_F(Cylinder, BadAxisOrRadiusNamesTheParameter) {
  expectBodyError(
      "<shape type=\"cylinder\">\n<point name=\"p0\" value=\"1, 2, 3\"/>\n"
      "  <point name=\"p1\" value=\"1, 2, 3\"/>\n</shape>",
      "name=\"p1\"", {"cylinder", "'p1'", "'p0'", "two different points"});
  // p1 left at its default (0, 0, 1): p0 is the one to blame.
  expectBodyError("<shape type=\"cylinder\">\n<point name=\"p0\" value=\"0, 0, 1\"/>\n</shape>",
                  "name=\"p0\"", {"'p0'", "two different points"});
  expectBodyError("<shape type=\"cylinder\">\n<float name=\"radius\" value=\"0\"/>\n</shape>",
                  "radius", {"cylinder", "'radius'", "> 0"});
  expectBodyError("<shape type=\"cylinder\">\n<float name=\"radius\" value=\"-2\"/>\n</shape>",
                  "radius", {"'radius'", "> 0"});
}

}  // namespace
}  // namespace haze
