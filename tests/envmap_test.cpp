// Mitsuba's envmap emitter (scene/envmap.h, io/plugin_envmap.cpp): its direction
// convention, its sampling against its density (chi-square), photon emission against
// power(), a render against the constant emitter, and bad input.
#include "scene/envmap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "chi2.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "integrators/integrator.h"
#include "io/image_io.h"
#include "loader_fixture.h"
#include "reference_geometry.h"
#include "render_util.h"

namespace haze {
namespace {

using namespace reftest;
using test::LoaderTest;

constexpr int kSamples = 1000000;

Bounds3 testBounds() {
  Bounds3 b;
  b.expand(Vec3(-1, -2, 0));
  b.expand(Vec3(3, 1, 2));
  return b;
}

// A map far from uniform: a colour gradient, a black block (where the density is 0)
// and one bright texel.
std::vector<Color> structuredPixels(int w, int h) {
  std::vector<Color> px(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float fx = (float(x) + 0.5f) / float(w), fy = (float(y) + 0.5f) / float(h);
      px[size_t(y) * size_t(w) + size_t(x)] =
          Color(0.1f + fx, 0.2f + 0.5f * fy * fy, 0.05f + 0.3f * std::sin(7.0f * fx));
    }
  for (int y = h / 2; y < h / 2 + 4; ++y)
    for (int x = 1; x < 7; ++x) px[size_t(y) * size_t(w) + size_t(x)] = Color(0.0f);
  px[size_t(h / 4) * size_t(w) + size_t(3 * w / 4)] = Color(40.0f, 30.0f, 20.0f);
  return px;
}

const Transform& testRotation() {
  static const Transform r = Transform::rotate({1, 2, 0.5f}, 35.0f);
  return r;
}

// The map's +y (its top row) in world space.
Vec3 mapUp(const Transform& toWorld) { return normalize(toWorld.vector({0, 1, 0})); }

bool hitsSphere(const Ray& ray, const D3& c, double rho) {
  return intersectSphere(c, rho, D3(ray.o), normalize(D3(ray.d))).has_value();
}

// The angle between two directions, in degrees (atan2 of |a x b| and a . b: accurate
// for small angles too).
double angleDeg(const Vec3& a, const Vec3& b) {
  D3 x(a), y(b);
  return std::atan2(length(cross(x, y)), dot(x, y)) * 180.0 / M_PI;
}

// The mean over texel (x, y) of the bilinear image's luminance (the sampling weight's
// first factor): weights (1/8, 3/4, 1/8) over the neighbours, wrapped in x, clamped in y.
double cellMeanLuminance(const std::vector<Color>& px, int w, int h, int x, int y) {
  const double k[3] = {0.125, 0.75, 0.125};
  double m = 0;
  for (int b = -1; b <= 1; ++b)
    for (int a = -1; a <= 1; ++a) {
      int xx = (x + a + w) % w, yy = std::clamp(y + b, 0, h - 1);
      m += k[a + 1] * k[b + 1] * px[size_t(yy) * size_t(w) + size_t(xx)].luminance();
    }
  return m;
}

TEST(EnvmapSampling, SampleLiMatchesPdfLi) {
  EnvironmentMap env(32, 16, structuredPixels(32, 16), testRotation(), "structured");
  env.preprocess(testBounds());
  Rng rng(141);
  chi2::SphereTest t;
  const Vec3 ref(0.2f, 0.1f, 0.3f);
  int mismatch = 0, badLi = 0;
  for (int i = 0; i < kSamples; ++i) {
    LightSample s = env.sampleLi(ref, rng.next2D(), rng.next1D());
    ASSERT_FALSE(s.delta);
    ASSERT_GE(s.dist, 1e20f);
    if (!(s.pdf > 0)) {
      t.addOther();
      continue;
    }
    // The same density as pdfLi, but where roundoff puts the sample in the next texel.
    if (chi2::relDiff(env.pdfLi(ref, s.wi, Vec3(), Vec3()), s.pdf) > 1e-3) ++mismatch;
    if (chi2::relDiff(s.Li.g, env.radianceFrom(s.wi).g) > 1e-6) ++badLi;
    t.add(s.wi);
  }
  EXPECT_LE(mismatch, kSamples / 10000);
  EXPECT_EQ(badLi, 0);
  t.computeExpected([&](const Vec3& w) { return env.pdfLi(ref, w, Vec3(), Vec3()); });
  chi2::expectPassed(t.run(), "envmap sampleLi");
  EXPECT_NEAR(t.integral(), 1.0, 1e-3);
}

TEST(EnvmapSampling, PdfIntegratesToOneAndFollowsLuminanceTimesSinTheta) {
  const Transform& rot = testRotation();
  EnvironmentMap env(32, 16, structuredPixels(32, 16), rot, "structured");
  auto pdf = [&](const Vec3& w) { return double(env.pdfDirection(w)); };
  // In the map's frame, so that the 1/sin(theta) of the poles sits at the cells' ends.
  EXPECT_NEAR(chi2::integrateSphere(pdf, Frame(mapUp(rot)), chi2::uniformEdges(-1, 1, 16), 1e-3),
              1.0, 2e-3);
  // The density over (u, v) of a texel is the mean luminance over it times sin(theta) at
  // its centre, over the map's mean of that product; inside a uniform block, the texel's
  // luminance.
  std::vector<Color> px(64 * 32, Color(1.0f));
  for (int y = 10; y < 15; ++y)
    for (int x = 20; x < 25; ++x) px[size_t(y) * 64 + size_t(x)] = Color(9.0f);
  EnvironmentMap blocks(64, 32, px, Transform(), "blocks");
  double mean = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x)
      mean += cellMeanLuminance(px, 64, 32, x, y) * std::sin(M_PI * (y + 0.5) / 32);
  mean /= 64.0 * 32.0;
  for (auto [x, y] : {std::pair{22, 12}, std::pair{40, 5}, std::pair{3, 30}}) {
    Vec2 uv((float(x) + 0.5f) / 64, (float(y) + 0.5f) / 32);
    double want = px[size_t(y) * 64 + size_t(x)].luminance() * std::sin(M_PI * uv.y) / mean;
    EXPECT_NEAR(cellMeanLuminance(px, 64, 32, x, y), px[size_t(y) * 64 + size_t(x)].luminance(),
                1e-6);
    EXPECT_NEAR(blocks.pdfUV(uv), want, 1e-4 * want) << x << ", " << y;
    // Solid angle: pdf(u, v) / (2 pi^2 sin(theta)).
    Vec3 d = EnvironmentMap::directionOf(uv);
    EXPECT_NEAR(blocks.pdfDirection(d), want / (2 * M_PI * M_PI * std::sin(M_PI * uv.y)),
                1e-4 * want);
  }
}

TEST(EnvmapRadiance, ConstantMapEqualsTheConstantEmitter) {
  const Color L(0.5f, 1.0f, 2.0f);
  EnvironmentMap env(8, 4, std::vector<Color>(32, L), testRotation(), "constant");
  ConstantEnvironment con(L);
  env.preprocess(testBounds());
  con.preprocess(testBounds());
  Rng rng(142);
  int bad = 0;
  for (int i = 0; i < 100000; ++i) {
    Vec3 w = sampleUniformSphere(rng.next2D());
    Color a = env.Le(Vec3(), w), b = con.Le(Vec3(), w);
    for (int c = 0; c < 3; ++c) bad += chi2::relDiff(a[c], b[c]) > 1e-5;
    LightSample s = env.sampleLi(Vec3(0.0f), rng.next2D(), rng.next1D());
    for (int c = 0; c < 3; ++c) bad += s.pdf > 0 && chi2::relDiff(s.Li[c], L[c]) > 1e-5;
  }
  EXPECT_EQ(bad, 0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(env.radianceIntegral()[c], 4 * M_PI * L[c], 1e-5 * 4 * M_PI * L[c]);
    EXPECT_NEAR(env.power()[c], con.power()[c], 1e-5 * con.power()[c]);
  }
}

TEST(EnvmapRadiance, BilinearBetweenTexelCentresWrappedInUClampedInV) {
  // 4 x 2 texels of distinct values: (x + 1) + 10 y.
  std::vector<Color> px(8);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) px[size_t(y * 4 + x)] = Color(float(x + 1 + 10 * y));
  EnvironmentMap env(4, 2, px, Transform(), "ramp");
  EXPECT_NEAR(env.lookup({0.375f, 0.25f}).r, 2.0f, 1e-5f);   // texel (1, 0)'s centre
  EXPECT_NEAR(env.lookup({0.5f, 0.25f}).r, 2.5f, 1e-5f);     // between (1, 0) and (2, 0)
  EXPECT_NEAR(env.lookup({0.0f, 0.25f}).r, 2.5f, 1e-5f);     // u wraps: (3, 0) and (0, 0)
  EXPECT_NEAR(env.lookup({-0.125f, 0.25f}).r, 4.0f, 1e-5f);  // u < 0: texel (3, 0)
  EXPECT_NEAR(env.lookup({0.375f, 0.5f}).r, 7.0f, 1e-5f);    // between the rows
  EXPECT_NEAR(env.lookup({0.375f, 0.0f}).r, 2.0f, 1e-5f);    // v clamps at the top
  EXPECT_NEAR(env.lookup({0.375f, 1.0f}).r, 12.0f, 1e-5f);   // and at the bottom
}

