// A small smoke simulation for the seed's "Rising Smoke": stable fluids (Stam 1999) on a
// collocated grid, with buoyancy and vorticity confinement (Fedkiw, Stam & Jensen
// 2001). Deterministic for any thread count.
#pragma once
#include "scene/volume.h"

namespace haze {

struct SmokeSettings {
  int nx = 48, ny = 72, nz = 48;  // cells; the box is [-1, 1] x [0, 3] x [-1, 1] for 2:3:2
  int steps = 110;
  float dt = 0.04f;
  int pressureIterations = 40;
  float buoyancy = 2.5f;   // upward force per unit temperature
  float weight = 0.4f;     // downward force per unit density
  float vorticity = 3.0f;  // confinement strength (epsilon)
  float cooling = 0.6f;    // temperature decay per second
  unsigned seed = 1;       // the source's swirl
};

// The density after settings.steps steps, as .vol grid data (1 channel, values >= 0).
GridData simulateSmoke(const SmokeSettings& settings);

}  // namespace haze
