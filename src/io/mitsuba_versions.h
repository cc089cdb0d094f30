// Scenes written for other Mitsuba versions, brought to 0.6's names before the plugins
// are built: Mitsuba's own upgrade rules for 0.2 and 0.3 files, and Mitsuba 3's
// upgrade of 0.x names run in reverse for 2.x/3.x files. Internal to the scene loader.
#pragma once
#include <string>

#include "io/plugins.h"

namespace haze::loader {

// The parameter and nested-plugin names of a Mitsuba 2/3 plugin, as 0.6 names them
// (through the plugin table); sets spec.mitsuba3.
void toMitsuba06Names(PluginSpec& spec);
// A plugin type renamed since a 0.`minor` file was written (lambertian, exrfilm, ...).
std::string upgradedType(const std::string& element, const std::string& type, int minor);
// The parameters renamed since (for a file older than 0.4); `tag` is the element as
// written (camera, luminaire).
void upgradeOldNames(PluginSpec& spec, const std::string& tag, int minor);

}  // namespace haze::loader
