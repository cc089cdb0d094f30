// Textures (scene/texture.h, io/plugin_textures.cpp): Mitsuba's checkerboard rule, bitmap
// lookups (bilinear, nearest, every wrap mode, the uv mapping), gamma, the loader's
// nesting, references and range checks, and a textured floor rendered under a constant
// environment, where a diffuse surface's radiance is its albedo.
#include "scene/texture.h"

#include <gtest/gtest.h>

#include <cmath>

#include "integrators/render.h"
#include "integrators/volpath.h"
#include "io/image_io.h"
#include "loader_fixture.h"
#include "scene/bsdf.h"

namespace haze {
namespace {

using test::LoaderTest;

TEST(Texture, CheckerboardFollowsMitsubasRule) {
  CheckerboardTexture t(Color(0.4f), Color(0.2f), {});
  // color0 where int(2u) and int(2v) have the same parity.
  EXPECT_EQ(t.eval({0.1f, 0.1f}).g, 0.4f);
  EXPECT_EQ(t.eval({0.6f, 0.1f}).g, 0.2f);
  EXPECT_EQ(t.eval({0.1f, 0.7f}).g, 0.2f);
  EXPECT_EQ(t.eval({0.6f, 0.7f}).g, 0.4f);
  EXPECT_EQ(t.eval({1.2f, 0.2f}).g, 0.4f);  // period 1
  // Truncation toward zero: (-0.25, 0.1) falls in the same cell as (0.25, 0.1).
  EXPECT_EQ(t.eval({-0.25f, 0.1f}).g, 0.4f);
  CheckerboardTexture scaled(Color(1.0f), Color(0.0f), UVTransform::scaleOffset(2, 2, 0, 0));
  EXPECT_EQ(scaled.eval({0.3f, 0.1f}).g, 0.0f);  // 2u = 0.6: the second column
  EXPECT_EQ(t.minimum(), 0.2f);
  EXPECT_EQ(t.maximum(), 0.4f);
  EXPECT_NEAR(t.average().g, 0.3f, 1e-7);
}

BitmapTexture ramp(BitmapTexture::Wrap wrap, bool nearest) {
  // 4 x 2 texels: value = x + 10 y.
  std::vector<Color> px;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) px.emplace_back(float(x + 10 * y));
  return BitmapTexture(4, 2, px, wrap, wrap, nearest, {}, "ramp");
}

TEST(Texture, BitmapLookupsAndWrapModes) {
  using W = BitmapTexture::Wrap;
  BitmapTexture b = ramp(W::Clamp, false);
  // Texel centres at ((i + 0.5) / 4, (j + 0.5) / 2); row 0 at v = 0.
  EXPECT_NEAR(b.eval({0.125f, 0.25f}).g, 0.0f, 1e-5);
  EXPECT_NEAR(b.eval({0.875f, 0.75f}).g, 13.0f, 1e-5);
  // Halfway between texels 1 and 2 of row 0, and a quarter of the way to row 1.
  EXPECT_NEAR(b.eval({0.5f, 0.375f}).g, 1.5f + 2.5f, 1e-4);
  // Clamp holds the edge; repeat wraps to the other side; mirror reflects; zero / one.
  EXPECT_NEAR(b.eval({-0.5f, 0.25f}).g, 0.0f, 1e-5);
  EXPECT_NEAR(ramp(W::Repeat, false).eval({1.125f, 0.25f}).g, 0.0f, 1e-5);
  EXPECT_NEAR(ramp(W::Repeat, false).eval({1.0f, 0.25f}).g, 1.5f, 1e-5);  // texels 3 and 0
  EXPECT_NEAR(ramp(W::Mirror, false).eval({1.125f, 0.25f}).g, 3.0f, 1e-5);
  EXPECT_NEAR(ramp(W::Zero, false).eval({-0.125f, 0.25f}).g, 0.0f, 1e-5);
  EXPECT_NEAR(ramp(W::One, false).eval({-0.125f, 0.25f}).g, 1.0f, 1e-5);
  // Nearest: the texel containing the point.
  EXPECT_EQ(ramp(W::Clamp, true).eval({0.49f, 0.6f}).g, 11.0f);
  EXPECT_EQ(b.minimum(), 0.0f);
  EXPECT_EQ(b.maximum(), 13.0f);
  EXPECT_NEAR(b.average().g, 6.5f, 1e-6);
  ScaleTexture s(std::make_shared<BitmapTexture>(b), Color(2.0f, 1.0f, 0.5f));
  EXPECT_NEAR(s.eval({0.875f, 0.75f}).r, 26.0f, 1e-4);
  EXPECT_EQ(s.maximum(), 26.0f);
  EXPECT_EQ(s.minimum(), 0.0f);
}

TEST(Texture, TexturedDiffuseEvaluatesAtTheHitsUv) {
  auto t = std::make_shared<CheckerboardTexture>(Color(0.8f), Color(0.1f), UVTransform{});
  DiffuseBSDF d{SpectrumParam(t)};
  Vec3 w(0, 0, 1);
  EXPECT_NEAR(d.eval(w, w, {TransportMode::Radiance, kAllLobes, {0.1f, 0.1f}}).g, 0.8f / kPi, 1e-6);
  EXPECT_NEAR(d.eval(w, w, {TransportMode::Radiance, kAllLobes, {0.6f, 0.1f}}).g, 0.1f / kPi, 1e-6);
  BSDFSample s;
  ASSERT_TRUE(
      d.sample(w, {0.3f, 0.3f}, 0.5f, {TransportMode::Radiance, kAllLobes, {0.6f, 0.1f}}, s));
  EXPECT_NEAR(s.weight.g, 0.1f, 1e-6);
}

// A floor rectangle seen from above under a constant environment of radiance 1: a
// diffuse surface (nothing else in the scene) reflects exactly its albedo.
std::string floorScene(const std::string& bsdf) {
  return R"(<sensor type="orthographic">
  <transform name="toWorld"><scale x="1" y="1" z="1"/>
    <lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
  <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
    <rfilter type="box"/></film>
</sensor>
<emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
<shape type="rectangle">)" +
         bsdf + "</shape>";
}