// Mitsuba 0.6's convention (src/emitters/envmap.cpp): texel (i, j) of a W x H image is
// centred on u = (i + 0.5) / W, v = (j + 0.5) / H, and lights from the direction
// (sin(phi) sin(theta), cos(theta), -cos(phi) sin(theta)), phi = 2 pi u, theta = pi v:
// the top row is +y, u = 0 is -z, u = 1/4 is +x, the middle column is +z. Texel (4, 2)
// of 16 x 8 (u = 0.28125, v = 0.3125) lights from +x, 34 degrees up and a little
// toward +z: (0.8155, 0.5556, 0.1622).
constexpr int kW = 16, kH = 8, kBrightX = 4, kBrightY = 2;
const Vec3 kBrightDir(0.81549f, 0.55557f, 0.16221f);

std::vector<Color> oneBrightTexel() {
  std::vector<Color> px(size_t(kW * kH), Color(0.0f));
  px[size_t(kBrightY * kW + kBrightX)] = Color(100.0f, 50.0f, 25.0f);
  return px;
}

TEST(EnvmapConvention, OneBrightTexelLightsFromMitsubasDirection) {
  EnvironmentMap env(kW, kH, oneBrightTexel(), Transform(), "bright");
  Vec2 uv = EnvironmentMap::uvOf(kBrightDir);
  EXPECT_NEAR(uv.x, 0.28125, 1e-4);
  EXPECT_NEAR(uv.y, 0.3125, 1e-4);
  EXPECT_LT(angleDeg(EnvironmentMap::directionOf({0.28125f, 0.3125f}), kBrightDir), 0.01);
  // The axes: u = 0 is -z, 1/4 is +x, 1/2 is +z, 3/4 is -x; v = 0 is +y.
  EXPECT_LT(angleDeg(EnvironmentMap::directionOf({0.0f, 0.5f}), {0, 0, -1}), 1e-3);
  EXPECT_LT(angleDeg(EnvironmentMap::directionOf({0.25f, 0.5f}), {1, 0, 0}), 1e-3);
  EXPECT_LT(angleDeg(EnvironmentMap::directionOf({0.5f, 0.5f}), {0, 0, 1}), 1e-3);
  EXPECT_LT(angleDeg(EnvironmentMap::directionOf({0.75f, 0.5f}), {-1, 0, 0}), 1e-3);
  EXPECT_LT(angleDeg(EnvironmentMap::directionOf({0.3f, 0.0f}), {0, 1, 0}), 1e-3);
  // Le(w) is the radiance arriving along -w: from kBrightDir it is the texel's.
  Color at = env.Le(Vec3(), -kBrightDir);
  EXPECT_NEAR(at.r, 100.0f, 1e-2f);
  EXPECT_NEAR(at.b, 25.0f, 1e-2f);
  EXPECT_TRUE(env.Le(Vec3(), kBrightDir).isBlack());
  // Every sample within the texel's bilinear footprint; irradiance only on the lit sides.
  Rng rng(143);
  double E[6] = {0, 0, 0, 0, 0, 0};
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  Vec3 sum(0.0f);
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    LightSample s = env.sampleLi(Vec3(0.0f), rng.next2D(), rng.next1D());
    ASSERT_GT(s.pdf, 0);
    // The texel's 3 x 3 neighbourhood (22.5 degrees a texel), where its bilinear
    // footprint lies.
    ASSERT_LT(angleDeg(s.wi, kBrightDir), 50.0);
    sum += s.wi;
    for (int k = 0; k < 6; ++k) E[k] += s.Li.g * std::max(0.0f, dot(s.wi, normals[k])) / s.pdf / n;
  }
  EXPECT_LT(angleDeg(sum, kBrightDir), 3.0);
  // The footprint spans phi in (78.75, 123.75) and theta in (33.75, 78.75) degrees: light
  // from +x mostly, from +z more than from -z, from above, never from -x or below.
  EXPECT_GT(E[0], 4 * E[4]);
  EXPECT_GT(E[4], 4 * E[5]);
  EXPECT_GT(E[2], 0.0);
  EXPECT_EQ(E[1], 0.0);
  EXPECT_EQ(E[3], 0.0);
}

