// Partial renders: which passes an image holds, as its metadata says ("passes":
// FIRST:COUNT[,FIRST:COUNT...], "partial pass": PASS:SAMPLES, "samples": per pixel), and
// the --passes option.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "integrators/checkpoint.h"

namespace haze {

struct PassRange {
  int64_t first = 0, count = 0;
};

// --passes FIRST:COUNT (COUNT >= 1); throws InputError.
PassRange parsePassesOption(const std::string& text);
// "FIRST:COUNT,..." from `where` (a file, for the message); throws InputError.
std::vector<PassRange> parsePassList(const std::string& text, const std::string& where);
// A count >= 0 from the metadata item `key` of `where`; throws InputError.
int64_t parseMetadataCount(const std::string& text, const std::string& key,
                           const std::string& where);
// Sorted, with touching ranges joined; "" for none.
std::string formatPassList(std::vector<PassRange> ranges);

// The attributes haze writes into a render's image: the fingerprint (less its first
// pass) and the passes and samples the image holds.
std::vector<std::pair<std::string, std::string>> renderAttributes(const Fingerprint& fp,
                                                                  int64_t firstPass,
                                                                  const RenderState& state);
// The keys of those attributes that differ between parts of one render.
const std::vector<std::string>& partKeys();

}  // namespace haze
