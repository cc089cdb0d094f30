#include "io/image_io.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/error.h"

namespace haze {
namespace fs = std::filesystem;

namespace {
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Portable float map: "PF", width height, scale (negative: little endian), then rows of
// RGB float32 from the bottom row up. This OpenImageIO build cannot write it.
bool writePfm(const std::string& path, const Image& img) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  std::fprintf(f, "PF\n%d %d\n-1.0\n", img.width, img.height);
  bool ok = true;
  for (int y = img.height - 1; y >= 0 && ok; --y)
    ok = std::fwrite(&img.pixels[size_t(y) * size_t(img.width)], sizeof(Color), size_t(img.width),
                     f) == size_t(img.width);
  return std::fclose(f) == 0 && ok;
}

Image readPfm(const std::string& path) {
  auto bad = [&](const std::string& what) {
    return InputError(fmt::format("cannot read image '{}': {}", path, what));
  };
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw bad("cannot open it");
  char magic[3] = {0, 0, 0};
  int w = 0, h = 0;
  float scale = 0;
  bool header = std::fscanf(f, "%2s %d %d %f", magic, &w, &h, &scale) == 4 && std::fgetc(f) != EOF;
  int channels = std::string(magic) == "PF" ? 3 : (std::string(magic) == "Pf" ? 1 : 0);
  if (!header || channels == 0 || w <= 0 || h <= 0 || w > (1 << 16) || h > (1 << 16) ||
      !(scale < 0)) {
    std::fclose(f);
    throw bad("not a little-endian PFM file");
  }
  std::vector<float> data(size_t(w) * size_t(h) * size_t(channels));
  size_t got = std::fread(data.data(), sizeof(float), data.size(), f);
  std::fclose(f);
  if (got != data.size()) throw bad("the file is shorter than its header says");
  Image img;
  img.width = w;
  img.height = h;
  img.pixels.resize(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* px = &data[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * size_t(channels)];
      img.pixels[size_t(y) * size_t(w) + size_t(x)] =
          channels == 3 ? Color(px[0], px[1], px[2]) : Color(px[0]);
    }
  return img;
}

float srgbEncode(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// Mitsuba's gamma curve: -1 is sRGB; otherwise v^(1/gamma).
float gammaEncode(float v, float gamma) {
  if (gamma == -1.0f) return srgbEncode(v);
  if (!(v > 0)) return 0.0f;  // also NaN
  return std::min(1.0f, std::pow(std::min(v, 1.0f), 1.0f / gamma));
}

float luminance(const Color& c) { return 0.212671f * c.r + 0.715160f * c.g + 0.072169f * c.b; }

// Reinhard et al. 2002 with Mitsuba's constants: the log-average luminance (offset by
// 1e-3) maps to `key`, the brightest pixel to white unless `burn` lets it burn out.
void reinhard(std::vector<Color>& px, float key, float burn) {
  double logSum = 0, maxLum = 0;
  for (const Color& c : px) {
    double y = std::max(0.0f, luminance(c));
    if (!std::isfinite(y)) continue;
    maxLum = std::max(maxLum, y);
    logSum += std::log(1e-3 + y);
  }
  if (px.empty() || maxLum == 0) return;  // black: nothing to map
  double logAvg = std::exp(logSum / double(px.size()));
  double b = std::clamp(1.0 - double(burn), 1e-8, 1.0);
  double scale = double(key) / logAvg, white = maxLum * scale;
  double invWhite2 = 1.0 / (white * white * b * b * b * b);
  for (Color& c : px) {
    double y = luminance(c);
    if (!(y > 0)) {
      c = Color(0.0f);
      continue;
    }
    double lp = y * scale;
    double mapped = lp * (1.0 + lp * invWhite2) / (1.0 + lp);
    c = c * float(mapped / y);  // the chromaticity stays (Mitsuba maps Y of xyY)
  }
}
}  // namespace

std::vector<Color> toneMapped(const Image& img) {
  const ToneMap& tm = img.toneMap;
  std::vector<Color> px = img.pixels;
  float multiplier = 1.0f;
  if (tm.method == ToneMap::Method::Reinhard)
    reinhard(px, tm.key, tm.burn);
  else
    multiplier = std::exp2(tm.exposure);
  for (Color& c : px)
    for (int i = 0; i < 3; ++i) c[i] = gammaEncode(c[i] * multiplier, tm.gamma);
  return px;
}

void checkOutputPath(const std::string& path) {
  std::string ext = lowerExtension(path);
  if (ext != ".exr" && ext != ".pfm" && ext != ".hdr" && ext != ".png")
    throw InputError(
        fmt::format("output '{}': unsupported extension '{}' (use .exr, .pfm, .hdr or "
                    ".png)",
                    path, ext));
  fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir))
    throw InputError(fmt::format("output '{}': directory '{}' does not exist", path, dir.string()));
}

void writeImage(const std::string& path, const Image& img) {
  checkOutputPath(path);
  std::string ext = lowerExtension(path);
  fs::path p(path);
  fs::path tmp = p.parent_path() / fmt::format(".{}.tmp{}{}", p.stem().string(), int(getpid()),
                                               p.extension().string());
  if (ext == ".pfm") {
    if (!writePfm(tmp.string(), img)) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("cannot write '{}'", path));
    }
    fs::rename(tmp, p);
    return;
  }
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp.string());
  if (!out) throw std::runtime_error(fmt::format("cannot create a writer for '{}'", path));
  bool ldr = ext == ".png";
  OIIO::ImageSpec spec(img.width, img.height, 3,
                       ldr ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  for (const auto& [k, v] : img.attributes) spec.attribute("haze:" + k, v);
  if (!out->open(tmp.string(), spec))
    throw std::runtime_error(fmt::format("cannot write '{}': {}", path, out->geterror()));
  bool ok;
  if (ldr) {
    std::vector<unsigned char> data(img.pixels.size() * 3);
    std::vector<Color> mapped = toneMapped(img);
    for (size_t i = 0; i < mapped.size(); ++i)
      for (int c = 0; c < 3; ++c)
        data[3 * i + size_t(c)] = (unsigned char)std::lround(mapped[i][c] * 255.0f);
    ok = out->write_image(OIIO::TypeDesc::UINT8, data.data());
  } else {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data());
  }
  ok = out->close() && ok;
  if (!ok) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("cannot write '{}': {}", path, out->geterror()));
  }
  fs::rename(tmp, p);
}

Image readImage(const std::string& path) {
  if (lowerExtension(path) == ".pfm") return readPfm(path);
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(fmt::format("cannot read image '{}': {}", path, OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  std::vector<float> data(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    throw InputError(fmt::format("cannot read image '{}': {}", path, in->geterror()));
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    std::string name = p.name().string();
    if (name.rfind("haze:", 0) == 0 && p.type() == OIIO::TypeDesc::STRING)
      img.attributes.emplace_back(name.substr(5), p.get_string());
  }
  img.pixels.resize(size_t(spec.width) * size_t(spec.height));
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    const float* px = &data[i * size_t(spec.nchannels)];
    img.pixels[i] = spec.nchannels >= 3 ? Color(px[0], px[1], px[2]) : Color(px[0]);
  }
  return img;
}

}  // namespace haze
