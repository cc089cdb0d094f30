#include "io/plugin_envmap.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/memory.h"
#include "io/image_io.h"
#include "io/xml_parse.h"

namespace haze::loader {

namespace {

// The sRGB transfer function's inverse (IEC 61966-2-1).
float srgbDecode(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

struct ImageHeader {
  bool known = false;    // OpenImageIO could open it (else readImage reports why)
  bool integer = false;  // 8- or 16-bit values, not float or half
  int width = 0, height = 0, channels = 0;
};

ImageHeader readHeader(const std::string& path) {
  ImageHeader h;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".pfm") return h;  // haze's own float reader
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();  // clear it; readImage reports the failure
    return h;
  }
  const OIIO::ImageSpec& spec = in->spec();
  h.known = true;
  h.integer = !spec.format.is_floating_point();
  h.width = spec.width;
  h.height = spec.height;
  h.channels = spec.nchannels;
  in->close();
  return h;
}

// The linear part of toWorld must turn the map without distorting it: orthogonal columns
// of one length (a rotation, a mirror, a uniform scale).
bool isRotation(const Transform& t) {
  const Matrix4& m = t.matrix();
  double c[3][3];
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) c[j][i] = m.m[size_t(i)][size_t(j)];
  auto dotc = [&](int a, int b) {
    return c[a][0] * c[b][0] + c[a][1] * c[b][1] + c[a][2] * c[b][2];
  };
  double l2 = dotc(0, 0);
  if (!(l2 > 0) || !std::isfinite(l2)) return false;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      double want = a == b ? l2 : 0.0;
      if (std::abs(dotc(a, b) - want) > 1e-4 * l2) return false;
    }
  return true;
}

}  // namespace

std::shared_ptr<EnvironmentMap> buildEnvironmentMap(const Properties& p) {
  const std::string name = p.getString("filename");  // required
  const SourceLoc at = p.locOf("filename");
  auto path = xml::resolvePath(name, at.file);
  if (!path) throwInput(at, "environment map file '{}' not found", name);
  // Mitsuba 0.6: 0 is the file's own (sRGB for 8- and 16-bit formats, linear for float
  // ones), -1 sRGB, anything else the gamma to raise the stored values to.
  const float gamma = p.getFloat("gamma", 0.0f);
  if (!(gamma == 0 || gamma == -1 || (gamma > 0 && gamma <= 10)))
    p.fail("gamma", fmt::format("is {} for environment map '{}': give 0 (the file's own: sRGB "
                                "for 8- and 16-bit images, linear for float ones), -1 (sRGB) or a "
                                "gamma in (0, 10]",
                                gamma, name));
  const float scale = p.getFloatInRange("scale", 1.0f, 0.0f, 1e30f);
  const Transform toWorld = p.getTransform("toWorld", Transform());
  if (!isRotation(toWorld))
    p.fail("toWorld",
           "must be a rotation (a mirror or a uniform scale also do): an environment "
           "map's toWorld only turns the map");

  const ImageHeader head = readHeader(*path);
  if (head.known) {
    if (head.width <= 0 || head.height <= 0 || head.width > 0xFFFF || head.height > 0xFFFF)
      throwInput(at,
                 "environment map '{}' is {}x{} pixels; haze (as Mitsuba) takes 1 to 65535 "
                 "pixels each way",
                 name, head.width, head.height);
    // The decoded file, haze's copy, the map's own and its sampling tables.
    uint64_t need = uint64_t(head.width) * uint64_t(head.height) *
                    (4 * uint64_t(std::max(head.channels, 1)) + 12 + 12 + 24);
    std::string shortfall = memoryShortfall(need);
    if (!shortfall.empty())
      throwInput(at, "environment map '{}' ({}x{}) needs {}", name, head.width, head.height,
                 shortfall);
  }
  Image img;
  try {
    img = readImage(*path);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.rfind("haze: ", 0) == 0) what = what.substr(6);
    throwInput(at, "environment map '{}': {}", name, what);
  }
  if (img.width <= 0 || img.height <= 0 || img.pixels.empty())
    throwInput(at, "environment map '{}' has no pixels", name);

  const bool srgb = gamma == -1 || (gamma == 0 && head.integer);
  bool anyLight = false;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      Color& c = img.at(x, y);
      if (!c.isValid())
        throwInput(at,
                   "environment map '{}': pixel ({}, {}) (from the top left) is ({}, {}, {}); "
                   "radiance must be finite and >= 0",
                   name, x, y, c.r, c.g, c.b);
      for (int k = 0; k < 3; ++k) {
        if (srgb)
          c[k] = srgbDecode(c[k]);
        else if (gamma > 0 && gamma != 1)
          c[k] = std::pow(c[k], gamma);
      }
      anyLight = anyLight || c.maxValue() > 0;
      c *= scale;
      if (!c.isFinite())
        p.fail("scale", fmt::format("times pixel ({}, {}) of environment map '{}' is not finite", x,
                                    y, name));
    }
  if (!anyLight)
    throwInput(at, "environment map '{}' is black everywhere (Mitsuba refuses it too)", name);
  return std::make_shared<EnvironmentMap>(img.width, img.height, std::move(img.pixels), toWorld,
                                          name);
}

}  // namespace haze::loader
