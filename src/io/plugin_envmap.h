// Mitsuba's `envmap` emitter from its parsed parameters: the image read and made linear
// (its gamma), checked (finite, non-negative, not all black) and scaled. Internal to the
// scene loader (plugin_emitters.cpp calls it).
#pragma once
#include <memory>

#include "scene/envmap.h"
#include "scene/properties.h"

namespace haze::loader {

// Throws InputError at the parameter's line for a missing or unreadable file (naming
// it), a bad pixel (naming the file and the pixel), a gamma out of range, or a toWorld
// that is not a rotation.
std::shared_ptr<EnvironmentMap> buildEnvironmentMap(const Properties& p);

}  // namespace haze::loader
