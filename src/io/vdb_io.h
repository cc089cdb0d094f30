// OpenVDB volumes (haze's `vdbvolume`): a float grid read through libopenvdb and looked
// up through an unregistered OpenVDB accessor, or through a NanoVDB copy of the grid.
// bench/medium_bench.cpp measured both at the same speed (15 M random lookups/s, the
// dense .vol grid 24 M/s), so OpenVDB, which needs no copy, is the default.
#pragma once
#include <memory>
#include <string>

#include "core/error.h"
#include "core/transform.h"
#include "scene/volume.h"

namespace haze {

enum class VdbLookup { NanoVdb, OpenVdb };

// Reads float grid `gridName` from the OpenVDB file `path`. The grid's own index-to-world
// transform (it must be affine) is followed by `toWorld`. Errors (unreadable file, no
// grid of that name, a grid that is not float, an unsupported transform, a non-zero
// background, negative, NaN or infinite values) throw InputError at `at`, naming the file.
std::shared_ptr<const Volume> readVdbVolume(const std::string& path, const std::string& gridName,
                                            const Transform& toWorld, const SourceLoc& at,
                                            VdbLookup lookup = VdbLookup::OpenVdb);

// What is wrong with an OpenVDB file's header and grid descriptors ("" if nothing): a
// file that is not one, or is shorter than its grids' offsets say (a truncated copy).
std::string vdbLayoutProblem(const std::string& path);

// Writes a one-channel grid as an OpenVDB float fog volume named `gridName`: each
// non-zero value is an active voxel, and the index-to-world transform puts voxel
// (i, j, k) where the .vol convention puts grid point (i, j, k). Throws
// std::runtime_error if it cannot.
void writeVdb(const std::string& path, const GridData& data, const std::string& gridName);

}  // namespace haze
