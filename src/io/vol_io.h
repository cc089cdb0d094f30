// Mitsuba's .vol grid files: "VOL", version 3, encoding 1 (float32), x/y/z resolution,
// channels (1 or 3), the bounding box (6 floats), then the values x fastest; little
// endian.
#pragma once
#include <string>

#include "core/error.h"
#include "scene/volume.h"

namespace haze {

// Reads a .vol file; errors (unreadable, bad magic/version/encoding, sizes that do not
// match the file length, NaN or infinite values, a degenerate box) throw InputError at
// `at` (the scene file's line naming the file), naming the .vol file.
GridData readVol(const std::string& path, const SourceLoc& at);
// Writes one (throws std::runtime_error if it cannot).
void writeVol(const std::string& path, const GridData& data);

}  // namespace haze