TEST(EnvmapEmission, PhotonsCarryThePowerOverTheScene) {
  EnvironmentMap env(32, 16, structuredPixels(32, 16), testRotation(), "structured");
  Bounds3 b = testBounds();
  env.preprocess(b);
  D3 center(b.center());
  Rng rng(144);
  chi2::SphereTest t;
  chi2::MeanEstimate flux[3], hit;
  const D3 probe(0.5, -0.5, 1.2);
  const double rho = 0.4;
  double radius = 0;
  int badOrigin = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = env.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    for (int c = 0; c < 3; ++c) flux[c].add(e.weight[c]);
    // Toward the light. (A black weight is a direction of the distribution where the
    // bilinear image is black: sampled, carrying nothing.)
    t.add(-e.ray.d);
    D3 o(e.ray.o), d = normalize(D3(e.ray.d));
    double along = dot(o - center, d);
    D3 lateral = (o - center) - d * along;
    if (radius == 0) radius = -along;
    if (std::abs(along + radius) > 1e-4 * radius || length(lateral) > radius * (1 + 1e-5))
      ++badOrigin;
    hit.add(hitsSphere(e.ray, probe, rho) ? double(e.weight.g) : 0.0);
  }
  EXPECT_EQ(badOrigin, 0);
  EXPECT_GE(radius, b.boundingRadius());
  t.computeExpected([&](const Vec3& w) { return env.pdfDirection(w); });
  chi2::expectPassed(t.run(), "envmap emission directions");
  const Color integral = env.radianceIntegral();
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(flux[c].mean(), env.power()[c], 4 * flux[c].standardError()) << c;
    EXPECT_NEAR(env.power()[c], integral[c] * M_PI * radius * radius, 1e-4 * env.power()[c]);
  }
  // Every direction sends its radiance through the probe's cross-section pi rho^2.
  double expected = M_PI * rho * rho * integral.g;
  EXPECT_NEAR(hit.mean(), expected, 4 * hit.standardError());
  // The closed-form integral against cubature of Le over the sphere.
  for (int c = 0; c < 3; ++c) {
    double q = chi2::integrateSphere([&](const Vec3& w) { return double(env.radianceFrom(w)[c]); },
                                     Frame(mapUp(testRotation())), chi2::uniformEdges(-1, 1, 32),
                                     1e-5 * integral[c]);
    EXPECT_NEAR(q, integral[c], 2e-4 * integral[c]) << c;
  }
}

