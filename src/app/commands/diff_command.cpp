#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/commands/commands.h"
#include "core/error.h"
#include "io/image_compare.h"
#include "io/image_io.h"

namespace haze {

namespace {
// JSON has no NaN or infinity: those become null. Finite values round-trip exactly.
std::string jsonNumber(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }
std::string jsonNumber(float v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }
std::string jsonColor(const Color& c) {
  return fmt::format("[{}, {}, {}]", jsonNumber(c.r), jsonNumber(c.g), jsonNumber(c.b));
}

void checkSize(const Image& a, const std::string& aPath, const char* aWhat, const Image& b,
               const std::string& bPath) {
  if (a.width != b.width || a.height != b.height)
    throw InputError(fmt::format("size mismatch: {} '{}' is {}x{} but reference '{}' is {}x{}",
                                 aWhat, aPath, a.width, a.height, bPath, b.width, b.height));
}
}  // namespace

int runDiff(const DiffArgs& args) {
  // Fail before the work, as render does for its outputs.
  if (!args.jsonFile.empty()) {
    std::filesystem::path dir = std::filesystem::path(args.jsonFile).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
      throw InputError(fmt::format("JSON file '{}': directory '{}' does not exist", args.jsonFile,
                                   dir.string()));
  }
  if (!args.errorImage.empty()) checkOutputPath(args.errorImage);
  Image img = readImage(args.image);
  Image ref = readImage(args.reference);
  checkSize(img, args.image, "image", ref, args.reference);
  if (!args.errorImage.empty()) writeImage(args.errorImage, errorImage(img, ref));
  Image mask;
  if (!args.mask.empty()) {
    mask = readImage(args.mask);
    checkSize(mask, args.mask, "mask", ref, args.reference);
  }
  ImageDiff d = compareImages(img, ref, args.mask.empty() ? nullptr : &mask);

  fmt::print("image:     {} ({}x{})\n", args.image, img.width, img.height);
  fmt::print("reference: {}\n", args.reference);
  if (args.mask.empty())
    fmt::print("pixels:    {}\n", d.pixels);
  else
    fmt::print("pixels:    {} of {} (mask {})\n", d.pixels, ref.pixels.size(), args.mask);
  fmt::print("RMSE:      {:.6g}\n", d.rmse);
  fmt::print("relMSE:    {:.6g}\n", d.relMse);
  fmt::print("mean bias: {:.6g}\n", d.meanBias);
  if (!d.worst.empty()) {
    fmt::print("worst pixels (x, y: value / reference, relative squared error):\n");
    for (const WorstPixel& w : d.worst)
      fmt::print("  {}, {}: ({:.6g}, {:.6g}, {:.6g}) / ({:.6g}, {:.6g}, {:.6g}), {:.6g}\n", w.x,
                 w.y, w.value.r, w.value.g, w.value.b, w.reference.r, w.reference.g, w.reference.b,
                 w.relErr);
  }

  if (!args.jsonFile.empty()) {
    std::ofstream js(args.jsonFile);
    if (!js) throw InputError(fmt::format("cannot write JSON file '{}'", args.jsonFile));
    js << fmt::format(
        "{{\n  \"rmse\": {},\n  \"relMSE\": {},\n  \"meanBias\": {},\n"
        "  \"pixels\": {},\n  \"worst\": [",
        jsonNumber(d.rmse), jsonNumber(d.relMse), jsonNumber(d.meanBias), d.pixels);
    for (size_t i = 0; i < d.worst.size(); ++i) {
      const WorstPixel& w = d.worst[i];
      js << fmt::format(
          "{}\n    {{\"x\": {}, \"y\": {}, \"value\": {}, \"reference\": {}, \"relErr\": {}}}",
          i ? "," : "", w.x, w.y, jsonColor(w.value), jsonColor(w.reference), jsonNumber(w.relErr));
    }
    js << (d.worst.empty() ? "]\n}\n" : "\n  ]\n}\n");
    if (!js.flush()) throw InputError(fmt::format("cannot write JSON file '{}'", args.jsonFile));
  }
  return 0;
}

int runConvert(const ConvertArgs& args) {
  if (!std::isfinite(args.exposure) || std::abs(args.exposure) > 64)
    throw InputError("convert: --exposure must be a finite number of stops in [-64, 64]");
  checkOutputPath(args.output);
  Image img = readImage(args.input);
  const float scale = std::exp2(args.exposure);
  for (Color& c : img.pixels) c = c * scale;
  writeImage(args.output, img);
  return 0;
}

}  // namespace haze
