// Robustness promises (issue 7): renders that would not fit in memory are refused before
// any work with a message that says what would fit; SIGINT during photon tracing ends
// the render at once with the image of the finished passes; degenerate input (zero-area
// lights, degenerate triangles, zero-density and albedo-1 media) neither hangs nor
// writes NaNs, and no path reaches the event caps.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "integrators/integrator.h"
#include "integrators/render.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "render_util.h"
#include "test_files.h"

namespace haze {
namespace {

namespace fs = std::filesystem;

fs::path dir() {
  static fs::path d = test::processTempDir("robustness");
  return d;
}

test::RunResult run(const std::string& args) { return test::runHazeBinary(args, dir()); }

double jsonValue(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return -1;
  return std::stod(m[1].str());
}

const std::string kCornell = std::string(HAZE_SOURCE_DIR) + "/scenes/smoky-cornell.xml";

TEST(MemoryLimit, TooManyPhotonsAreRefusedWithWhatWouldFit) {
  fs::path out = dir() / "mem.exr";
  fs::remove(out);
  auto r = run("render " + kCornell +
               " -D res=16 --integrator photonmapper -P volumePhotons=100000000 --max-memory 1G "
               "-o " +
               out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--max-memory is 1024 MiB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("would fit"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MemoryLimit, AGiantFilmIsRefused) {
  fs::path out = dir() / "film.exr";
  auto r = run("render " + kCornell + " -D res=8192 --max-memory 4G -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("film alone needs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Writes NAME.obj, a sparse file of `bytes` that starts with one vertex, and NAME.xml,
// a scene that loads it on line 2. Returns the scene's path, or empty if this file
// system cannot hold the sparse file.
fs::path sparseObjScene(const std::string& name, uint64_t bytes) {
  fs::path obj = dir() / (name + ".obj");
  { std::ofstream(obj) << "v 0 0 0\n"; }
  std::error_code ec;
  fs::resize_file(obj, bytes, ec);
  if (ec) return {};
  fs::path sc = dir() / (name + ".xml");
  std::ofstream(sc) << "<scene version=\"0.6.0\">\n<shape type=\"obj\"><string name=\"filename\" "
                       "value=\""
                    << name << ".obj\"/></shape>\n</scene>\n";
  return sc;
}

TEST(MemoryLimit, AMeshFileTooLargeToLoadIsRefusedBeforeReading) {
  // A sparse 1 TiB OBJ file: refused from its size, before a byte is read.
  fs::path sc = sparseObjScene("huge", uint64_t(1) << 40);
  if (sc.empty()) GTEST_SKIP() << "this file system cannot hold a sparse 1 TiB file";
  fs::path big = dir() / "huge.obj";
  auto t0 = std::chrono::steady_clock::now();
  auto r = run("info " + sc.string());
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fs::remove(big);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(sc.string() + ":2: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the mesh file is 1 TiB"), std::string::npos) << r.err;
  EXPECT_LT(secs, 10.0);
}

TEST(MemoryLimit, MaxMemoryBoundsTheMeshesAndGridsLoaded) {
  // A sparse 1 GiB OBJ would load in the memory of most machines, but not under
  // --max-memory 2G (loading takes about four times the file); a sparse .vol whose
  // header claims 4096x4096x2048 floats (128 GiB) is refused before it is allocated.
  fs::path sc = sparseObjScene("big", uint64_t(1) << 30);
  if (sc.empty()) GTEST_SKIP() << "this file system cannot hold a sparse 1 GiB file";
  fs::path big = dir() / "big.obj", out = dir() / "big.exr";
  auto r = run("render " + sc.string() + " --max-memory 2G -o " + out.string());
  fs::remove(big);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(sc.string() + ":2: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the mesh file is 1 GiB; loading it needs about 4 GiB, more than the"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("left of --max-memory"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));

  fs::path vol = dir() / "big.vol";
  {
    std::ofstream f(vol, std::ios::binary);
    const int32_t ints[] = {1, 4096, 4096, 2048, 1};
    const float box[] = {0, 0, 0, 1, 1, 1};
    f.write("VOL\3", 4);
    f.write(reinterpret_cast<const char*>(ints), sizeof(ints));
    f.write(reinterpret_cast<const char*>(box), sizeof(box));
  }
  std::error_code ec;
  fs::resize_file(vol, 48 + 4 * (uint64_t(4096) * 4096 * 2048), ec);
  if (ec) GTEST_SKIP() << "this file system cannot hold a sparse 128 GiB file: " << ec.message();
  std::ofstream(sc) << "<scene version=\"0.6.0\">\n<medium type=\"heterogeneous\" id=\"m\">\n"
                       "<volume type=\"gridvolume\" name=\"density\"><string name=\"filename\" "
                       "value=\"big.vol\"/></volume></medium>\n</scene>\n";
  r = run("info " + sc.string());
  fs::remove(vol);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(sc.string() + ":3: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("holds 4096x4096x2048x1 values; loading it needs about 128 GiB"),
            std::string::npos)
      << r.err;
}

TEST(MemoryLimit, BadSizesAreUsageErrors) {
  for (const char* bad : {"lots", "-5G", "0", "1e99G"}) {
    auto r = run("render " + kCornell + " -D res=8 --max-memory " + bad + " -o " +
                 (dir() / "bad.exr").string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << bad << ": " << r.err;
  }
}

TEST(MemoryLimit, TheEstimateBoundsThePeak) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "sanitizers change the time and memory this test measures";
#endif
  // A render with a million photons per map: the estimate (resident scene + film +
  // photon maps + beam structure) must lie above the measured peak, and not far above.
  fs::path out = dir() / "est.exr", stats = dir() / "est.json";
  auto r = run("render " + kCornell +
               " -D res=32 -D spp=1 --integrator photonmapper -P volumeEstimate=beam "
               "-P volumePhotons=1000000 -P globalPhotons=1000000 -P causticPhotons=0 -q "
               "--stats " +
               stats.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::string js = test::slurp(stats);
  double peak = jsonValue(js, "peak_memory_mib"), est = jsonValue(js, "memory_estimate_mib");
  std::printf(
      "[ figures  ] smoky-cornell, 1M + 1M photons, beam: estimate %.0f MiB, peak %.0f MiB\n", est,
      peak);
  EXPECT_GE(est, peak);
  EXPECT_LE(est, 2.0 * peak);
}

TEST(Interrupt, SigintDuringPhotonTracingEndsAtOnce) {
  // Photon tracing of 50 million volume photons takes far longer than the 1.5 s after
  // which SIGINT arrives; haze must stop within a few seconds and write the image of the
  // passes it finished (none), marked interrupted.
  fs::path out = dir() / "int.exr", stats = dir() / "int.json";
  fs::remove(out);
  auto r = test::interruptHazeBinary(
      {"render", kCornell, "-D", "res=16", "--integrator", "photonmapper", "-P",
       "volumePhotons=50000000", "-o", out.string(), "--stats", stats.string(), "-q"},
      1500, dir() / "int.err");
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.status, 0);
  EXPECT_LT(r.waited, 5.0);
  EXPECT_TRUE(fs::exists(out));
  std::string js = test::slurp(stats);
  EXPECT_NE(js.find("\"interrupted\": true"), std::string::npos) << js;
  EXPECT_EQ(jsonValue(js, "passes"), 0.0) << js;
}

TEST(SampleCounts, OutOfRangeCountsAreUsageErrors) {
  fs::path out = dir() / "spp.exr";
  fs::remove(out);
  for (const std::string& bad :
       {std::string("--spp 2000000000"), std::string("--spp 0"), std::string("--time nan"),
        std::string("--time inf"), std::string("-D spp=2000000000")}) {
    auto r = run("render " + kCornell + " -D res=8 " + bad + " -o " + out.string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
  auto r = run("render " + kCornell + " -D res=8 --spp 2000000000 -o " + out.string());
  EXPECT_NE(r.err.find("--spp must be in [1, 1073741824]"), std::string::npos) << r.err;
  r = run("render " + kCornell + " -D res=8 -D spp=2000000000 -o " + out.string());
  EXPECT_NE(r.err.find("smoky-cornell.xml:26: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sampleCount"), std::string::npos) << r.err;
}

TEST(SampleCounts, AnAbsurdCountIsAnnouncedAndEndsCleanlyOnSigint) {
  // 2^30 samples per pixel: haze projects the time from the first seconds, says so, and
  // on SIGINT writes the samples it finished. The photon mapper takes a pass's samples
  // in rounds of 16, so a single pass of 2^30 samples keeps the rounds that finished.
  for (const char* integ : {"volpath", "photonmapper"}) {
    SCOPED_TRACE(integ);
    fs::path out = dir() / "absurd.exr", stats = dir() / "absurd.json";
    fs::remove(out);
    std::vector<std::string> args{"render",  kCornell,      "--integrator", integ,
                                  "--spp",   "1073741824",  "-o",           out.string(),
                                  "--stats", stats.string()};
    if (std::string(integ) == "volpath")
      args.insert(args.end(), {"-D", "res=48"});
    else
      args.insert(args.end(), {"-D", "res=16", "-P", "globalPhotons=2000", "-P",
                               "volumePhotons=2000", "-P", "causticPhotons=0"});
    auto r = test::interruptHazeBinary(args, 4000, dir() / "absurd.err");
    ASSERT_TRUE(r.exited);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_LT(r.waited, 5.0);
    EXPECT_NE(r.err.find("1073741824 samples per pixel at this speed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("take about"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
    ASSERT_TRUE(fs::exists(out));
    std::string js = test::slurp(stats);
    EXPECT_NE(js.find("\"interrupted\": true"), std::string::npos) << js;
    const double spp = jsonValue(js, "spp"), passes = jsonValue(js, "passes");
    EXPECT_GT(spp, 0.0) << js;
    if (std::string(integ) == "photonmapper") {
      EXPECT_EQ(passes, 1.0) << js;
      EXPECT_EQ(std::fmod(spp, 16.0), 0.0) << js;
    } else {
      EXPECT_EQ(passes, spp) << js;
    }
    Image img = readImage(out.string());
    for (const Color& c : img.pixels) ASSERT_TRUE(c.isFinite() && c.minValue() >= 0);
  }
}

TEST(Threads, MoreThreadsThanTheMachineHasAreCappedAndSaid) {
  auto r = run("render " + kCornell + " -D res=8 --spp 1 --threads 100000 --stats " +
               (dir() / "threads.json").string() + " -o " + (dir() / "threads.exr").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("--threads 100000: this machine runs at most"), std::string::npos) << r.err;
  EXPECT_LT(jsonValue(test::slurp(dir() / "threads.json"), "threads"), 100000.0);
}

// Degenerate input that must neither hang nor produce NaNs.
const char* kDegenerate = R"(<scene version="0.6.0">
  <medium type="homogeneous" id="white">
    <rgb name="sigmaS" value="20"/><rgb name="sigmaA" value="0"/>
  </medium>
  <medium type="homogeneous" id="empty">
    <rgb name="sigmaS" value="0"/><rgb name="sigmaA" value="0"/>
  </medium>
  <medium type="heterogeneous" id="nothing">
    <volume type="constvolume" name="density"><float name="value" value="0"/></volume>
  </medium>
  <sensor type="perspective">
    <transform name="toWorld"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
  </sensor>
  <shape type="sphere"><float name="radius" value="0.8"/><bsdf type="null"/>
    <ref name="interior" id="white"/></shape>
  <shape type="cube"><transform name="toWorld"><translate x="2.5"/></transform><bsdf type="null"/>
    <ref name="interior" id="empty"/></shape>
  <shape type="cube"><transform name="toWorld"><translate x="-2.5"/></transform><bsdf type="null"/>
    <ref name="interior" id="nothing"/></shape>
  <shape type="obj"><string name="filename" value="degenerate.obj"/></shape>
  FLAT
  <emitter type="point"><point name="position" x="0" y="3" z="1"/><rgb name="intensity" value="10"/></emitter>
</scene>
)";

TEST(Degenerate, ScenesRenderFiniteWithoutHittingTheCaps) {
  // Degenerate triangles (collinear, repeated vertices), and an area light whose every
  // triangle has zero area; an albedo-1 medium, an empty one, a zero-density grid.
  std::ofstream(dir() / "degenerate.obj") << "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 0 0\n"
                                             "f 1 2 3\nf 1 1 4\nf 1 2 4\n";
  std::ofstream(dir() / "flat.obj") << "v 0 2 0\nv 1 2 0\nv 2 2 0\nf 1 2 3\nf 1 1 2\n";
  auto write = [](const std::string& name, const std::string& extra) {
    std::string text = kDegenerate;
    text.replace(text.find("FLAT"), 4, extra);
    std::ofstream(dir() / name) << text;
    return (dir() / name).string();
  };
  // The zero-area light is refused at load time, with its line.
  const std::string flat =
      "<shape type=\"obj\"><string name=\"filename\" value=\"flat.obj\"/>"
      "<emitter type=\"area\"><rgb name=\"radiance\" value=\"5\"/></emitter></shape>";
  try {
    loadScene(write("flat.xml", flat));
    ADD_FAILURE() << "a zero-area emitter loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("surface area 0"), std::string::npos) << e.what();
  }
  std::unique_ptr<Scene> scene = loadScene(write("degenerate.xml", ""));
  for (const char* name : {"volpath", "photonmapper"}) {
    auto integ = makeIntegrator(std::string(name) == "photonmapper"
                                    ? test::photonMapperProps("march", 20000, 2000, 0)
                                    : Properties("integrator", name, {}));
    RenderOptions opt;
    opt.spp = 8;
    RenderStats rs;
    Image img = render(*scene, *integ, opt, rs);
    for (const Color& c : img.pixels) ASSERT_TRUE(c.isFinite() && c.minValue() >= 0) << name;
    EXPECT_EQ(rs.nonFiniteSamples, 0u) << name;
    for (const auto& [k, v] : integ->statistics()) {
      if (k == "pathsCut" || k == "photonPathsCut") {
        EXPECT_EQ(v, 0.0) << name << " " << k;
      }
    }
  }
}

}  // namespace
}  // namespace haze
