// `haze merge`: partial renders of one scene (haze render --passes FIRST:COUNT, on any
// number of machines) added into the image one process rendering all their passes gives.
// Checkpoints hold the exact sums: their merge is bit-identical to it. Images hold each
// part's mean in 32-bit floats: theirs is within float rounding of it.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "app/commands/commands.h"
#include "app/commands/parts.h"
#include "core/error.h"
#include "core/log.h"
#include "integrators/checkpoint.h"

namespace haze {
namespace {
// The passes a part holds, a partial last pass counting as one.
struct Part {
  std::string path;
  Fingerprint fp;  // what the part is of, less what differs between parts
  std::vector<PassRange> ranges;
  int64_t samples = 0;
};

const std::string& value(const Fingerprint& fp, const std::string& key, const std::string& path) {
  const std::string* v = fp.find(key);
  if (!v)
    throw InputError(SourceLoc{path, 0},
                     fmt::format("has no '{}' in its haze metadata (only images and checkpoints "
                                 "haze render wrote can be merged)",
                                 key));
  return *v;
}

// Refuses parts of other renders and parts that share a pass.
void checkParts(const std::vector<Part>& parts) {
  std::vector<std::pair<PassRange, const Part*>> all;
  for (const Part& p : parts) {
    std::string diff = p.fp.difference(parts.front().fp, partKeys());
    if (!diff.empty())
      throw InputError(
          SourceLoc{p.path, 0},
          fmt::format("is not a part of the same render as '{}': {}", parts.front().path, diff));
    for (const PassRange& r : p.ranges) all.emplace_back(r, &p);
  }
  std::sort(all.begin(), all.end(),
            [](const auto& a, const auto& b) { return a.first.first < b.first.first; });
  for (size_t i = 1; i < all.size(); ++i) {
    const PassRange &a = all[i - 1].first, &b = all[i].first;
    if (b.first < a.first + a.count)
      throw InputError(
          SourceLoc{all[i].second->path, 0},
          fmt::format("holds pass {}, which '{}' holds too", b.first, all[i - 1].second->path));
  }
}

std::vector<PassRange> rangesOf(int64_t first, const RenderState& s) {
  std::vector<PassRange> r{{first, s.nextPass - first}};
  if (s.nextSample > 0) r.push_back({s.nextPass, 1});
  return r;
}
}  // namespace

int runMerge(const MergeArgs& args) {
  for (const auto& o : args.outputs) checkOutputPath(o);
  const bool exact = isCheckpointFile(args.inputs.front());
  for (const auto& in : args.inputs)
    if (isCheckpointFile(in) != exact)
      throw InputError(SourceLoc{in, 0},
                       fmt::format("is {} but '{}' is {}: give parts of one kind",
                                   exact ? "an image" : "a checkpoint", args.inputs.front(),
                                   exact ? "a checkpoint" : "an image"));
  if (!args.checkpoint.empty() && !exact)
    throw InputError(
        "merge --checkpoint needs the parts as checkpoints (images hold no exact sums)");

  std::vector<Part> parts;
  Image out;
  RenderState merged;
  Fingerprint fp;
  std::vector<PassRange> ranges;
  if (exact) {
    for (const auto& in : args.inputs) {
      Checkpoint c = readCheckpoint(in);
      Part p{in, c.fingerprint, {}, c.state.samples};
      const std::string& first = value(c.fingerprint, "first pass", in);
      p.ranges = rangesOf(parseMetadataCount(first, "first pass", in), c.state);
      if (parts.empty()) {
        merged = std::move(c.state);
        merged.nextPass = merged.nextSample = 0;
        fp = c.fingerprint;
        out.width = c.width;
        out.height = c.height;
      } else {
        if (c.width != out.width || c.height != out.height)
          throw InputError(SourceLoc{in, 0}, "has another film size");
        merged.sum.add(c.state.sum);
        merged.passes += c.state.passes;
        merged.samples += c.state.samples;
        merged.seconds += c.state.seconds;
        merged.nonFinite += c.state.nonFinite;
      }
      parts.push_back(std::move(p));
    }
  } else {
    std::vector<double> sum;
    for (const auto& in : args.inputs) {
      Image img = readImage(in);
      Part p{in, {}, {}, 0};
      p.fp.items = img.attributes;
      p.ranges = parsePassList(value(p.fp, "passes", in), in);
      if (const std::string* partial = p.fp.find("partial pass"))
        p.ranges.push_back(
            {parseMetadataCount(partial->substr(0, partial->find(':')), "partial pass", in), 1});
      p.samples = parseMetadataCount(value(p.fp, "samples", in), "samples", in);
      if (parts.empty()) {
        out.width = img.width;
        out.height = img.height;
        sum.assign(img.pixels.size() * 3, 0.0);
        fp = p.fp;
      } else if (img.width != out.width || img.height != out.height) {
        throw InputError(SourceLoc{in, 0}, "has another film size");
      }
      for (size_t i = 0; i < img.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c)
          sum[3 * i + size_t(c)] += double(img.pixels[i][c]) * double(p.samples);
      merged.samples += p.samples;
      parts.push_back(std::move(p));
    }
    out.pixels.resize(sum.size() / 3);
    const double inv = merged.samples > 0 ? 1.0 / double(merged.samples) : 0.0;
    for (size_t i = 0; i < out.pixels.size(); ++i)
      out.pixels[i] =
          Color(float(sum[3 * i] * inv), float(sum[3 * i + 1] * inv), float(sum[3 * i + 2] * inv));
  }
  checkParts(parts);
  for (const Part& p : parts) ranges.insert(ranges.end(), p.ranges.begin(), p.ranges.end());
  const std::string passes = formatPassList(ranges);
  if (exact) {
    Image img = imageOf(out.width, out.height, merged);
    out.pixels = std::move(img.pixels);
  }
  for (const auto& [k, v] : fp.items)
    if (std::find(partKeys().begin(), partKeys().end(), k) == partKeys().end())
      out.attributes.emplace_back(k, v);
  out.attributes.emplace_back("passes", passes);
  out.attributes.emplace_back("samples", fmt::format("{}", merged.samples));
  if (!args.checkpoint.empty()) {
    // Resumable only as one run of whole passes: FIRST:COUNT with nothing left out.
    std::vector<PassRange> joined = parsePassList(passes, "merge");
    bool partial = false;
    for (const Part& p : parts) partial = partial || p.ranges.size() > 1;
    if (joined.size() != 1 || partial)
      throw InputError(fmt::format(
          "merge --checkpoint: the parts hold passes {}, not one run of whole passes; a "
          "checkpoint of them could not be resumed",
          passes));
    merged.nextPass = joined.front().first + joined.front().count;
    for (auto& [k, v] : fp.items)
      if (k == "first pass") v = fmt::format("{}", joined.front().first);
    writeCheckpoint(args.checkpoint, fp, out.width, out.height, merged);
  }
  for (const auto& o : args.outputs) writeImage(o, out);
  logInfo(fmt::format("haze merge: {} parts, passes {}, {} samples per pixel, {}", parts.size(),
                      passes, merged.samples,
                      exact ? "exact (from checkpoints: the same bits as one process)"
                            : "from images (within float rounding of one process)"));
  return 0;
}

}  // namespace haze
