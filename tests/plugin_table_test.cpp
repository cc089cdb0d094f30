// The plugin table (src/scene/plugin_table.h) against Mitsuba's own parameter lists:
// every parameter that Mitsuba 0.6 defines for a plugin haze renders is in haze's
// table (used, ignored with a reason, refused, or a nested plugin), and every Mitsuba
// plugin haze lacks is listed as such. tests/data/mitsuba06-parameters.txt holds the
// names from the \parameter tables of Mitsuba 0.6's plugin sources and from what their
// constructors read.
#include "scene/plugin_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "io/plugins.h"
#include "test_files.h"

namespace haze {
namespace {

struct MitsubaParam {
  std::string element, type, name;
};

std::vector<MitsubaParam> mitsubaParams() {
  std::ifstream in(std::string(HAZE_SOURCE_DIR) + "/tests/data/mitsuba06-parameters.txt");
  std::vector<MitsubaParam> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    MitsubaParam p;
    ls >> p.element >> p.type >> p.name;
    out.push_back(p);
  }
  return out;
}

TEST(PluginTable, HoldsEveryMitsubaParameterOfThePluginsHazeRenders) {
  auto params = mitsubaParams();
  ASSERT_GT(params.size(), 300u);
  std::set<std::string> plugins;
  int checked = 0;
  for (const auto& p : params) {
    plugins.insert(p.element + " " + p.type);
    const PluginInfo* info = findPlugin(p.element, p.type);
    ASSERT_NE(info, nullptr) << "Mitsuba's " << p.element << " " << p.type
                             << " is missing from haze's table";
    if (info->status == PluginStatus::Unsupported) continue;
    ++checked;
    EXPECT_NE(info->find(p.name), nullptr)
        << p.element << " " << p.type << ": Mitsuba's parameter '" << p.name
        << "' is not in haze's table";
  }
  EXPECT_GT(checked, 150);
}

TEST(PluginTable, NamesAreUniqueAndIgnoredOnesSayWhy) {
  std::set<std::string> seen;
  for (const PluginInfo& p : pluginTable()) {
    EXPECT_TRUE(seen.insert(p.element + " " + p.type).second) << p.element << " " << p.type;
    std::set<std::string> names, m3;
    for (const ParamInfo& q : p.params) {
      EXPECT_TRUE(names.insert(q.name).second) << p.type << ": " << q.name << " twice";
      if (q.use != ParamUse::Used) {
        EXPECT_FALSE(q.meaning.empty()) << p.type << " " << q.name;
      }
      std::string n3 = mitsuba3NameOf(q);
      // Two 0.6 names may share a Mitsuba 3 name only as aliases of one parameter.
      if (n3 != "-" && !m3.insert(n3).second) {
        EXPECT_EQ(n3, "reflectance") << p.type << ": " << n3;
      }
    }
  }
}

// Mitsuba 3's upgrade of 0.x names, which haze runs in reverse.
TEST(PluginTable, Mitsuba3Names) {
  EXPECT_EQ(mitsuba3Name("toWorld"), "to_world");
  EXPECT_EQ(mitsuba3Name("intIOR"), "int_ior");
  EXPECT_EQ(mitsuba3Name("sampleCount"), "sample_count");
  EXPECT_EQ(mitsuba3Name("cropOffsetX"), "crop_offset_x");
  EXPECT_EQ(mitsuba3Name("g"), "g");
  const PluginInfo* het = findPlugin("medium", "heterogeneous");
  ASSERT_NE(het, nullptr);
  EXPECT_EQ(mitsuba3NameOf(*het->find("density")), "sigma_t");
}

// docs/scene-format.md carries `haze plugins --markdown` between its markers, so the
// documentation and the table cannot disagree.
TEST(PluginTable, SceneFormatDocumentCarriesTheTable) {
  namespace fs = std::filesystem;
  fs::path dir = test::processTempDir("plugin_table_test");
  test::RunResult r = test::runHazeBinary("plugins --markdown", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::string doc = test::slurp(fs::path(HAZE_SOURCE_DIR) / "docs" / "scene-format.md");
  const std::string begin = "<!-- plugins:begin (haze plugins --markdown) -->\n",
                    end = "<!-- plugins:end -->";
  size_t a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), r.out)
      << "run tools/update-scene-format.py";
}

}  // namespace
}  // namespace haze

namespace haze {
namespace {

TEST(PluginTable, AgreesWithTheBuildersRegistries) {
  // The types the loader builds (its registries) are the ones the table calls supported
  // or substituted, element by element, and every table element the loader knows.
  for (const std::string& element : loader::pluginElements()) {
    auto built = loader::supportedTypes(element);
    if (!built) continue;  // integrators: any type
    std::set<std::string> registry(built->begin(), built->end()), table;
    for (const PluginInfo& p : pluginTable())
      if (p.element == element && p.status != PluginStatus::Unsupported) table.insert(p.type);
    EXPECT_EQ(registry, table) << "<" << element << ">";
  }
}

}  // namespace
}  // namespace haze
