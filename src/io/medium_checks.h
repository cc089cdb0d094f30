// Load-time checks of how a scene places its media, for two mistakes that real files make
// and that change the picture, differently in each integrator:
//  - a medium's null boundary with a face in the plane of another surface (a fog box
//    resting on the floor): a ray that crosses the boundary there is spawned past the
//    surface and slips through it;
//  - a sensor or emitter declared in a medium that the shapes around it contradict (or
//    that no shape around it encloses): the integrators that follow the medium from the
//    camera and those that follow it from the lights disagree.
// Each is one warning naming FILE:LINE of both elements.
#pragma once
#include "scene/scene.h"

namespace haze {

void checkMediumPlacement(const Scene& scene);

}  // namespace haze
