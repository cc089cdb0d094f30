// OpenVDB volumes (issue 5): a grid written by the test reads back and looks up like the
// same .vol grid, its majorant cells bound it, and bad .vdb files are one-line errors.
#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "core/rng.h"
#include "io/scene_loader.h"
#include "io/vdb_io.h"
#include "io/vol_io.h"
#include "loader_fixture.h"
#include "scene/medium.h"
#include "test_files.h"

namespace haze {
namespace {

// A 6x5x7 grid over a box, with a zero border (the .vol grid is zero outside its box,
// the VDB grid one voxel past its last value) and some zero cells inside.
GridData testGrid() {
  GridData d;
  d.nx = 6, d.ny = 5, d.nz = 7;
  d.box.expand(Vec3(-1, 0, 2));
  d.box.expand(Vec3(1, 3, 4));
  Rng rng(11);
  for (int z = 0; z < d.nz; ++z)
    for (int y = 0; y < d.ny; ++y)
      for (int x = 0; x < d.nx; ++x) {
        bool border = x == 0 || y == 0 || z == 0 || x == d.nx - 1 || y == d.ny - 1 || z == d.nz - 1;
        float v = 4.0f * rng.next1D();
        d.values.push_back(border || v < 1.0f ? 0.0f : v);
      }
  return d;
}

Transform placement() {
  return Transform::translate(Vec3(0.5f, -2, 1)) * Transform::rotate(Vec3(1, 2, 3), 40.0f);
}

class VdbTest : public test::LoaderTest {};

TEST_F(VdbTest, WrittenGridLooksUpLikeTheVolGrid) {
  GridData d = testGrid();
  std::string path = (dir_ / "g.vdb").string();
  writeVdb(path, d, "density");
  GridVolume vol(d, placement(), "g.vol");
  Rng rng(3);
  for (VdbLookup how : {VdbLookup::NanoVdb, VdbLookup::OpenVdb}) {
    auto vdb = readVdbVolume(path, "density", placement(), {"scene.xml", 3}, how);
    EXPECT_FLOAT_EQ(vdb->maxFloat(), vol.maxFloat());
    EXPECT_EQ(vdb->valueRange(), vol.valueRange());
    for (int i = 0; i < 3000; ++i) {
      Vec3 local =
          d.box.lo + (d.box.hi - d.box.lo) * Vec3(rng.next1D(), rng.next1D(), rng.next1D());
      Vec3 p = placement().point(local);
      ASSERT_NEAR(vdb->lookupFloat(p), vol.lookupFloat(p), 2e-5f) << i;
      EXPECT_EQ(vdb->lookupColor(p).g, vdb->lookupFloat(p));
      // Far outside the box (more than a voxel): zero.
      Vec3 out = placement().point(local + Vec3(0, 3.9f, 0));
      EXPECT_EQ(vdb->lookupFloat(out), 0.0f);
    }
  }
}

TEST_F(VdbTest, MajorantCellsBoundEveryLookup) {
  GridData d = testGrid();
  std::string path = (dir_ / "g.vdb").string();
  writeVdb(path, d, "density");
  auto vdb = readVdbVolume(path, "density", placement(), {"scene.xml", 3});
  Bounds3 b = vdb->bounds();
  const int r[3] = {5, 4, 6};
  std::vector<float> cells = vdb->cellMaxima(b, r[0], r[1], r[2]);
  Rng rng(8);
  int nonzero = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 u(rng.next1D(), rng.next1D(), rng.next1D());
    Vec3 p = b.lo + (b.hi - b.lo) * u;
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::min(int(u[a] * float(r[a])), r[a] - 1);
    float v = vdb->lookupFloat(p);
    nonzero += v > 0;
    ASSERT_LE(v, cells[(size_t(c[2]) * r[1] + c[1]) * r[0] + c[0]]) << i;
  }
  EXPECT_GT(nonzero, 1000);
  // The medium's own majorant grid over the VDB density.
  HeterogeneousMedium m(vdb, std::make_shared<ConstVolume>(Color(1.0f)), 2.0f, 7);
  for (int i = 0; i < 5000; ++i) {
    Vec3 p = b.lo + (b.hi - b.lo) * Vec3(rng.next1D(), rng.next1D(), rng.next1D());
    ASSERT_LE(2.0f * vdb->lookupFloat(p), m.majorantAt(p) * (1 + 1e-6f));
  }
}

TEST_F(VdbTest, SceneReadsAVdbVolume) {
  GridData d = testGrid();
  writeVdb((dir_ / "smoke.vdb").string(), d, "smoke");
  std::string sc = scene(R"(<medium type="heterogeneous" id="m">
<volume type="vdbvolume" name="density">
  <string name="filename" value="smoke.vdb"/><string name="grid" value="smoke"/>
  <transform name="toWorld"><translate x="1"/></transform>
</volume></medium>)");
  auto s = loadScene(sc);
  ASSERT_EQ(s->media.size(), 1u);
  GridVolume vol(d, Transform::translate(Vec3(1, 0, 0)), "g.vol");
  const auto* m = dynamic_cast<const HeterogeneousMedium*>(s->media[0].get());
  ASSERT_NE(m, nullptr);
  Vec3 p = Vec3(1, 0, 0) + (d.box.lo + d.box.hi) * 0.5f;
  EXPECT_NEAR(m->sigmaT(p).r, vol.lookupFloat(p), 1e-5f);
}

TEST_F(VdbTest, BadVdbFilesAreOneLineErrors) {
  openvdb::initialize();
  auto vdbScene = [&](const std::string& file) { return densityFileScene("vdbvolume", file); };
  auto writeGrid = [&](const std::string& name, openvdb::GridBase::Ptr g) {
    openvdb::io::File f((dir_ / name).string());
    f.write({g});
    f.close();
    return name;
  };
  auto floatGrid = [](const std::string& name, float background, float value) {
    auto g = openvdb::FloatGrid::create(background);
    g->setName(name);
    g->tree().setValue(openvdb::Coord(1, 2, 3), value);
    return g;
  };
  auto vec = openvdb::Vec3SGrid::create();
  vec->setName("density");
  vec->tree().setValue(openvdb::Coord(0), openvdb::Vec3s(1, 2, 3));
  writeVdb((dir_ / "good.vdb").string(), testGrid(), "density");
  std::string good;
  {
    std::ifstream f(dir_ / "good.vdb", std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(f), {});
  }
  struct Case {
    std::string file, needle;
  };
  std::vector<Case> cases = {
      {writeGrid("other.vdb", floatGrid("smoke", 0, 1)),
       "no grid named 'density' (its grids: 'smoke')"},
      {writeGrid("vec.vdb", vec), "holds vec3s values"},
      {writeGrid("negative.vdb", floatGrid("density", 0, -0.5f)), "-0.5"},
      {writeGrid("nan.vdb", floatGrid("density", 0, std::nanf(""))), "nan"},
      {writeGrid("background.vdb", floatGrid("density", 1, 2)), "background 1"},
      {write("garbage.vdb", "not an OpenVDB file at all"), "is not an OpenVDB file"},
      {"missing.vdb", "not found"},
  };
  // Truncated copies are refused from their grid offsets before OpenVDB reads them (it
  // would read a block size from an unset variable, and leak what it had read).
  for (size_t keep : {good.size() - 1, good.size() / 2, size_t(60), size_t(20), size_t(6)})
    cases.push_back(
        {write(fmt::format("truncated{}.vdb", keep), good.substr(0, keep)), "truncated"});
  for (const Case& c : cases) {
    std::string sc = vdbScene(std::filesystem::path(c.file).filename().string());
    expectError(sc, lineOf("filename"),
                {std::filesystem::path(c.file).filename().string(), c.needle});
  }
}

TEST(VdbCli, SmokeWritesAVdbThatRenders) {
  namespace fs = std::filesystem;
  fs::path dir = test::processTempDir("vdbcli");
  fs::path out = dir / "plume.vdb";
  auto r = test::runHazeBinary("smoke " + out.string() + " --res 12 --steps 5", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  auto v = readVdbVolume(out.string(), "density", Transform(), {"x.xml", 1});
  EXPECT_GT(v->maxFloat(), 0.0f);
  // A scene asking for a grid the file lacks: exit 2, one line naming file and line, no image.
  fs::path sc = dir / "s.xml";
  std::ofstream(sc) << R"(<scene version="0.6.0">
<medium type="heterogeneous" id="m">
  <volume type="vdbvolume" name="density"><string name="filename" value="plume.vdb"/>
    <string name="grid" value="temperature"/></volume>
</medium>
<shape type="cube"><ref id="m" name="interior"/><bsdf type="null"/></shape>
<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/>
<integer name="height" value="8"/></film></sensor>
</scene>)";
  fs::remove(dir / "s.exr");
  r = test::runHazeBinary("render " + sc.string() + " -o " + (dir / "s.exr").string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(sc.string() + ":3: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no grid named 'temperature'"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.exr"));
}

}  // namespace
}  // namespace haze
