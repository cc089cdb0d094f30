// The film's reconstruction filter, applied by importance sampling: each sample's
// offset from the pixel centre is drawn from the filter, so a pixel is the plain mean
// of its samples and pixels are independent (deterministic for any thread count).
#pragma once
#include <string>

#include "core/rng.h"
#include "core/vec.h"

namespace haze {

struct FilmFilter {
  enum class Kind { Box, Tent, Gaussian };
  Kind kind = Kind::Gaussian;
  float radius = 2.0f;  // box 0.5, tent 1, gaussian 4 stddev (Mitsuba's defaults)
  float stddev = 0.5f;  // gaussian only
  // Offset from the pixel centre, in pixels.
  Vec2 sampleOffset(Rng& rng) const;
  std::string describe() const;
};

struct Film {
  int width = 768, height = 576;
  FilmFilter filter;
  bool ldr = false;  // ldrfilm: the PNG is the natural output
};

}  // namespace haze
