// Every kind of bad scene input is an InputError "FILE:LINE: ..." at the offending
// line, naming the offending thing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "loader_fixture.h"

namespace haze {
namespace {

using test::LoaderTest;
namespace fs = std::filesystem;

// --- structure: XML, elements, ids, substitution, includes ---

TEST_F(LoaderTest, MalformedXml) {
  std::string path =
      write("bad.xml", "<scene version=\"0.6.0\">\n  <shape type=\"obj\">\n</scene>\n");
  expectError(path, 3, {"malformed XML"});
}

TEST_F(LoaderTest, UnknownElement) {
  expectBodyError("  <shap type=\"cube\"/>", "<shap", {"unknown element <shap>", "'shape'"});
  expectBodyError("<shape type=\"cube\">\n  <flot name=\"x\" value=\"1\"/>\n</shape>", "<flot",
                  {"<flot>", "'float'"});
  expectBodyError(
      "<shape type=\"cube\"><transform name=\"toWorld\">\n<rotat angle=\"3\"/></transform></shape>",
      "<rotat", {"<rotat>", "'rotate'"});
}

TEST_F(LoaderTest, UnknownAndUnsupportedPluginTypes) {
  expectBodyError("<bsdf type=\"difuse\"/>", "difuse", {"unknown bsdf type 'difuse'", "'diffuse'"});
  expectBodyError("<bsdf type=\"roughcoating\"/>", "rough",
                  {"unsupported bsdf type 'roughcoating'", "roughconductor"});
  expectBodyError("<shape type=\"heightfield\"/>", "heightfield", {"unsupported shape type"});
  expectBodyError("<sensor type=\"telecentric\"/>", "telecentric", {"unsupported sensor type"});
  expectBodyError("<emitter type=\"sunsky\"/>", "sunsky", {"unsupported emitter type"});
  expectBodyError("<medium type=\"heterogeneous\"/>", "hetero",
                  {"needs a volume named \"density\""});
  expectBodyError("<medium type=\"heterogeneous\">\n<volume type=\"hgridvolume\"/></medium>",
                  "hgrid", {"unsupported volume type"});
  expectBodyError("<medium type=\"homogeneous\">\n<phase type=\"rayleigh\"/></medium>", "rayleigh",
                  {"unsupported phase type"});
  expectBodyError(
      "<bsdf type=\"diffuse\">\n<texture type=\"gridtexture\" name=\"reflectance\"/></bsdf>",
      "<texture", {"unsupported texture type 'gridtexture'"});
}

// With --strict; without, the same names are warnings (mitsuba_compat_test.cpp).
TEST_F(LoaderTest, UnknownParameterWithSuggestion) {
  expectBodyError("<shape type=\"sphere\">\n  <float name=\"radus\" value=\"2\"/>\n</shape>",
                  "radus", {"unknown parameter 'radus'", "'radius'"}, {true});
  expectBodyError("<emitter type=\"spot\">\n<float name=\"cutoffangle\" value=\"2\"/></emitter>",
                  "cutoffangle", {"'cutoffangle'", "'cutoffAngle'"}, {true});
}

TEST_F(LoaderTest, WrongValueType) {
  expectBodyError("<sensor type=\"perspective\">\n  <string name=\"fov\" value=\"45\"/>\n</sensor>",
                  "name=\"fov\"", {"'fov'", "must be a float"});
  expectBodyError("<shape type=\"cube\">\n<integer name=\"flipNormals\" value=\"1\"/></shape>",
                  "flipNormals", {"'flipNormals'", "boolean"});
  expectBodyError("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"4five\"/></sensor>",
                  "4five", {"'4five' is not a number"});
  expectBodyError(
      "<sampler type=\"independent\">\n<integer name=\"sampleCount\" value=\"4.5\"/></sampler>",
      "4.5", {"not an integer"});
  expectBodyError("<shape type=\"cube\">\n<boolean name=\"flipNormals\" value=\"yes\"/></shape>",
                  "yes", {"not a boolean"});
}

TEST_F(LoaderTest, MissingRequiredValue) {
  expectBodyError("<shape type=\"rectangle\">\n  <emitter type=\"area\"/>\n</shape>", "<emitter",
                  {"'radiance'", "is required"});
  expectBodyError("<shape type=\"cube\">\n<float name=\"x\"/></shape>", "<float",
                  {"<float> needs a 'value' attribute"});
  expectBodyError("<shape type=\"obj\"/>", "<shape", {"'filename'", "is required"});
  expectBodyError(
      "<medium type=\"homogeneous\" id=\"m\">\n<rgb name=\"sigmaS\" value=\"1\"/></medium>",
      "<medium", {"needs sigmaS and sigmaA, or sigmaT and albedo"});
  expectBodyError(
      "<shape type=\"cube\"><transform name=\"toWorld\">\n<rotate x=\"1\"/></transform></shape>",
      "<rotate", {"'angle'"});
}

TEST_F(LoaderTest, NonFiniteAndNegativeValues) {
  expectBodyError(
      "<medium type=\"homogeneous\">\n<rgb name=\"sigmaS\" value=\"nan, 1, 1\"/>\n"
      "<rgb name=\"sigmaA\" value=\"1\"/></medium>",
      "nan", {"'nan' is not a finite number"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/>\n"
      "<float name=\"sigmaA\" value=\"inf\"/></medium>",
      "inf", {"'inf'", "finite"});
  expectBodyError("<emitter type=\"point\">\n<float name=\"intensity\" value=\"1e400\"/></emitter>",
                  "1e400", {"'1e400'", "finite"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/>\n"
      "<rgb name=\"sigmaA\" value=\"1, -1, 1\"/></medium>",
      "-1", {"'sigmaA'", "must not be negative"});
  expectBodyError(
      "<shape type=\"cube\"><emitter type=\"area\">\n"
      "<rgb name=\"radiance\" value=\"-3\"/></emitter></shape>",
      "-3", {"'radiance'", "must not be negative"});
  expectBodyError("<emitter type=\"spot\">\n<spectrum name=\"intensity\" value=\"-2\"/></emitter>",
                  "-2", {"'intensity'", "negative"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaT\" value=\"1\"/>\n"
      "<float name=\"albedo\" value=\"1.5\"/></medium>",
      "1.5", {"'albedo'", "[0, 1]"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/>\n"
      "<float name=\"albedo\" value=\"0.5\"/></medium>",
      "albedo", {"'albedo'", "cannot be mixed"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<float name=\"sigmaS\" value=\"1\"/><float name=\"sigmaA\" "
      "value=\"1\"/>\n"
      "<float name=\"scale\" value=\"-1\"/></medium>",
      "scale", {"'scale'"});
  expectBodyError(
      "<medium type=\"homogeneous\">\n<string name=\"material\" value=\"Ketchup\"/></medium>",
      "Ketchup", {"named medium materials are not supported"});
  expectBodyError(
      "<medium type=\"homogeneous\"><float name=\"sigmaT\" value=\"1\"/><float name=\"albedo\" "
      "value=\"1\"/>\n"
      "<phase type=\"hg\"><float name=\"g\" value=\"1\"/></phase></medium>",
      "name=\"g\"", {"'g'", "(-1, 1)"});
  expectBodyError(
      "<bsdf type=\"diffuse\">\n<rgb name=\"reflectance\" value=\"0.5, 1.2, 0.5\"/></bsdf>", "1.2",
      {"'reflectance'", "[0, 1]"});
  expectBodyError(
      "<bsdf type=\"diffuse\">\n<spectrum name=\"reflectance\" value=\"700:0.1, 400:0.2\"/></bsdf>",
      "700:", {"reflectance", "wavelengths must increase"});
}

TEST_F(LoaderTest, IorMustBePositive) {
  expectBodyError("<bsdf type=\"dielectric\">\n<float name=\"intIOR\" value=\"0\"/></bsdf>",
                  "intIOR", {"'intIOR'", "must be positive"});
  expectBodyError("<bsdf type=\"plastic\">\n<string name=\"extIOR\" value=\"-1.3\"/></bsdf>",
                  "extIOR", {"'extIOR'", "must be positive"});
  expectBodyError("<bsdf type=\"dielectric\">\n<string name=\"intIOR\" value=\"diamont\"/></bsdf>",
                  "diamont", {"'intIOR'", "'diamond'"});
  expectBodyError("<bsdf type=\"conductor\">\n<string name=\"material\" value=\"Cuu\"/></bsdf>",
                  "Cuu", {"'material'", "'Cu'"});
}

TEST_F(LoaderTest, FieldOfViewRange) {
  for (const char* fov : {"0", "180", "-10", "200"})
    expectBodyError(fmt::format("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"{}\"/>"
                                "</sensor>",
                                fov),
                    "name=\"fov\"", {"'fov'", "(0, 180)"});
  expectBodyError(
      "<sensor type=\"perspective\">\n<float name=\"fov\" value=\"30\"/>\n"
      "<string name=\"fovAxis\" value=\"z\"/></sensor>",
      "fovAxis", {"'fovAxis'", "diagonal"});
  expectBodyError("<sensor type=\"perspective\">\n<float name=\"nearClip\" value=\"0\"/></sensor>",
                  "nearClip", {"'nearClip'"});
  expectBodyError(
      "<sensor type=\"perspective\">\n<float name=\"farClip\" value=\"0.001\"/></sensor>",
      "farClip", {"'farClip'", "nearClip"});
  expectBodyError(
      "<sensor type=\"perspective\"><transform name=\"toWorld\">\n<scale "
      "value=\"2\"/></transform></sensor>",
      "<transform", {"'toWorld'", "scale"});
}

TEST_F(LoaderTest, FilmSize) {
  expectBodyError(
      "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
      "<integer name=\"width\" value=\"0\"/></film></sensor>",
      "width", {"'width'", "absurd film size"});
  expectBodyError(
      "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
      "<integer name=\"height\" value=\"100000\"/></film></sensor>",
      "height", {"'height'", "absurd film size"});
  expectBodyError(
      "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n"
      "<integer name=\"width\" value=\"16384\"/>\n<integer name=\"height\" value=\"16384\"/>"
      "</film></sensor>",
      "name=\"height\"", {"absurd film size"});
}

TEST_F(LoaderTest, References) {
  expectBodyError(
      "<shape type=\"cube\">\n  <ref id=\"whte\"/>\n</shape>\n<bsdf type=\"diffuse\" "
      "id=\"white\"/>",
      "whte", {"unknown id 'whte'"});
  expectBodyError(
      "<bsdf type=\"diffuse\" id=\"white\"/>\n<shape type=\"cube\">\n  <ref "
      "id=\"wite\"/>\n</shape>",
      "wite", {"unknown id 'wite'", "'white'"});
  std::string path = scene(
      "<bsdf type=\"diffuse\" id=\"a\"/>\n<medium type=\"homogeneous\" id=\"a\">\n"
      "<float name=\"sigmaS\" value=\"1\"/><float name=\"sigmaA\" value=\"1\"/></medium>");
  expectError(path, lineOf("<medium"),
              {"duplicate id 'a'", fmt::format("{}:{}", path, lineOf("<bsdf"))});
  expectBodyError(
      "<bsdf type=\"diffuse\" id=\"white\"/>\n<sensor type=\"perspective\">\n  <ref "
      "id=\"white\"/>\n</sensor>",
      "<ref", {"cannot contain", "white"});
  expectBodyError(
      "<medium type=\"homogeneous\" id=\"m\"><float name=\"sigmaS\" value=\"1\"/>"
      "<float name=\"sigmaA\" value=\"1\"/></medium>\n<shape type=\"cube\">\n<ref "
      "id=\"m\"/></shape>",
      "<ref", {"name=\"interior\""});
}

TEST_F(LoaderTest, DegenerateLookAt) {
  expectBodyError(
      "<sensor type=\"perspective\"><transform name=\"toWorld\">\n"
      "<lookat origin=\"1, 2, 3\" target=\"1, 2, 3\" up=\"0, 1, 0\"/></transform></sensor>",
      "<lookat", {"origin and target are the same point"});
  expectBodyError(
      "<sensor type=\"perspective\"><transform name=\"toWorld\">\n"
      "<lookat origin=\"0, 0, 0\" target=\"0, 5, 0\" up=\"0, 1, 0\"/></transform></sensor>",
      "<lookat", {"up", "parallel to the view direction"});
  expectBodyError(
      "<shape type=\"cube\"><transform name=\"toWorld\">\n<scale x=\"0\"/></transform></shape>",
      "<transform", {"singular"});
  expectBodyError(
      "<shape type=\"sphere\"><transform name=\"toWorld\">\n<scale x=\"2\"/></transform></shape>",
      "<transform", {"'toWorld'", "similarity"});
}

TEST_F(LoaderTest, Substitution) {
  std::string path =
      scene("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"$fov\"/></sensor>");
  expectError(path, lineOf("$fov"), {"undefined parameter $fov", "-D fov="});
  auto s = loadScene(path, {{"fov", "30"}});
  EXPECT_TRUE(s->camera);
  expectError(path, lineOf("$fov"), {"'abc' is not a number"}, {{"fov", "abc"}});
}

TEST_F(LoaderTest, IncludeLoop) {
  std::string a =
      write("a.xml", "<scene version=\"0.6.0\">\n  <include filename=\"sub/b.xml\"/>\n</scene>\n");
  std::string b = write(
      "sub/b.xml", "<scene version=\"0.6.0\">\n\n  <include filename=\"../a.xml\"/>\n</scene>\n");
  // Loading a: b's line 3 includes a again.
  expectError(a, 3, {"include loop", "a.xml"}, {}, b);
  // A file including itself.
  std::string self =
      write("self.xml", "<scene version=\"0.6.0\">\n<include filename=\"self.xml\"/>\n</scene>\n");
  expectError(self, 2, {"include loop", "self.xml"});
}

TEST_F(LoaderTest, IncludeMissingAndMalformed) {
  std::string path = scene("<include filename=\"missing.xml\"/>");
  expectError(path, lineOf("<include"), {"'missing.xml' not found"});
  std::string inc =
      write("inc.xml", "<scene version=\"0.6.0\">\n<bsdf type=\"diffuse\">\n</scene>");
  path = scene("<include filename=\"inc.xml\"/>");
  expectError(path, 3, {"malformed XML"}, {}, inc);
}

TEST_F(LoaderTest, StructuralErrors) {
  expectBodyError(
      "<integrator type=\"volpath\">\n<integrator type=\"path\"/>\n"
      "<integrator type=\"bdpt\"/></integrator>",
      "bdpt", {"more than one <integrator>"});
  expectBodyError("<emitter type=\"area\">\n<rgb name=\"radiance\" value=\"1\"/></emitter>",
                  "<emitter", {"area emitters must be nested in a shape"});
  expectBodyError("<shape type=\"cube\">\n<emitter type=\"point\"/></shape>", "<emitter",
                  {"only area emitters"});
  expectBodyError("<emitter type=\"constant\"/>\n<emitter type=\"constant\" id=\"two\"/>", "two",
                  {"only one environment"});
  expectBodyError("<sensor type=\"perspective\"/>\n<sensor type=\"perspective\" id=\"two\"/>",
                  "two", {"more than one <sensor>"});
  expectBodyError(
      "<shape type=\"cube\">\n<bsdf type=\"null\"/>\n<emitter type=\"area\">"
      "<rgb name=\"radiance\" value=\"1\"/></emitter></shape>",
      "null", {"cannot have a null bsdf"});
  expectBodyError("<bsdf type=\"twosided\"/>", "twosided", {"exactly one bsdf"});
  expectBodyError(
      "<shape type=\"cube\">\n<bsdf type=\"diffuse\"/>\n<bsdf type=\"diffuse\" "
      "id=\"two\"/></shape>",
      "two", {"more than one <bsdf>"});
  expectBodyError("<shape type=\"cube\" nam=\"x\"/>", "<shape",
                  {"unknown attribute 'nam'", "'name'"});
  expectBodyError("<emitter type=\"point\">\n<point name=\"position\" value=\"1, 2\"/></emitter>",
                  "position", {"three numbers"});
  std::string path = write("v4.xml", "<scene version=\"4.0.0\">\n</scene>\n");
  expectError(path, 1, {"scene version 4.0.0", "0.3-0.6, 2 and 3"});
  path = write("root.xml", "<shape type=\"cube\"/>\n");
  expectError(path, 1, {"expected <scene>"});
}

TEST_F(LoaderTest, ShippedTestScenes) {
  std::string dir = std::string(HAZE_SOURCE_DIR) + "/tests/data/";
  auto s = loadScene(dir + "fog_spot.xml");
  ASSERT_TRUE(s->camera);
  EXPECT_NE(s->camera->medium, nullptr);
  EXPECT_EQ(s->lights.size(), 2u);
  EXPECT_NE(s->lights[0]->medium, nullptr);
  s = loadScene(dir + "meshes.xml", {{"mesh", "quad.ply"}});
  EXPECT_EQ(s->shapes.size(), 2u);
  EXPECT_EQ(s->shapes[0].mesh.triangleCount(), 2u);
}

}  // namespace
}  // namespace haze
