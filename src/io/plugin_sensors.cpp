// <sensor> with its <film> (and the film's <rfilter>) and <sampler>.
#include <fmt/format.h>

#include <cmath>

#include "core/log.h"
#include "io/plugins.h"

namespace haze::loader {

namespace {

constexpr int kMaxFilmSide = 16384;
constexpr long long kMaxFilmPixels = 1LL << 26;

// Mitsuba forbids scale in a perspective camera's toWorld (mirroring is allowed).
bool hasScale(const Transform& t) {
  for (int j = 0; j < 3; ++j) {
    double l2 = 0;
    for (int i = 0; i < 3; ++i) l2 += t.matrix().m[i][j] * t.matrix().m[i][j];
    if (std::abs(std::sqrt(l2) - 1.0) > 1e-3) return true;
  }
  return false;
}

// Mitsuba's focalLength: "NNmm" of 35 mm film, i.e. a diagonal field of view over the
// 36 x 24 mm frame's diagonal.
float focalLengthToDiagonalFov(const Properties& p) {
  std::string f = p.getString("focalLength", "50mm");
  std::string num =
      f.size() > 2 && f.compare(f.size() - 2, 2, "mm") == 0 ? f.substr(0, f.size() - 2) : f;
  char* end = nullptr;
  double v = std::strtod(num.c_str(), &end);
  if (num.empty() || end != num.c_str() + num.size() || !std::isfinite(v) || !(v > 0))
    p.fail("focalLength", fmt::format("is \"{}\": expected a positive length like \"50mm\"", f));
  return float(2.0 * std::atan(std::sqrt(36.0 * 36.0 + 24.0 * 24.0) / (2.0 * v)) * 180.0 / M_PI);
}

}  // namespace

void Builder::buildSensor(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  if (Child* f = takeOne(s, "film")) o.film = f->obj->film;
  if (Child* sm = takeOne(s, "sampler")) o.sampleCount = sm->obj->sampleCount;
  const Medium* medium = nullptr;
  if (Child* m = takeOne(s, "medium")) medium = m->obj->medium.get();

  Transform toWorld = p.getTransform("toWorld", Transform());
  float nearClip = p.getFloatInRange("nearClip", 1e-2f, 0.0f, 1e30f, true, false);
  float farClip = p.getFloat("farClip", 1e4f);
  if (!(farClip > nearClip))
    p.fail("farClip", fmt::format("is {}: must be greater than nearClip ({})", farClip, nearClip));
  const int w = o.film.width, h = o.film.height;
  if (s.type == "perspective") {
    if (hasScale(toWorld))
      p.fail("toWorld", "must not contain a scale factor for a perspective camera (as in Mitsuba)");
    float fovX;
    if (p.has("fov")) {
      if (p.has("focalLength")) p.fail("focalLength", "and 'fov' cannot both be given");
      float fov = p.getFloatInRange("fov", 90.0f, 0.0f, 180.0f, true, true);
      std::string axis = p.getEnum("fovAxis", "x", {"x", "y", "diagonal", "smaller", "larger"});
      fovX = horizontalFov(fov, axis, w, h);
    } else {
      p.declare("fovAxis");  // Mitsuba: used only with fov
      fovX = horizontalFov(focalLengthToDiagonalFov(p), "diagonal", w, h);
    }
    if (!(fovX > 0 && fovX < 180))
      p.fail(p.has("fov") ? "fov" : "focalLength",
             fmt::format("gives a horizontal field of view of {} degrees, outside (0, 180)", fovX));
    o.camera.emplace(Camera::Kind::Perspective, toWorld, w, h, fovX, nearClip, farClip);
  } else {
    o.camera.emplace(Camera::Kind::Orthographic, toWorld, w, h, 0.0f, nearClip, farClip);
  }
  o.camera->medium = medium;
}

void Builder::buildFilm(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  auto side = [&](const char* name, int def) {
    int v = p.getInt(name, def);
    if (v < 1 || v > kMaxFilmSide)
      p.fail(name, fmt::format("is {}: absurd film size (each side in [1, {}], at most {} "
                               "pixels)",
                               v, kMaxFilmSide, kMaxFilmPixels));
    return v;
  };
  o.film.width = side("width", 768);
  o.film.height = side("height", 576);
  if (1LL * o.film.width * o.film.height > kMaxFilmPixels)
    p.fail("height", fmt::format("gives {} x {}: absurd film size (at most {} pixels)",
                                 o.film.width, o.film.height, kMaxFilmPixels));
  o.film.ldr = s.type == "ldrfilm";
  if (Child* f = takeOne(s, "rfilter")) o.film.filter = f->obj->filter;
}

void Builder::buildRFilter(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  FilmFilter f;
  if (s.type == "box") {
    f.kind = FilmFilter::Kind::Box;
    f.radius = p.getFloatInRange("radius", 0.5f, 0.0f, 1e30f, true, false);
  } else if (s.type == "tent") {
    f.kind = FilmFilter::Kind::Tent;
    f.radius = p.getFloatInRange("radius", 1.0f, 0.0f, 1e30f, true, false);
  } else if (s.type == "gaussian") {
    f.kind = FilmFilter::Kind::Gaussian;
    f.stddev = p.getFloatInRange("stddev", 0.5f, 0.0f, 1e30f, true, false);
    f.radius = 4.0f * f.stddev;
  } else {
    logWarning(fmt::format("{}: rfilter '{}' is not supported; using a gaussian (stddev 0.5)",
                           s.loc.str(), s.type));
  }
  o.filter = f;
}

void Builder::buildSampler(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  o.sampleCount = p.getIntInRange("sampleCount", 4, 1, 1 << 30);
  if (s.type != "independent") {
    logWarning(fmt::format("{}: sampler '{}' is treated as 'independent' (with its sampleCount)",
                           s.loc.str(), s.type));
  }
}

Camera Builder::defaultCamera(const Bounds3& b, const Film& film) {
  // As Mitsuba: a 45 degree perspective view along +z that sees the scene's extent in x and y.
  Vec3 lo = b.lo, hi = b.hi;
  if (!(lo.x <= hi.x)) lo = hi = Vec3(0.0f);
  Vec3 center = (lo + hi) * 0.5f, ext = hi - lo;
  float distance = std::max(ext.x, ext.y) / (2.0f * std::tan(22.5f * kPi / 180.0f));
  if (!(distance > 0)) distance = 1.0f;
  Transform toWorld = Transform::translate({center.x, center.y, lo.z - distance});
  float farClip = std::max(1e4f, 10.0f * (distance + ext.z));
  return Camera(Camera::Kind::Perspective, toWorld, film.width, film.height, 45.0f,
                distance * 1e-2f, farClip);
}

}  // namespace haze::loader
