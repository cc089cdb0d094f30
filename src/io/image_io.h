// Image files through OpenImageIO. Writes go to a temporary file in the same directory
// that is renamed at the end, so a failed write never leaves a partial image.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/color.h"
#include "scene/film.h"

namespace haze {

struct Image {
  int width = 0, height = 0;
  std::vector<Color> pixels;  // row-major, top row first
  ToneMap toneMap;            // how 8-bit files are written (render() sets an ldrfilm's)
  // Written as string attributes "haze:NAME" through OpenImageIO (kept by .exr files;
  // .pfm files, which haze writes itself, have none), and read back: what was rendered
  // (haze merge reads them).
  std::vector<std::pair<std::string, std::string>> attributes;
  Color& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  const Color& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
};

// Throws InputError if the extension is not one haze writes (.exr .pfm .hdr .png) or the
// directory does not exist. Called before rendering so bad paths fail fast.
void checkOutputPath(const std::string& path);
// Linear radiance to .exr/.pfm/.hdr; .png through img.toneMap (by default the sRGB
// curve), clamped to [0, 1].
void writeImage(const std::string& path, const Image& img);
// The tone-mapped, gamma-encoded values in [0, 1] that writeImage puts in a .png, before
// the 8-bit rounding (Mitsuba's ldrfilm; the reinhard operator reads the whole image).
std::vector<Color> toneMapped(const Image& img);
Image readImage(const std::string& path);

}  // namespace haze