TEST_F(LoaderTest, TexturedFloorRendersItsAlbedo) {
  // A 2 x 2 bitmap written as EXR (linear): texel (x, y) = 0.2 + 0.2 x + 0.4 y.
  Image img;
  img.width = img.height = 2;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) img.pixels.emplace_back(0.2f + 0.2f * x + 0.4f * y);
  writeImage((dir_ / "albedo.exr").string(), img);
  for (const char* filter : {"nearest", "bilinear"}) {
    auto sc = loadScene(scene(floorScene(fmt::format(R"(<bsdf type="diffuse">
  <texture type="bitmap" name="reflectance">
    <string name="filename" value="albedo.exr"/>
    <string name="filterType" value="{}"/>
    <string name="wrapMode" value="clamp"/>
  </texture></bsdf>)",
                                                     filter))),
                        {});
    Properties vp("integrator", "volpath", {});
    VolPathIntegrator volpath(vp);
    Image out = render(*sc, volpath, 4096, 1);  // noise about 0.005 per pixel
    // The orthographic view's pixel (px, py) sees uv ((px + 0.5) / 8, ...) up to the
    // rectangle's orientation: compare against the texture at the pixel's hit.
    int bad = 0;
    for (int py = 0; py < 8; ++py)
      for (int px = 0; px < 8; ++px) {
        SurfaceHit hit;
        Ray r = sc->camera->generateRay({px + 0.5f, py + 0.5f});
        ASSERT_TRUE(sc->intersect(r, hit));
        float want = 0.2f + 0.2f * (hit.uv.x > 0.5f) + 0.4f * (hit.uv.y > 0.5f);
        if (std::string(filter) == "nearest" && std::abs(out.at(px, py).g - want) > 0.02f) ++bad;
        float lo = 0.2f, hi = 1.0f;
        if (out.at(px, py).g < lo - 0.02f || out.at(px, py).g > hi + 0.02f) ++bad;
      }
    EXPECT_EQ(bad, 0) << filter;
  }
}

TEST_F(LoaderTest, TexturesByReferenceAndCheckerboards) {
  auto s = loadScene(scene(R"(<texture type="checkerboard" id="checks">
  <rgb name="color0" value="0.9, 0.8, 0.7"/><float name="uscale" value="4"/>
</texture>
<bsdf type="roughplastic" id="p"><ref name="diffuseReflectance" id="checks"/></bsdf>
<bsdf type="diffuse" id="d"><texture type="scale" name="reflectance">
  <float name="scale" value="0.5"/><ref id="checks"/></texture></bsdf>
<bsdf type="conductor" id="c"><ref name="specularReflectance" id="checks"/></bsdf>)"),
                     {});
  ASSERT_EQ(s->bsdfs.size(), 3u);
  EXPECT_NE(s->bsdfs[0]->describe().find("checkerboard"), std::string::npos);
  EXPECT_NE(s->bsdfs[1]->describe().find("scale"), std::string::npos);
}

