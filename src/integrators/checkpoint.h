// Checkpoint files: a render's state (RenderState) with the fingerprint of what was
// rendered, so that `haze render --resume` continues exactly that render and refuses any
// other, and `haze merge` adds partial renders of the same one.
//
// The file: "HAZECKP1", the fingerprint as text (one "key<TAB>value" line each), the film
// size, the state's counters, the exact sums (16-byte little-endian integers, 64.64 fixed
// point) and an FNV-1a hash of everything before it. Written to a temporary file in the
// same folder, flushed to disk and renamed, so a killed process leaves the previous
// checkpoint or the new one, never a part.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "integrators/render.h"

namespace haze {

struct Fingerprint {
  std::vector<std::pair<std::string, std::string>> items;  // in a fixed order
  const std::string* find(const std::string& key) const;
  // The first item that differs from `now`, as "KEY is X there, Y here"; empty when all
  // agree. Keys in `ignore` are skipped.
  std::string difference(const Fingerprint& now, const std::vector<std::string>& ignore = {}) const;
};

// What a render's image depends on besides its passes: the scene's files (their contents,
// hashed), the -D defines, the integrator and every parameter in force, the film size,
// the seed and the samples per pass; and its first pass.
Fingerprint renderFingerprint(const Scene& scene, const Integrator& integrator,
                              const RenderOptions& opt,
                              const std::vector<std::pair<std::string, std::string>>& defines);

// FNV-1a (64 bits) of the files' contents, in order; a file that cannot be read hashes its
// name only.
uint64_t hashFiles(const std::vector<std::string>& files);

struct Checkpoint {
  Fingerprint fingerprint;
  int width = 0, height = 0;
  RenderState state;
};

void writeCheckpoint(const std::string& path, const Fingerprint& fingerprint, int width, int height,
                     const RenderState& state);
// Whether the file starts as a checkpoint does (it may still be damaged).
bool isCheckpointFile(const std::string& path);
// Throws InputError ("PATH: what is wrong") for a file that is not a checkpoint, is
// truncated or corrupt.
Checkpoint readCheckpoint(const std::string& path);

}  // namespace haze
