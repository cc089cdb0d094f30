#include "app/commands/parts.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "core/error.h"

namespace haze {
namespace {
bool parseInt(const std::string& s, int64_t& v) {
  const char* end = s.data() + s.size();
  auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}
bool parseRange(const std::string& text, PassRange& r) {
  auto colon = text.find(':');
  return colon != std::string::npos && parseInt(text.substr(0, colon), r.first) &&
         parseInt(text.substr(colon + 1), r.count) && r.first >= 0 && r.count >= 1 &&
         r.first <= (int64_t(1) << 40) && r.count <= (int64_t(1) << 40);
}
}  // namespace

PassRange parsePassesOption(const std::string& text) {
  PassRange r;
  if (!parseRange(text, r))
    throw InputError(
        fmt::format("--passes expects FIRST:COUNT (FIRST >= 0, COUNT >= 1), got '{}'", text));
  return r;
}

std::vector<PassRange> parsePassList(const std::string& text, const std::string& where) {
  std::vector<PassRange> out;
  size_t at = 0;
  while (at < text.size()) {
    size_t comma = text.find(',', at);
    if (comma == std::string::npos) comma = text.size();
    PassRange r;
    if (!parseRange(text.substr(at, comma - at), r))
      throw InputError(SourceLoc{where, 0},
                       fmt::format("bad pass list '{}' in its metadata", text));
    out.push_back(r);
    at = comma + 1;
  }
  return out;
}

int64_t parseMetadataCount(const std::string& text, const std::string& key,
                           const std::string& where) {
  int64_t v = 0;
  if (!parseInt(text, v) || v < 0)
    throw InputError(SourceLoc{where, 0},
                     fmt::format("bad '{}' value '{}' in its haze metadata", key, text));
  return v;
}

std::string formatPassList(std::vector<PassRange> ranges) {
  std::sort(ranges.begin(), ranges.end(),
            [](const PassRange& a, const PassRange& b) { return a.first < b.first; });
  std::vector<PassRange> joined;
  for (const PassRange& r : ranges) {
    if (r.count <= 0) continue;
    if (!joined.empty() && joined.back().first + joined.back().count == r.first)
      joined.back().count += r.count;
    else
      joined.push_back(r);
  }
  std::string out;
  for (const PassRange& r : joined)
    out += fmt::format("{}{}:{}", out.empty() ? "" : ",", r.first, r.count);
  return out;
}

const std::vector<std::string>& partKeys() {
  static const std::vector<std::string> keys = {"first pass", "passes", "partial pass", "samples"};
  return keys;
}

std::vector<std::pair<std::string, std::string>> renderAttributes(const Fingerprint& fp,
                                                                  int64_t firstPass,
                                                                  const RenderState& state) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, v] : fp.items)
    if (k != "first pass") out.emplace_back(k, v);
  out.emplace_back("passes", formatPassList({{firstPass, state.nextPass - firstPass}}));
  if (state.nextSample > 0)
    out.emplace_back("partial pass", fmt::format("{}:{}", state.nextPass, state.nextSample));
  out.emplace_back("samples", fmt::format("{}", state.samples));
  return out;
}

}  // namespace haze