TEST_F(LoaderTest, TexturedRoughness) {
  // A checkerboard of roughness 0.05 and 0.5 on a rough conductor: the sharp cells
  // reflect a mirror-direction pair far more strongly.
  auto s = loadScene(scene(R"(<bsdf type="roughconductor">
  <string name="material" value="none"/>
  <texture type="checkerboard" name="alpha">
    <float name="color0" value="0.05"/><float name="color1" value="0.5"/>
  </texture></bsdf>)"),
                     {});
  Vec3 wo = normalize(Vec3(0.3f, 0, 1)), wi = normalize(Vec3(-0.3f, 0, 1));
  float sharp = s->bsdfs[0]->eval(wo, wi, {TransportMode::Radiance, kAllLobes, {0.1f, 0.1f}}).g;
  float rough = s->bsdfs[0]->eval(wo, wi, {TransportMode::Radiance, kAllLobes, {0.6f, 0.1f}}).g;
  EXPECT_GT(sharp, 20 * rough);
  expectBodyError(R"(<bsdf type="roughplastic">
<texture type="checkerboard" name="alpha"/></bsdf>)",
                  "<bsdf", {"'alpha' cannot be a texture"});
}

TEST_F(LoaderTest, BadTextures) {
  expectBodyError(R"(<bsdf type="diffuse">
<texture type="bitmap" name="reflectance"><string name="filename" value="nope.png"/></texture>
</bsdf>)",
                  "nope.png", {"texture file 'nope.png' not found"});
  // Albedos must stay in [0, 1], also as textures.
  expectBodyError(R"(<bsdf type="diffuse">
<texture type="checkerboard" name="reflectance"><float name="color0" value="1.5"/></texture>
</bsdf>)",
                  "<texture", {"'reflectance' must be in [0, 1]", "1.5"});
  expectBodyError(R"(<bsdf type="diffuse"><rgb name="reflectance" value="0.5"/>
<texture type="checkerboard" name="reflectance"/></bsdf>)",
                  "<texture", {"given as a value and as a texture"});
  expectBodyError(
      R"(<texture type="checkerboard" id="t"><float name="color1" value="-1"/></texture>)",
      "color1", {"color1"});
  expectBodyError(R"(<texture type="scale" id="t"><float name="scale" value="2"/></texture>)",
                  "<texture", {"scales exactly one texture"});
  // A bitmap with a negative texel.
  Image img;
  img.width = img.height = 1;
  img.pixels = {Color(-0.5f)};
  writeImage((dir_ / "neg.exr").string(), img);
  expectBodyError(R"(<texture type="bitmap" id="t">
<string name="filename" value="neg.exr"/></texture>)",
                  "neg.exr", {"neg.exr", "texels must be finite and >= 0"});
}

TEST_F(LoaderTest, BitmapGammaAndChannel) {
  // An 8-bit PNG is sRGB unless told otherwise; gamma 1 reads it as linear; raw too.
  Image img;
  img.width = 1;
  img.height = 1;
  img.pixels = {Color(0.5f, 0.25f, 0.0f)};  // linear values, written sRGB-encoded
  writeImage((dir_ / "t.png").string(), img);
  auto read = [&](const std::string& extra) {
    auto s = loadScene(scene(R"(<bsdf type="diffuse"><texture type="bitmap" name="reflectance">
  <string name="filename" value="t.png"/>)" +
                             extra + "</texture></bsdf>"),
                       {});
    Vec3 w(0, 0, 1);
    return s->bsdfs[0]->eval(w, w, {TransportMode::Radiance, kAllLobes, {0.5f, 0.5f}}) * kPi;
  };
  Color lin = read("");
  EXPECT_NEAR(lin.r, 0.5f, 0.01f);
  EXPECT_NEAR(lin.g, 0.25f, 0.01f);
  Color raw = read(R"(<float name="gamma" value="1"/>)");
  EXPECT_GT(raw.r, 0.7f);  // the sRGB code value of 0.5 is about 0.735
  Color g = read(R"(<string name="channel" value="g"/>)");
  EXPECT_NEAR(g.r, 0.25f, 0.01f);
  EXPECT_NEAR(g.b, 0.25f, 0.01f);
}

}  // namespace
}  // namespace haze