// --- through the loader ---

class EnvmapLoader : public LoaderTest {
 protected:
  std::string image(const std::string& name, int w, int h, const std::vector<Color>& px) {
    Image img;
    img.width = w;
    img.height = h;
    img.pixels = px;
    std::string path = (dir_ / name).string();
    writeImage(path, img);
    return path;
  }
  std::string envScene(const std::string& params, const std::string& extra = "") {
    return scene(extra + "<emitter type=\"envmap\">\n" + params + "\n</emitter>");
  }
  // The envmap with `params` must fail at the line of `marker`, naming every needle.
  void expectEnvError(const std::string& params, const std::string& marker,
                      const std::vector<std::string>& needles, const std::string& extra = "") {
    std::string path = envScene(params, extra);
    expectError(path, lineOf(marker), needles);
  }
  static std::string file(const std::string& name) {
    return "<string name=\"filename\" value=\"" + name + "\"/>";
  }
};

TEST_F(EnvmapLoader, IsTheSceneEnvironmentInMitsubasFrame) {
  image("bright.exr", kW, kH, oneBrightTexel());
  auto s = loadScene(envScene(file("bright.exr")));
  ASSERT_NE(s->environment, nullptr);
  ASSERT_EQ(s->lights.size(), 1u);
  EXPECT_EQ(s->environment, s->lights[0].get());
  EXPECT_NEAR(s->environment->Le(Vec3(), -kBrightDir).r, 100.0f, 1e-2f);
  // Rotated 90 degrees about +y, the map's +x turns to -z.
  s = loadScene(envScene(file("bright.exr") +
                         "<transform name=\"toWorld\"><rotate y=\"1\" angle=\"90\"/></transform>"
                         "<float name=\"scale\" value=\"0.5\"/>"));
  Vec3 turned = Transform::rotate({0, 1, 0}, 90.0f).vector(kBrightDir);
  EXPECT_LT(turned.z, -0.8f);
  EXPECT_NEAR(s->environment->Le(Vec3(), -turned).r, 50.0f, 1e-2f);
  EXPECT_TRUE(s->environment->Le(Vec3(), -kBrightDir).isBlack());
  // Mitsuba 3 keeps the convention (its to_world, the same atan2(x, -z) and acos(y)).
  s = loadScene(write("m3.xml", "<scene version=\"3.0.0\"><emitter type=\"envmap\">" +
                                    file("bright.exr") +
                                    "<transform name=\"to_world\"><rotate y=\"1\" angle=\"90\"/>"
                                    "</transform></emitter></scene>"));
  EXPECT_NEAR(s->environment->Le(Vec3(), -turned).r, 100.0f, 1e-2f);
}

