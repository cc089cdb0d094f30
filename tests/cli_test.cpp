// The `haze` command line as a user meets it: bad input gives one line naming the file
// and line and exit status 2 with no image written; good runs are deterministic across
// thread counts, honour --time, and stop cleanly on SIGINT.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "io/image_io.h"
#include "test_files.h"

namespace fs = std::filesystem;

namespace {

using Result = haze::test::RunResult;

fs::path tempDir() {
  static fs::path dir = haze::test::processTempDir("cli_test");
  return dir;
}
using haze::test::slurp;

Result run(const std::string& args) { return haze::test::runHazeBinary(args, tempDir()); }

fs::path writeScene(const std::string& name, const std::string& body) {
  fs::path p = tempDir() / name;
  std::ofstream(p) << body;
  return p;
}

const char* kGoodScene = R"(<scene version="0.6.0">
  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="0.3, 0.25, 0.2"/>
    <rgb name="sigmaA" value="0.05"/>
  </medium>
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="toWorld"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sampleCount" value="4"/></sampler>
    <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="16"/></film>
  </sensor>
  <emitter type="point">
    <point name="position" x="0.5" y="0.5" z="0"/>
    <rgb name="intensity" value="3"/>
    <ref id="fog"/>
  </emitter>
  <shape type="rectangle">
    <transform name="toWorld"><rotate x="1" angle="-90"/><translate y="-1"/></transform>
    <bsdf type="diffuse"/>
  </shape>
</scene>
)";

}  // namespace

