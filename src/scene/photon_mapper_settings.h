// The settings of <integrator type="photonmapper">, as one table (scene/settings_table.h):
// the photon mapper parses them from the scene's integrator element, `haze info` echoes
// them, and the plugin table (docs/scene-format.md) lists them, all from these rows.
// Tests fill the struct directly.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scene/settings_table.h"

namespace haze {

struct PhotonMapperSettings {
  uint64_t globalPhotons = 250000, causticPhotons = 250000, volumePhotons = 250000;
  int directSamples = 16, glossySamples = 32, maxDepth = -1, rrDepth = 5;
  float globalLookupRadius = 0.05f, causticLookupRadius = 0.0125f;
  int lookupSize = 120;
  bool hideEmitters = false;
  std::string volumeEstimate = "beam";
  float stepSize = 0;
  int volumeLookupSize = 0;
  float volumeLookupRadius = 0;
  std::string volumeDirect = "photons", beamRadii = "adaptive";
  float radiusScale = 0.7f, mfpRadius = 0.25f;
  int radiusGroup = 16;
  uint64_t beamPhotons = 25000;
  float beamRadius = 0.005f;
  int beamPieces = 8;
  std::string volumeKernel = "constant";
  float alpha = 0.5f;
  std::string beamQuery = "bvh";
  int passSamples = 0;
  // passSamples' automatic value in a timed render (--time).
  static constexpr int kTimedPassSamples = 4;
  // volumeLookupSize's automatic values: Mitsuba's 120 for the beam estimate's radii, and
  // the march's own (docs/results.md, stop 32).
  static constexpr int kBeamLookupSize = 120, kMarchLookupSize = 10;
  // The k of the volume lookups: volumeLookupSize, or its automatic value.
  int volumeK() const {
    if (volumeLookupSize > 0) return volumeLookupSize;
    return volumeEstimate == "march" ? kMarchLookupSize : kBeamLookupSize;
  }

  static const std::vector<SettingRow<PhotonMapperSettings>>& table();
  // Every row read from props, then the checks across settings (props.fail on a bad
  // combination, naming the file and line).
  static PhotonMapperSettings parse(const Properties& props);
  // The checks of values the ranges let through and of combinations: the setting to
  // name and what is wrong with it; the message is empty when all is fine.
  std::pair<std::string, std::string> inconsistency() const;
  std::vector<std::pair<std::string, std::string>> echo() const {
    return echoSettings(table(), *this);
  }
};

}  // namespace haze
