// <texture>: bitmap (through OpenImageIO), checkerboard and scale; one builder per type
// and the table that names them (textureRegistry). textureParam() is how a BSDF reads a
// parameter that a texture may drive.
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/log.h"
#include "io/plugins.h"

namespace haze::loader {

namespace {

constexpr long long kMaxTexels = 1LL << 28;

// Mitsuba 0.6's uoffset, voffset, uscale, vscale, or Mitsuba 3's to_uv.
UVTransform uvTransform(const Properties& p) {
  UVTransform t =
      UVTransform::scaleOffset(p.getFloat("uscale", 1.0f), p.getFloat("vscale", 1.0f),
                               p.getFloat("uoffset", 0.0f), p.getFloat("voffset", 0.0f));
  if (p.has("to_uv")) {
    const Transform toUv = p.getTransform("to_uv", Transform());
    const Matrix4& m = toUv.matrix();
    t = {float(m.m[0][0]), float(m.m[0][1]), float(m.m[0][3]),
         float(m.m[1][0]), float(m.m[1][1]), float(m.m[1][3])};
  }
  return t;
}

// The sRGB transfer function's inverse (IEC 61966-2-1).
float srgbToLinear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

BitmapTexture::Wrap wrapMode(const Properties& p, const char* name, const std::string& def) {
  std::string w =
      p.getEnum(name, def, {"repeat", "mirror", "clamp", "zero", "black", "one", "white"});
  if (w == "mirror") return BitmapTexture::Wrap::Mirror;
  if (w == "clamp") return BitmapTexture::Wrap::Clamp;
  if (w == "zero" || w == "black") return BitmapTexture::Wrap::Zero;
  if (w == "one" || w == "white") return BitmapTexture::Wrap::One;
  return BitmapTexture::Wrap::Repeat;
}

std::shared_ptr<const Texture> bitmap(PluginSpec& s) {
  const Properties& p = s.params.props;
  std::string name = p.getString("filename");
  SourceLoc at = p.locOf("filename");
  auto path = xml::resolvePath(name, at.file);
  if (!path) throwInput(at, "texture file '{}' not found", name);
  auto in = OIIO::ImageInput::open(*path);
  if (!in) throwInput(at, "texture file '{}': cannot read it: {}", name, OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const long long texels = 1LL * spec.width * spec.height;
  if (spec.width < 1 || spec.height < 1 || texels > kMaxTexels || spec.nchannels < 1)
    throwInput(at, "texture file '{}': {}x{} with {} channels is not an image haze takes", name,
               spec.width, spec.height, spec.nchannels);
  std::vector<float> data(size_t(texels) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    throwInput(at, "texture file '{}': {}", name, in->geterror());

  // gamma: 0 the file's own (sRGB for integer formats, linear for floating point), -1
  // sRGB, else the power that linearises; Mitsuba 3's raw: the values as they are.
  float gamma = p.getFloat("gamma", 0.0f);
  if (!std::isfinite(gamma) || (gamma < 0 && gamma != -1.0f))
    p.fail("gamma", fmt::format("is {}: 0 (the file's own), -1 (sRGB) or a positive power", gamma));
  bool integer = !spec.format.is_floating_point();
  if (p.getBool("raw", false)) gamma = 1.0f;
  if (gamma == 0) gamma = integer ? -1.0f : 1.0f;
  // channel: one channel of the file, as a grey texture.
  int channel = -1;
  if (p.has("channel")) {
    std::string c = p.getEnum("channel", "r", {"r", "g", "b", "a"});
    channel = c == "r" ? 0 : c == "g" ? 1 : c == "b" ? 2 : 3;
    if (channel >= spec.nchannels)
      p.fail("channel", fmt::format("is \"{}\": '{}' has {} channels", c, name, spec.nchannels));
  }
  std::vector<Color> px(static_cast<size_t>(texels));
  const bool alphaOnly = channel == 3 || (channel >= 0 && spec.alpha_channel == channel);
  for (size_t i = 0; i < px.size(); ++i) {
    const float* v = &data[i * size_t(spec.nchannels)];
    Color c = channel >= 0          ? Color(v[channel])
              : spec.nchannels >= 3 ? Color(v[0], v[1], v[2])
                                    : Color(v[0]);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(c[k]) || c[k] < 0)
        throwInput(at, "texture file '{}': texel ({}, {}) is {}: texels must be finite and >= 0",
                   name, long(i) % spec.width, long(i) / spec.width, c[k]);
      if (alphaOnly) continue;  // coverage is linear
      c[k] = gamma == -1.0f ? srgbToLinear(c[k]) : gamma == 1.0f ? c[k] : std::pow(c[k], gamma);
    }
    px[i] = c;
  }
  std::string filter = p.getEnum("filterType", "ewa", {"ewa", "trilinear", "nearest", "bilinear"});
  if (p.has("filterType") && (filter == "ewa" || filter == "trilinear"))
    logWarning(
        fmt::format("{}: texture '{}': haze filters bitmaps bilinearly, without MIP maps "
                    "({} would blur minified texels)",
                    p.locOf("filterType").str(), name, filter));
  p.getFloatInRange("maxAnisotropy", 20.0f, 0.0f, 1e30f);
  p.getBool("cache", false);
  std::string wrap = p.getString("wrapMode", "repeat");
  BitmapTexture::Wrap wu = wrapMode(p, "wrapModeU", wrap), wv = wrapMode(p, "wrapModeV", wrap);
  wrapMode(p, "wrapMode", "repeat");  // checks the shortcut's value too
  return std::make_shared<BitmapTexture>(spec.width, spec.height, std::move(px), wu, wv,
                                         filter == "nearest", uvTransform(p), name);
}

std::shared_ptr<const Texture> checkerboard(PluginSpec& s) {
  const Properties& p = s.params.props;
  return std::make_shared<CheckerboardTexture>(p.getNonNegativeColor("color0", Color(0.4f)),
                                               p.getNonNegativeColor("color1", Color(0.2f)),
                                               uvTransform(p));
}

std::shared_ptr<const Texture> scale(PluginSpec& s) {
  const Properties& p = s.params.props;
  std::vector<Child*> inner = takeChildren(s, "texture");
  if (inner.size() != 1)
    throwInput(inner.size() > 1 ? inner[1]->loc : s.loc,
               "<texture type=\"scale\"> scales exactly one texture (found {})", inner.size());
  return std::make_shared<ScaleTexture>(inner[0]->obj->texture, p.getColor("scale", Color(1.0f)));
}

}  // namespace

const std::vector<TextureRegistration>& textureRegistry() {
  static const std::vector<TextureRegistration> r = {
      {"bitmap", bitmap},
      {"checkerboard", checkerboard},
      {"scale", scale},
  };
  return r;
}

void Builder::buildTexture(PluginSpec& s, Object& o) {
  const TextureRegistration* r = findRegistration(textureRegistry(), s.type);
  if (!r) throwInput(s.loc, "unknown texture type '{}'", s.type);  // checkPluginType said so
  o.texture = r->build(s);
}

SpectrumParam textureParam(PluginSpec& s, const std::string& name, const Color& def, float lo,
                           float hi) {
  for (Child& c : s.children) {
    if (c.element != "texture" || c.name != name) continue;
    if (s.params.props.has(name))
      throwInput(c.loc, "<{} type=\"{}\">: '{}' is given as a value and as a texture", s.element,
                 s.type, name);
    c.used = true;
    const Texture& t = *c.obj->texture;
    if (t.minimum() < lo || t.maximum() > hi)
      throwInput(c.loc,
                 "<{} type=\"{}\">: the texture given as '{}' ({}) has values in [{}, {}]; "
                 "'{}' must be in [{}, {}]",
                 s.element, s.type, name, t.describe(), t.minimum(), t.maximum(), name, lo, hi);
    return SpectrumParam(c.obj->texture);
  }
  if (hi == kInfinity) return s.params.props.getNonNegativeColor(name, def);
  return getColorInRange(s.params.props, name, def, lo, hi);
}

}  // namespace haze::loader
