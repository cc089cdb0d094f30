// The Mitsuba 3 plugins that scenes exported from Blender use, as the loader reads them:
// principled and principledthin (their parameters, defaults, textures and errors).
#include <gtest/gtest.h>

#include "loader_fixture.h"

namespace haze {
namespace {

using test::LoaderTest;

std::string mitsuba3Scene(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<scene version=\"3.0.0\">\n" + body + "\n</scene>\n";
}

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

TEST_F(LoaderTest, PrincipledRefusesWhatMitsubaRefuses) {
  auto expectAt = [&](const std::string& body, const std::string& marker,
                      const std::vector<std::string>& needles) {
    std::string text = mitsuba3Scene(body);
    expectError(write("bad.xml", text), lineIn(text, marker), needles);
  };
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

}  // namespace
}  // namespace haze