// Each case: a scene body with one defect, the line it is on, and a word the message
// must contain.
struct BadCase {
  const char* name;
  const char* body;
  int line;
  const char* mentions;
};

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsTwoWithFileAndLineAndWritesNoImage) {
  const BadCase& c = GetParam();
  fs::path scene = writeScene(std::string(c.name) + ".xml", c.body);
  fs::path out = tempDir() / (std::string(c.name) + ".exr");
  fs::remove(out);
  Result r = run("render " + scene.string() + " -o " + out.string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  std::string prefix = scene.string() + ":" + std::to_string(c.line) + ":";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "stderr: " << r.err << "expected prefix " << prefix;
  EXPECT_NE(r.err.find(c.mentions), std::string::npos) << r.err;
  // One line (warnings aside).
  size_t lines = 0;
  for (char ch : r.err) lines += ch == '\n';
  EXPECT_EQ(lines, 1u) << r.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(tempDir()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BadInput,
    ::testing::Values(
        BadCase{"malformed", "<scene version=\"0.6.0\">\n<shape type=\"cube\">\n</scene>\n", 3,
                "XML"},
        BadCase{"unknown_element", "<scene version=\"0.6.0\">\n<shaep type=\"cube\"/>\n</scene>\n",
                2, "shaep"},
        BadCase{"unknown_type", "<scene version=\"0.6.0\">\n<shape type=\"cubee\"/>\n</scene>\n", 2,
                "cube"},
        BadCase{"negative_sigma",
                "<scene version=\"0.6.0\">\n<medium type=\"homogeneous\">\n<rgb name=\"sigmaS\" "
                "value=\"-1\"/>\n<rgb name=\"sigmaA\" value=\"0.1\"/>\n</medium>\n</scene>\n",
                3, "sigmaS"},
        BadCase{"nan_radiance",
                "<scene version=\"0.6.0\">\n<shape type=\"rectangle\">\n<emitter "
                "type=\"area\">\n<rgb name=\"radiance\" value=\"nan\"/>\n</emitter>\n</shape>\n"
                "</scene>\n",
                4, "radiance"},
        BadCase{"bad_fov",
                "<scene version=\"0.6.0\">\n<sensor type=\"perspective\">\n<float name=\"fov\" "
                "value=\"180\"/>\n</sensor>\n</scene>\n",
                3, "fov"},
        BadCase{"bad_ior",
                "<scene version=\"0.6.0\">\n<bsdf type=\"dielectric\">\n<float name=\"intIOR\" "
                "value=\"-1.5\"/>\n</bsdf>\n</scene>\n",
                3, "intIOR"},
        BadCase{"unknown_ref",
                "<scene version=\"0.6.0\">\n<shape type=\"cube\">\n<ref id=\"nothere\"/>\n"
                "</shape>\n</scene>\n",
                3, "nothere"},
        BadCase{"undefined_var",
                "<scene version=\"0.6.0\">\n<sensor type=\"perspective\">\n<float name=\"fov\" "
                "value=\"$myfov\"/>\n</sensor>\n</scene>\n",
                3, "myfov"},
        BadCase{"zero_film",
                "<scene version=\"0.6.0\">\n<sensor type=\"perspective\">\n<film "
                "type=\"hdrfilm\">\n<integer name=\"width\" value=\"0\"/>\n</film>\n</sensor>\n"
                "</scene>\n",
                4, "width"},
        BadCase{"missing_mesh",
                "<scene version=\"0.6.0\">\n<shape type=\"obj\">\n<string name=\"filename\" "
                "value=\"does_not_exist.obj\"/>\n</shape>\n</scene>\n",
                3, "does_not_exist.obj"},
        BadCase{"photonmapper_estimate",
                "<scene version=\"0.6.0\">\n<integrator type=\"photonmapper\">\n<string "
                "name=\"volumeEstimate\" value=\"marhc\"/>\n</integrator>\n<sensor "
                "type=\"perspective\"/>\n</scene>\n",
                3, "volumeEstimate"},
        BadCase{"photonmapper_negative_photons",
                "<scene version=\"0.6.0\">\n<integrator type=\"photonmapper\">\n<integer "
                "name=\"volumePhotons\" value=\"-5\"/>\n</integrator>\n<sensor "
                "type=\"perspective\"/>\n</scene>\n",
                3, "volumePhotons"},
        BadCase{"photonmapper_nan_radius",
                "<scene version=\"0.6.0\">\n<integrator type=\"photonmapper\">\n<float "
                "name=\"globalLookupRadius\" value=\"nan\"/>\n</integrator>\n<sensor "
                "type=\"perspective\"/>\n</scene>\n",
                3, "globalLookupRadius"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, BadOutputPathsExitTwo) {
  fs::path scene = writeScene("good_out.xml", kGoodScene);
  Result r = run("render " + scene.string() + " -o " + (tempDir() / "x.jpgg").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("extension"), std::string::npos) << r.err;
  r = run("render " + scene.string() + " -o " + (tempDir() / "no_such_dir" / "x.exr").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  r = run("render " + scene.string() + " -o " + (tempDir() / "x.exr").string() + " --spp 0");
  EXPECT_EQ(r.status, 2);
  r = run("render " + scene.string() + " --bogus-flag -o x.exr");
  EXPECT_EQ(r.status, 2);
  r = run("render " + scene.string() + " -o x.exr -D novalue");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("name=value"), std::string::npos) << r.err;
  r = run("render " + (tempDir() / "missing.xml").string() + " -o x.exr");
  EXPECT_EQ(r.status, 2);
  r = run("render " + scene.string() + " -o x.exr --integrator volpathh");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("volpath"), std::string::npos) << r.err;
}

// A parameter haze does not read is a warning with its line and the render goes on;
// --strict (render and info) makes it an error: exit 2, one line, no image.
TEST(Cli, UnknownParametersWarnOrWithStrictFail) {
  std::string body = kGoodScene;
  body.replace(body.find("<bsdf type=\"diffuse\"/>"), 22,
               "<bsdf type=\"diffuse\">\n<rgb name=\"reflectanse\" value=\"0.5\"/></bsdf>");
  fs::path scene = writeScene("unknown_param.xml", body);
  fs::path out = tempDir() / "unknown_param.exr";
  Result r = run("render " + scene.string() + " -o " + out.string() + " --spp 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(r.err.find(scene.string() + ":21: <bsdf type=\"diffuse\">: unknown parameter "
                                        "'reflectanse' (did you mean 'reflectance'?)"),
            std::string::npos)
      << r.err;
  fs::remove(out);
  for (const char* cmd : {"render", "info"}) {
    r = run(std::string(cmd) + " " + scene.string() + " --strict" +
            (std::string(cmd) == "render" ? " -o " + out.string() : ""));
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_EQ(r.err.rfind(scene.string() + ":21: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  r = run("plugins");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("medium homogeneous: supported"), std::string::npos);
}

TEST(Cli, SameImageForAnyThreadCount) {
  fs::path scene = writeScene("det.xml", kGoodScene);
  fs::path a = tempDir() / "det1.exr", b = tempDir() / "det2.exr";
  ASSERT_EQ(
      run("render " + scene.string() + " -o " + a.string() + " --threads 1 --seed 3 -q").status, 0);
  ASSERT_EQ(
      run("render " + scene.string() + " -o " + b.string() + " --threads 2 --seed 3 -q").status, 0);
  haze::Image ia = haze::readImage(a.string()), ib = haze::readImage(b.string());
  ASSERT_EQ(ia.pixels.size(), size_t(24 * 16));
  ASSERT_EQ(ia.pixels.size(), ib.pixels.size());
  double total = 0;
  for (size_t i = 0; i < ia.pixels.size(); ++i) {
    EXPECT_EQ(ia.pixels[i], ib.pixels[i]) << "pixel " << i;
    total += ia.pixels[i].average();
  }
  EXPECT_GT(total, 0.0);
}

TEST(Cli, StatsJsonAndTimeBudget) {
  fs::path scene = writeScene("timed.xml", kGoodScene);
  fs::path out = tempDir() / "timed.exr", stats = tempDir() / "timed.json";
  Result r = run("render " + scene.string() + " -o " + out.string() + " --time 1 --stats " +
                 stats.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  std::string js = slurp(stats);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(js, m, std::regex("\"render_seconds\": ([0-9.e+-]+)")));
  double secs = std::stod(m[1]);
  ASSERT_TRUE(std::regex_search(js, m, std::regex("\"passes\": ([0-9]+)")));
  int passes = std::stoi(m[1]);
  EXPECT_GT(passes, 1);
  // Accurate to a pass: never more than one pass past the budget.
  EXPECT_LE(secs, 1.0 + 2.0 * secs / passes + 0.05) << js;
  EXPECT_GE(secs, 1.0 - 2.0 * secs / passes - 0.05) << js;
  EXPECT_NE(r.err.find("passes"), std::string::npos) << "summary missing: " << r.err;
}

TEST(Cli, PhotonMapperTracesNewPhotonsEachTimedPass) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "sanitizers change the time and memory this test measures";
#endif
  fs::path scene = fs::path(HAZE_SOURCE_DIR) / "scenes" / "smoky-cornell.xml";
  fs::path out = tempDir() / "pm_timed.exr", stats = tempDir() / "pm_timed.json";
  // 4 s: a pass takes 0.5 to 1 s here (more on a loaded machine), so several fit.
  Result r = run("render " + scene.string() + " --integrator photonmapper -D res=16 -D spp=1 -o " +
                 out.string() + " --time 4 --stats " + stats.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::string js = slurp(stats);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(js, m, std::regex("\"passes\": ([0-9]+)")));
  int passes = std::stoi(m[1]);
  EXPECT_GT(passes, 1);
  ASSERT_TRUE(std::regex_search(js, m, std::regex("\"spp\": ([0-9]+)")));
  EXPECT_EQ(std::stoi(m[1]), passes);  // one sample per pixel per pass
  // Every pass traces its own 250000-photon maps: in this box a pass needs about 245000
  // paths (a path stores about one global photon), so the total grows with the passes.
  ASSERT_TRUE(std::regex_search(js, m, std::regex("\"photonPaths\": ([0-9.e+]+)")));
  EXPECT_GE(std::stod(m[1]), 150000.0 * passes);
  ASSERT_TRUE(std::regex_search(js, m, std::regex("\"volumePhotons\": ([0-9.e+]+)")));
  EXPECT_GE(std::stod(m[1]), 250000.0);
  EXPECT_NE(r.err.find("bytesPerPhoton 32"), std::string::npos) << r.err;
}

TEST(Cli, IntegratorParametersFromTheCommandLine) {
  fs::path scene = fs::path(HAZE_SOURCE_DIR) / "scenes" / "smoky-cornell.xml";
  Result r = run("info " + scene.string() +
                 " --integrator photonmapper -P volumePhotons=1234 -P stepSize=0.25 -P "
                 "volumeDirect=sampled -P hideEmitters=true");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line :
       {"volumePhotons = 1234", "stepSize = 0.25", "volumeDirect = sampled", "hideEmitters = true"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " missing in\n" << r.out;
  // Unknown names, wrong types and malformed pairs exit 2 with one line.
  for (const char* bad : {"-P volumePhotonz=5", "-P volumePhotons=many", "-P =3", "-P stepSize"}) {
    r = run("info " + scene.string() + " --integrator photonmapper " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("-P"), std::string::npos) << bad << ": " << r.err;
  }
}

TEST(Cli, SizeReplacesTheFilmsSize) {
  fs::path scene = fs::path(HAZE_SOURCE_DIR) / "scenes" / "smoky-cornell.xml";
  fs::path out = tempDir() / "small.exr";
  Result r = run("render " + scene.string() + " --size 12x7 --spp 1 -q -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  haze::Image img = haze::readImage(out.string());
  EXPECT_EQ(img.width, 12);
  EXPECT_EQ(img.height, 7);
  for (const char* bad : {"12", "0x5", "12x7x", "16385x1", "9000x9000"}) {
    fs::path o = tempDir() / "bad.exr";
    r = run("render " + scene.string() + " --spp 1 -q --size " + bad + " -o " + o.string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--size"), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(o)) << bad;
  }
}

TEST(Cli, SmokeWritesAVolFileOrExitsTwo) {
  fs::path out = tempDir() / "plume.vol";
  Result r = run("smoke " + out.string() + " --res 12 --steps 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(fs::file_size(out), 48u + 4u * 12u * 18u * 12u);
  for (const std::string& bad :
       {"smoke " + (tempDir() / "plume.exr").string(), "smoke " + out.string() + " --res 2",
        "smoke " + (tempDir() / "nodir" / "p.vol").string(), std::string("smoke")}) {
    r = run(bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(tempDir() / "plume.exr"));
}

TEST(Cli, SigintWritesTheFinishedPasses) {
  fs::path scene = writeScene("sigint.xml", kGoodScene);
  fs::path out = tempDir() / "sigint.exr", stats = tempDir() / "sigint.json";
  fs::remove(out);
  auto r = haze::test::interruptHazeBinary({"render", scene.string(), "-o", out.string(), "--time",
                                            "60", "--stats", stats.string(), "-q"},
                                           1500, tempDir() / "sigint.err");
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.status, 0);
  EXPECT_LT(r.waited, 10.0);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(slurp(stats).find("\"interrupted\": true"), std::string::npos);
}

TEST(Cli, InfoListsWhatTheSceneSays) {
  fs::path scene = fs::path(HAZE_SOURCE_DIR) / "scenes" / "smoky-cornell.xml";
  Result r = run("info " + scene.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // The file has 7 walls/boxes, 1 light shape and the smoke volume; one area emitter;
  // one medium with sigmaS 0.42, 0.40, 0.37; a 320x320 film at 64 spp.
  EXPECT_NE(r.out.find("shapes: 9"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("emitters: 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("media: 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'smoke'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sigmaS=(0.42, 0.4, 0.37)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("320x320"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("64 samples per pixel"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("maxDepth = -1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("radiance=(17, 12, 4)"), std::string::npos) << r.out;
}