TEST_F(EnvmapLoader, GammaAsMitsubaReadsIt) {
  // writeImage stores a .png sRGB-encoded: linear 0.5 becomes 188/255.
  image("grey.png", 4, 2, std::vector<Color>(8, Color(0.5f)));
  image("grey.exr", 4, 2, std::vector<Color>(8, Color(0.5f)));
  auto value = [&](const std::string& params) {
    return loadScene(envScene(params))->environment->Le(Vec3(), Vec3(0, 0, 1)).g;
  };
  const float stored = 188.0f / 255.0f;
  EXPECT_NEAR(value(file("grey.png")), 0.5f, 0.005f);  // 8-bit: sRGB
  EXPECT_NEAR(value(file("grey.png") + "<float name=\"gamma\" value=\"-1\"/>"), 0.5f, 0.005f);
  EXPECT_NEAR(value(file("grey.png") + "<float name=\"gamma\" value=\"1\"/>"), stored, 1e-5f);
  EXPECT_NEAR(value(file("grey.png") + "<float name=\"gamma\" value=\"2.2\"/>"),
              std::pow(stored, 2.2f), 1e-5f);
  EXPECT_NEAR(value(file("grey.exr")), 0.5f, 1e-6f);  // float: linear
  EXPECT_NEAR(value(file("grey.exr") + "<float name=\"gamma\" value=\"2\"/>"), 0.25f, 1e-6f);
  EXPECT_NEAR(value(file("grey.exr") + "<float name=\"scale\" value=\"3\"/>"), 1.5f, 1e-6f);
  // cache and samplingWeight are accepted (with a warning) and change nothing.
  std::string err = warningsOf("<emitter type=\"envmap\">" + file("grey.exr") +
                               "<boolean name=\"cache\" value=\"false\"/>"
                               "<float name=\"samplingWeight\" value=\"2\"/></emitter>");
  EXPECT_NE(err.find("cache"), std::string::npos) << err;
  EXPECT_NE(err.find("samplingWeight"), std::string::npos) << err;
}

TEST_F(EnvmapLoader, BadInputNamesTheFile) {
  expectEnvError(file("missing.exr"), "filename", {"environment map file 'missing.exr' not found"});
  expectEnvError("<float name=\"scale\" value=\"2\"/>", "envmap", {"'filename'", "is required"});
  write("garbage.exr", "this is not an image");
  expectEnvError(file("garbage.exr"), "filename", {"'garbage.exr'", "cannot read"});
  std::vector<Color> px(8, Color(1.0f));
  px[5] = Color(1.0f, -0.5f, 1.0f);
  image("negative.exr", 4, 2, px);
  expectEnvError(file("negative.exr"), "filename",
                 {"'negative.exr'", "pixel (1, 1)", "finite and >= 0"});
  px[5] = Color(1.0f, std::nanf(""), 1.0f);
  image("nan.exr", 4, 2, px);
  expectEnvError(file("nan.exr"), "filename", {"'nan.exr'", "pixel (1, 1)"});
  px[5] = Color(kInfinity * 1e10f);
  image("inf.exr", 4, 2, px);
  expectEnvError(file("inf.exr"), "filename", {"'inf.exr'", "pixel (1, 1)"});
  image("black.exr", 4, 2, std::vector<Color>(8, Color(0.0f)));
  expectEnvError(file("black.exr"), "filename", {"'black.exr'", "black"});
  image("ok.exr", 4, 2, std::vector<Color>(8, Color(1.0f)));
  for (const char* g : {"-2", "-0.5", "11"})
    expectEnvError(file("ok.exr") + "\n<float name=\"gamma\" value=\"" + g + "\"/>", "gamma",
                   {"'gamma'", "'ok.exr'", "(0, 10]"});
  expectEnvError(file("ok.exr") + "\n<float name=\"scale\" value=\"-1\"/>", "scale", {"'scale'"});
  expectEnvError(
      file("ok.exr") + "\n<transform name=\"toWorld\"><scale x=\"1\" y=\"2\"/></transform>",
      "toWorld", {"'toWorld'", "rotation"});
  expectEnvError(file("ok.exr") + "\n<float name=\"intensityScale\" value=\"2\"/>",
                 "intensityScale", {"intensityScale"});
  expectEnvError(file("ok.exr"), "envmap", {"only one environment emitter"},
                 "<emitter type=\"constant\"/>\n");
}

