// The photon mapper's settings table (scene/photon_mapper_settings.h): parsing, the echo
// and the plugin table come from the same rows.
#include "scene/photon_mapper_settings.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/error.h"
#include "integrators/photonmapper/photonmapper.h"

namespace haze {
namespace {

TEST(PhotonMapperSettings, EmptyElementGivesTheStructsDefaults) {
  Properties p("integrator", "photonmapper", {});
  PhotonMapperSettings s = PhotonMapperSettings::parse(p);
  EXPECT_EQ(s.echo(), PhotonMapperSettings{}.echo());
  EXPECT_EQ(s.volumePhotons, 250000u);
  EXPECT_EQ(s.volumeEstimate, "beam");  // as Mitsuba's photonmapper, which gathers by the BRE
  EXPECT_FLOAT_EQ(s.alpha, 0.5f);
}

TEST(PhotonMapperSettings, PluginTableRowsAreTheTables) {
  // Every row is in the plugin table with its kind, its default as the echo shows it,
  // and its range in the meaning; the table's used parameters are exactly the rows.
  const PluginInfo* info = findPlugin("integrator", "photonmapper");
  ASSERT_NE(info, nullptr);
  const auto echo = PhotonMapperSettings{}.echo();
  size_t used = 0;
  for (const ParamInfo& p : info->params) used += p.use == ParamUse::Used;
  EXPECT_EQ(used, PhotonMapperSettings::table().size());
  for (const auto& [name, value] : echo) {
    const ParamInfo* p = info->find(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p->use, ParamUse::Used) << name;
    EXPECT_EQ(p->def, value) << name;
  }
  EXPECT_NE(info->find("alpha")->meaning.find("in (0, 1]"), std::string::npos);
  EXPECT_NE(info->find("volumeEstimate")->meaning.find("one of march, beam"), std::string::npos);
  EXPECT_EQ(info->find("stepSize")->def, "0 (automatic)");
}

TEST(PhotonMapperSettings, ValuesAreReadAndEchoedAndRangesChecked) {
  Properties p("integrator", "photonmapper", {});
  p.set("volumePhotons", Properties::Kind::Integer, 1234LL, {});
  p.set("alpha", Properties::Kind::Float, 0.25, {});
  p.set("volumeEstimate", Properties::Kind::String, std::string("beam"), {});
  p.set("hideEmitters", Properties::Kind::Boolean, true, {});
  PhotonMapperIntegrator pm(p);
  PhotonMapperSettings s = PhotonMapperSettings::parse(p);
  EXPECT_EQ(s.volumePhotons, 1234u);
  EXPECT_EQ(pm.parameters(), s.echo());
  bool sawAlpha = false;
  for (const auto& [name, value] : pm.parameters())
    if (name == "alpha") sawAlpha = value == "0.25";
  EXPECT_TRUE(sawAlpha);

  auto error = [](const char* name, Properties::Kind kind, Properties::Value v) {
    Properties q("integrator", "photonmapper", {});
    q.set(name, kind, v, {});
    try {
      PhotonMapperSettings::parse(q);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("alpha", Properties::Kind::Float, 0.0).find("alpha"), std::string::npos);
  EXPECT_NE(error("alpha", Properties::Kind::Float, 1.5).find("alpha"), std::string::npos);
  EXPECT_NE(error("lookupSize", Properties::Kind::Integer, 1LL).find("lookupSize"),
            std::string::npos);
  EXPECT_NE(error("volumeEstimate", Properties::Kind::String, std::string("points"))
                .find("volumeEstimate"),
            std::string::npos);
  EXPECT_NE(error("volumeLookupSize", Properties::Kind::Integer, 1LL)
                .find("'volumeLookupSize' must be 0 (automatic) or at least 2"),
            std::string::npos);
  EXPECT_EQ(error("volumeLookupSize", Properties::Kind::Integer, 0LL), "no error");
  EXPECT_NE(error("beamRadii", Properties::Kind::String, std::string("fixed"))
                .find("volumeLookupRadius must then be > 0"),
            std::string::npos);
}

TEST(PhotonMapperSettings, TheVolumeLookupSizeIsAutomaticByEstimator) {
  PhotonMapperSettings s;
  EXPECT_EQ(s.volumeLookupSize, 0);
  s.volumeEstimate = "beam";
  EXPECT_EQ(s.volumeK(), PhotonMapperSettings::kBeamLookupSize);
  s.volumeEstimate = "march";
  EXPECT_EQ(s.volumeK(), PhotonMapperSettings::kMarchLookupSize);
  s.volumeLookupSize = 77;  // as given, for every estimator
  EXPECT_EQ(s.volumeK(), 77);
  s.volumeEstimate = "beam";
  EXPECT_EQ(s.volumeK(), 77);
}

TEST(PhotonMapperSettings, FilledDirectlyTheyAreCheckedToo) {
  PhotonMapperSettings s;
  s.beamRadii = "fixed";
  EXPECT_THROW(PhotonMapperIntegrator{s}, std::invalid_argument);
  s.volumeLookupRadius = 0.01f;
  PhotonMapperIntegrator pm(s);
  EXPECT_EQ(pm.parameters(), s.echo());
}

}  // namespace
}  // namespace haze
