// Error figures of an image against a reference: what `haze diff` prints, and what tests
// and benchmarks use to judge a render. Figures are over pixels and channels, in double.
#pragma once
#include <cstddef>
#include <vector>

#include "core/color.h"
#include "io/image_io.h"

namespace haze {

// Added to ref^2 in the relative error so that black reference pixels do not divide by 0.
inline constexpr double kRelMseEpsilon = 0.01;

struct WorstPixel {
  int x = 0, y = 0;
  Color value, reference;
  // Mean over the channels of (value - reference)^2 / (reference^2 + 0.01); +infinity
  // where that is NaN, so that non-finite pixels rank worst.
  double relErr = 0;
};

struct ImageDiff {
  double rmse = 0;      // sqrt(mean (img - ref)^2)
  double relMse = 0;    // mean (img - ref)^2 / (ref^2 + 0.01)
  double meanBias = 0;  // mean (img - ref)
  size_t pixels = 0;    // pixels counted (all, or those the mask selects)
  // Largest relErr first; equal errors in row-major order. At most worstCount entries.
  std::vector<WorstPixel> worst;
};

// Compares img with ref. With a mask, only pixels where some mask channel is > 0 count;
// if none count, every figure is 0 and pixels is 0. Throws InputError if the sizes of img
// and ref (or mask) differ, or an image's pixel count does not match its width x height.
ImageDiff compareImages(const Image& img, const Image& ref, const Image* mask, int worstCount = 5);

// A false-colour picture of each pixel's relErr (as in WorstPixel) on a log scale: black
// below `lo`, then dark blue, purple, red, orange and yellow, to white at `hi` and above
// (and for non-finite pixels). Same size as ref.
Image errorImage(const Image& img, const Image& ref, double lo = 1e-4, double hi = 1.0);

}  // namespace haze
