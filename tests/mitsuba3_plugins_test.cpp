// The Mitsuba 3 plugins and rules real files use, as the loader reads them: principled
// and principledthin (their parameters, defaults, textures and errors), blendbsdf, grids
// sampled at their cells' centres with wrap modes, a homogeneous medium whose albedo is a
// volume, has_spectral_extinction, messages in the file's spelling.
#include <gtest/gtest.h>

#include "io/vol_io.h"
#include "loader_fixture.h"

namespace haze {
namespace {

using test::LoaderTest;

std::string mitsuba3Scene(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<scene version=\"3.0.0\">\n" + body + "\n</scene>\n";
}

class Mitsuba3LoaderTest : public LoaderTest {
 protected:
  // Loading a Mitsuba 3 scene of `body` fails at the line of `marker`, naming the needles.
  void expectAt(const std::string& body, const std::string& marker,
                const std::vector<std::string>& needles) {
    std::string text = mitsuba3Scene(body);
    expectError(write("bad.xml", text), lineIn(text, marker), needles);
  }
};

TEST_F(LoaderTest, PrincipledLoadsWithMitsuba3Defaults) {
  auto s = loadScene(write("p.xml", mitsuba3Scene(R"(
  <bsdf type="principled" id="a"/>
  <bsdf type="principled" id="b">
    <rgb name="base_color" value="0.8, 0.2, 0.1"/>
    <float name="metallic" value="0.3"/>
    <float name="eta" value="1.33"/>
    <texture type="checkerboard" name="roughness">
      <rgb name="color0" value="0.2"/><rgb name="color1" value="0.6"/>
    </texture>
    <float name="clearcoat" value="0.5"/>
    <float name="main_specular_sampling_rate" value="2"/>
  </bsdf>
  <bsdf type="principledthin" id="c">
    <float name="diff_trans" value="1.5"/>
    <float name="eta" value="1.2"/>
  </bsdf>
  <shape type="sphere"><ref id="a"/></shape>
  <shape type="sphere"><ref id="b"/></shape>
  <shape type="sphere"><ref id="c"/></shape>)")));
  ASSERT_EQ(s->bsdfs.size(), 3u);
  // specular 0.5 (the default) is the index 1.5.
  EXPECT_NE(s->bsdfs[0]->describe().find("principled base_color=(0.5, 0.5, 0.5) eta=1.5"),
            std::string::npos)
      << s->bsdfs[0]->describe();
  EXPECT_NE(s->bsdfs[1]->describe().find("eta=1.33"), std::string::npos);
  EXPECT_NE(s->bsdfs[2]->describe().find("principledthin"), std::string::npos);
  // specular 0.08 is R0 = 0.0064: eta = 2 / (1 - 0.08) - 1.
  auto t = loadScene(write("q.xml", mitsuba3Scene(R"(
  <bsdf type="principled"><float name="specular" value="0.08"/></bsdf>)")));
  EXPECT_NE(t->bsdfs[0]->describe().find(fmt::format("eta={}", 2.0f / (1.0f - 0.08f) - 1.0f)),
            std::string::npos)
      << t->bsdfs[0]->describe();
}

TEST_F(Mitsuba3LoaderTest, PrincipledRefusesWhatMitsubaRefuses) {
  expectAt(
      "<bsdf type=\"principled\">\n<float name=\"eta\" value=\"1.4\"/>\n"
      "<float name=\"specular\" value=\"0.3\"/>\n</bsdf>",
      "name=\"specular\"", {"'eta'", "one or the other"});
  expectAt("<bsdf type=\"principled\">\n<float name=\"roughness\" value=\"1.5\"/>\n</bsdf>",
           "name=\"roughness\"", {"roughness", "[0, 1]"});
  expectAt("<bsdf type=\"principledthin\">\n<float name=\"diff_trans\" value=\"2.5\"/>\n</bsdf>",
           "name=\"diff_trans\"", {"diff_trans", "[0, 2]"});
  expectAt(
      "<bsdf type=\"principled\">\n<rgb name=\"base_color\" value=\"0.5, -0.1, 0.5\"/>\n"
      "</bsdf>",
      "name=\"base_color\"", {"base_color", "negative"});
}

// Warnings and errors name a Mitsuba 3 file's parameters as that file spells them.
TEST_F(LoaderTest, Mitsuba3FilesAreAnsweredInTheirSpelling) {
  std::string text = mitsuba3Scene(R"(
  <integrator type="volpath"><integer name="max_dpeth" value="4"/></integrator>
  <emitter type="point"><float name="sampling_weight" value="2"/></emitter>)");
  std::string path = write("w.xml", text);
  std::string err = warningsOfFile(path);
  EXPECT_NE(err.find(fmt::format("{}:{}: <emitter type=\"point\">: parameter 'sampling_weight' is "
                                 "ignored",
                                 path, lineIn(text, "sampling_weight"))),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("'max_dpeth' (did you mean 'max_depth'?)"), std::string::npos) << err;
  EXPECT_EQ(err.find("samplingWeight"), std::string::npos) << err;
  std::string bad =
      mitsuba3Scene("<bsdf type=\"dielectric\">\n<float name=\"int_ior\" value=\"-1\"/>\n</bsdf>");
  expectError(write("bad.xml", bad), lineIn(bad, "int_ior"), {"parameter 'int_ior'", "positive"});
}

TEST_F(Mitsuba3LoaderTest, BlendBsdfTakesTwoBsdfsAndAWeight) {
  auto s = loadScene(write("b.xml", mitsuba3Scene(R"(
  <bsdf type="blendbsdf" id="b">
    <float name="weight" value="0.25"/>
    <bsdf type="diffuse"/>
    <bsdf type="conductor"/>
  </bsdf>
  <shape type="sphere"><ref id="b"/></shape>)")));
  EXPECT_NE(s->bsdfs.back()->describe().find("blendbsdf weight="), std::string::npos);
  expectAt("<bsdf type=\"blendbsdf\">\n<bsdf type=\"diffuse\"/>\n<bsdf type=\"diffuse\"/>\n</bsdf>",
           "type=\"blendbsdf\"", {"needs a 'weight'"});
  expectAt(
      "<bsdf type=\"blendbsdf\">\n<float name=\"weight\" value=\"0.5\"/>\n"
      "<bsdf type=\"diffuse\"/>\n</bsdf>",
      "type=\"blendbsdf\"", {"exactly two bsdfs (found 1)"});
  expectAt(
      "<bsdf type=\"blendbsdf\">\n<float name=\"weight\" value=\"1.5\"/>\n"
      "<bsdf type=\"diffuse\"/>\n<bsdf type=\"diffuse\"/>\n</bsdf>",
      "name=\"weight\"", {"weight", "[0, 1]"});
}

// A 2 x 1 x 1 grid of the values 0 and 1: Mitsuba 3 puts them at the centres of the unit
// cube's two halves (x = 0.25 and 0.75) and wraps lookups past them.
TEST_F(LoaderTest, Mitsuba3GridsSampleCellCentresAndWrap) {
  GridData g;
  g.nx = 2;
  g.ny = g.nz = 1;
  g.box = Bounds3{Vec3(0.0f), Vec3(1.0f)};
  g.values = {0.0f, 1.0f};
  writeVol((dir_ / "a.vol").string(), g);
  auto albedoAt = [&](const std::string& extra, float x) {
    auto s = loadScene(write("g.xml", mitsuba3Scene(fmt::format(R"(
  <medium type="homogeneous">
    <float name="sigma_t" value="2"/>
    <volume type="gridvolume" name="albedo"><string name="filename" value="a.vol"/>{}</volume>
  </medium>)",
                                                                extra))));
    const Medium& m = *s->media.at(0);
    EXPECT_FLOAT_EQ(m.sigmaT({x, 0.5f, 0.5f}).g, 2.0f);  // the extinction stays constant
    return m.sigmaS({x, 0.5f, 0.5f}).g / 2.0f;
  };
  EXPECT_NEAR(albedoAt("", 0.25f), 0.0f, 1e-6f);
  EXPECT_NEAR(albedoAt("", 0.5f), 0.5f, 1e-6f);
  EXPECT_NEAR(albedoAt("", 0.75f), 1.0f, 1e-6f);
  EXPECT_NEAR(albedoAt("", 0.1f), 0.0f, 1e-6f);  // clamp: the outer value
  EXPECT_NEAR(albedoAt("", 3.9f), 1.0f, 1e-6f);
  const std::string repeat = "<string name=\"wrap_mode\" value=\"repeat\"/>";
  EXPECT_NEAR(albedoAt(repeat, 0.1f), 0.3f, 1e-5f);   // between the last value and the first
  EXPECT_NEAR(albedoAt(repeat, 2.25f), 0.0f, 1e-5f);  // the grid tiles space
  const std::string mirror = "<string name=\"wrap_mode\" value=\"mirror\"/>";
  EXPECT_NEAR(albedoAt(mirror, 1.1f), 1.0f, 1e-5f);
  EXPECT_NEAR(albedoAt(mirror, 1.5f), 0.5f, 1e-5f);
  const std::string nearest = "<string name=\"filter_type\" value=\"nearest\"/>";
  EXPECT_NEAR(albedoAt(nearest, 0.55f), 1.0f, 1e-6f);
  EXPECT_NEAR(albedoAt(nearest, 0.45f), 0.0f, 1e-6f);
}

TEST_F(LoaderTest, HomogeneousMediumTakesConstantVolumesAndTheExtinctionHint) {
  auto s = loadScene(write("c.xml", mitsuba3Scene(R"(
  <medium type="homogeneous">
    <volume type="constvolume" name="sigma_t"><rgb name="value" value="1, 2, 3"/></volume>
    <volume type="constvolume" name="albedo"><float name="value" value="0.5"/></volume>
  </medium>)")));
  const Medium& m = *s->media.at(0);
  EXPECT_EQ(m.sigmaT({}), Color(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(m.sigmaS({}), Color(0.5f, 1.0f, 1.5f));
  // has_spectral_extinction false promises a grey sigma_t: a warning where it is not.
  auto hint = [&](const char* sigmaT) {
    return warningsOfFile(write("h.xml", mitsuba3Scene(fmt::format(R"(
  <medium type="homogeneous">
    <rgb name="sigma_t" value="{}"/>
    <boolean name="has_spectral_extinction" value="false"/>
  </medium>)",
                                                                   sigmaT))));
  };
  EXPECT_NE(hint("1, 2, 3").find("has_spectral_extinction is false, but sigma_t (1, 2, 3)"),
            std::string::npos);
  EXPECT_EQ(hint("2, 2, 2").find("has_spectral_extinction"), std::string::npos);
  // A spatially varying sigma_t belongs to a heterogeneous medium.
  GridData g;
  g.nx = g.ny = g.nz = 1;
  g.box = Bounds3{Vec3(0.0f), Vec3(1.0f)};
  g.values = {1.0f};
  writeVol((dir_ / "s.vol").string(), g);
  std::string text = mitsuba3Scene(R"(<medium type="homogeneous">
    <volume type="gridvolume" name="sigma_t"><string name="filename" value="s.vol"/></volume>
  </medium>)");
  expectError(write("bad.xml", text), lineIn(text, "name=\"sigma_t\""),
              {"sigma_t", "heterogeneous medium"});
}

// Mitsuba 3 gives every shape without a bsdf a 0.5 diffuse one, a medium's boundary too
// (Mitsuba 0.6 makes that one index-matched): the medium is sealed in, with a warning.
TEST_F(LoaderTest, Mitsuba3BoundaryWithoutABsdfIsDiffuse) {
  const char* body = R"(<medium type="homogeneous" id="m">
    <rgb name="sigma_t" value="1"/><rgb name="albedo" value="0.5"/>
  </medium>
  <shape type="cube"><ref name="interior" id="m"/></shape>
  <shape type="sphere"><bsdf type="null"/><ref name="interior" id="m"/></shape>)";
  std::string path = write("n.xml", mitsuba3Scene(body));
  std::string err = warningsOfFile(path);
  EXPECT_NE(err.find("<shape type=\"cube\"> bounds a medium but has no bsdf"), std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 2) << err;  // + the default camera's
  auto s = loadScene(path);
  ASSERT_EQ(s->shapes.size(), 2u);
  EXPECT_NE(s->shapes[0].bsdf, nullptr);
  EXPECT_EQ(s->shapes[1].bsdf, nullptr);
  // The same file as Mitsuba 0.6 writes it: an index-matched boundary, no warning.
  std::string v06 =
      "<?xml version=\"1.0\"?>\n<scene version=\"0.6.0\">\n" + std::string(body) + "\n</scene>\n";
  v06.replace(v06.find("sigma_t"), 7, "sigmaT");
  EXPECT_EQ(loadScene(write("o.xml", v06))->shapes[0].bsdf, nullptr);
}

}  // namespace
}  // namespace haze