// A diffuse sphere under a uniform envmap and under a constant emitter of the same
// radiance: a convex diffuse object under uniform radiance L shows albedo * L, the
// background L; the two renders agree pixel by pixel within their errors.
TEST_F(EnvmapLoader, RenderMatchesTheConstantEmitter) {
  image("uniform.exr", 16, 8, std::vector<Color>(128, Color(0.35f, 0.5f, 0.7f)));
  const std::string body =
      "<integrator type=\"volpath\"/>\n"
      "<sensor type=\"perspective\"><float name=\"fov\" value=\"45\"/>\n"
      "<transform name=\"toWorld\"><lookat origin=\"0, 0.5, 4\" target=\"0, 0, 0\" "
      "up=\"0, 1, 0\"/></transform>\n"
      "<film type=\"hdrfilm\"><integer name=\"width\" value=\"12\"/>"
      "<integer name=\"height\" value=\"12\"/><rfilter type=\"box\"/></film></sensor>\n"
      "<shape type=\"sphere\"><bsdf type=\"diffuse\">"
      "<rgb name=\"reflectance\" value=\"0.8, 0.5, 0.3\"/></bsdf></shape>\n";
  auto envmap = loadScene(scene(body + "<emitter type=\"envmap\">" + file("uniform.exr") +
                                    "<float name=\"scale\" value=\"2\"/>"
                                    "<transform name=\"toWorld\"><rotate x=\"1\" angle=\"30\"/>"
                                    "</transform></emitter>",
                                "envmap.xml"));
  auto constant = loadScene(scene(
      body + "<emitter type=\"constant\"><rgb name=\"radiance\" value=\"0.7, 1, 1.4\"/></emitter>",
      "constant.xml"));
  const int spp = 128;
  auto render = [&](const Scene& s) {
    auto integrator = makeIntegrator(s.integrator);
    return test::renderStats(s, *integrator, spp, 7);
  };
  test::StatImage a = render(*envmap), b = render(*constant);
  int bad = 0;
  double sumDiff[3] = {0, 0, 0}, sumVar[3] = {0, 0, 0};
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double d = a.at(x, y).mean[c] - b.at(x, y).mean[c];
        double var = double(a.at(x, y).stdErr[c]) * a.at(x, y).stdErr[c] +
                     double(b.at(x, y).stdErr[c]) * b.at(x, y).stdErr[c];
        if (std::abs(d) > 5.5 * std::sqrt(var) + 1e-4 && bad++ < 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": envmap "
                        << a.at(x, y).mean[c] << ", constant " << b.at(x, y).mean[c];
        sumDiff[c] += d;
        sumVar[c] += var;
      }
  EXPECT_EQ(bad, 0);
  for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(sumDiff[c]), 4 * std::sqrt(sumVar[c]) + 1e-4);
  // The centre pixel sees the sphere (albedo times L), a corner the background (L).
  const Color L(0.7f, 1.0f, 1.4f), albedo(0.8f, 0.5f, 0.3f);
  for (int c = 0; c < 3; ++c) {
    const auto& centre = a.at(6, 6);
    EXPECT_NEAR(centre.mean[c], albedo[c] * L[c], 5.5 * centre.stdErr[c] + 1e-4) << c;
    EXPECT_NEAR(a.at(0, 0).mean[c], L[c], 1e-4) << c;
  }
}

}  // namespace
}  // namespace haze
