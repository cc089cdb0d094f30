#include "scene/medium.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace haze {

MediumSample Medium::sampleDistance(const Ray& ray, float tMax, Rng& rng) const {
  int channel = std::min(int(rng.next1D() * 3.0f), 2);
  FlightSample fs = sampleFlight(ray, tMax, channel, rng);
  float pdf = (fs.pdf / fs.heroPdf).average();
  return {fs.scattered, fs.t, pdf > 0 && fs.heroPdf > 0 ? fs.f / fs.heroPdf / pdf : Color(0.0f)};
}

HomogeneousMedium::HomogeneousMedium(const Color& sigmaA, const Color& sigmaS)
    : sigmaA_(sigmaA), sigmaS_(sigmaS), sigmaT_(sigmaA + sigmaS) {}

void HomogeneousMedium::setCoefficients(const Color& sigmaA, const Color& sigmaS) {
  sigmaA_ = sigmaA;
  sigmaS_ = sigmaS;
  sigmaT_ = sigmaA + sigmaS;
}

Color HomogeneousMedium::transmittance(float d) const {
  if (d >= kInfinity) {
    Color r;
    for (int c = 0; c < 3; ++c) r[c] = sigmaT_[c] > 0 ? 0.0f : 1.0f;
    return r;
  }
  // A grey sigma_t (the common case, e.g. the Smoky Cornell Box) takes one exp, not
  // three: the same value in each channel, bit for bit.
  if (sigmaT_.r == sigmaT_.g && sigmaT_.g == sigmaT_.b) return Color(std::exp(sigmaT_.r * -d));
  return exp(sigmaT_ * -d);
}

float HomogeneousMedium::extent(const Ray&) const {
  const float st = sigmaT_.minValue();
  return st > 0 ? 13.8155f / st : kInfinity;  // -ln(1e-6) / sigma_t
}

Color HomogeneousMedium::transmittance(const Ray&, float tMax, Rng&) const {
  return transmittance(tMax);
}

FlightSample HomogeneousMedium::sampleFlight(const Ray&, float tMax, int hero, Rng& rng) const {
  FlightSample fs;
  float st = sigmaT_[hero], u = rng.next1D();
  float t = st > 0 ? -std::log1p(-u) / st : kInfinity;
  if (t < tMax) {
    Color tr = transmittance(t);
    fs.scattered = true;
    fs.t = t;
    fs.f = tr * sigmaS_;
    fs.pdf = tr * sigmaT_;
  } else {
    fs.t = tMax;
    fs.f = fs.pdf = transmittance(tMax);
  }
  fs.heroPdf = fs.pdf[hero];
  return fs;
}

std::string HomogeneousMedium::describe() const {
  Color albedo;
  for (int c = 0; c < 3; ++c) albedo[c] = sigmaT_[c] > 0 ? sigmaS_[c] / sigmaT_[c] : 0.0f;
  return fmt::format(
      "homogeneous sigmaA=({}, {}, {}) sigmaS=({}, {}, {}) albedo=({:.3g}, {:.3g}, "
      "{:.3g}) phase={}",
      sigmaA_.r, sigmaA_.g, sigmaA_.b, sigmaS_.r, sigmaS_.g, sigmaS_.b, albedo.r, albedo.g,
      albedo.b, phase_->describe());
}

HeterogeneousMedium::HeterogeneousMedium(std::shared_ptr<const Volume> density,
                                         std::shared_ptr<const Volume> albedo, float scale,
                                         int majorantCells)
    : density_(std::move(density)),
      albedo_(std::move(albedo)),
      chromatic_(density_->channels() > 1) {
  bounds_ = density_->bounds();
  bool bounded = true;
  for (int a = 0; a < 3; ++a)
    bounded = bounded && bounds_.lo[a] > -kInfinity && bounds_.hi[a] < kInfinity &&
              bounds_.hi[a] > bounds_.lo[a];
  if (bounded) {
    const std::array<int, 3> n = density_->resolution();
    for (int a = 0; a < 3; ++a)
      res_[a] = majorantCells > 0 ? majorantCells : std::clamp(n[a] / 4, 1, 64);
    for (int a = 0; a < 3; ++a) cellSize_[a] = (bounds_.hi[a] - bounds_.lo[a]) / float(res_[a]);
    grid_ = true;
  }
  setScale(scale);
}

void HeterogeneousMedium::setScale(float scale) {
  scale_ = scale;
  majorant_ = scale_ * density_->maxFloat();
  if (!grid_) return;
  cellMajorant_ = density_->cellMaxima(bounds_, res_[0], res_[1], res_[2]);
  for (float& m : cellMajorant_) m *= scale_;
}

float HeterogeneousMedium::majorantAt(const Vec3& p) const {
  if (!grid_) return majorant_;
  int c[3];
  for (int a = 0; a < 3; ++a) {
    if (p[a] < bounds_.lo[a] || p[a] > bounds_.hi[a]) return 0.0f;
    c[a] = std::clamp(int((p[a] - bounds_.lo[a]) / cellSize_[a]), 0, res_[a] - 1);
  }
  return cellMajorant_[(size_t(c[2]) * size_t(res_[1]) + size_t(c[1])) * size_t(res_[0]) +
                       size_t(c[0])];
}

float HeterogeneousMedium::extent(const Ray& ray) const {
  float t0, t1;
  return clip(ray, kInfinity, t0, t1) ? t1 : 0.0f;
}

bool HeterogeneousMedium::clip(const Ray& ray, float tMax, float& t0, float& t1) const {
  t0 = 0;
  t1 = tMax;
  for (int a = 0; a < 3; ++a) {
    if (bounds_.lo[a] <= -kInfinity && bounds_.hi[a] >= kInfinity) continue;
    float o = ray.o[a], d = ray.d[a];
    if (d == 0) {
      if (o < bounds_.lo[a] || o > bounds_.hi[a]) return false;
      continue;
    }
    float inv = 1.0f / d;
    float ta = (bounds_.lo[a] - o) * inv, tb = (bounds_.hi[a] - o) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

template <class F>
void HeterogeneousMedium::traverse(const Ray& ray, float t0, float t1, F&& f) const {
  if (!grid_) {
    f(t0, t1, majorant_);
    return;
  }
  // 3D digital differential analyser over the majorant cells (Amanatides & Woo 1987).
  Vec3 p = ray.at(0.5f * (t0 + std::min(t1, t0 + 1e-3f * cellSize_.x)));
  int c[3], stepDir[3];
  float tNext[3], tDelta[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = std::clamp(int((p[a] - bounds_.lo[a]) / cellSize_[a]), 0, res_[a] - 1);
    float d = ray.d[a];
    if (d > 0) {
      stepDir[a] = 1;
      tNext[a] = (bounds_.lo[a] + float(c[a] + 1) * cellSize_[a] - ray.o[a]) / d;
      tDelta[a] = cellSize_[a] / d;
    } else if (d < 0) {
      stepDir[a] = -1;
      tNext[a] = (bounds_.lo[a] + float(c[a]) * cellSize_[a] - ray.o[a]) / d;
      tDelta[a] = -cellSize_[a] / d;
    } else {
      stepDir[a] = 0;
      tNext[a] = kInfinity;
      tDelta[a] = kInfinity;
    }
  }
  float t = t0;
  for (int guard = 0; guard < 3 * (res_[0] + res_[1] + res_[2]) + 3; ++guard) {
    int axis = tNext[0] < tNext[1] ? (tNext[0] < tNext[2] ? 0 : 2) : (tNext[1] < tNext[2] ? 1 : 2);
    float tb = std::min(std::max(tNext[axis], t), t1);
    float m = cellMajorant_[(size_t(c[2]) * size_t(res_[1]) + size_t(c[1])) * size_t(res_[0]) +
                            size_t(c[0])];
    if (tb > t && !f(t, tb, m)) return;
    if (tb >= t1) return;
    t = tb;
    c[axis] += stepDir[axis];
    if (c[axis] < 0 || c[axis] >= res_[axis]) return;
    tNext[axis] += tDelta[axis];
  }
}

template <class F>
void HeterogeneousMedium::track(const Ray& ray, float t0, float t1, Rng& rng, F&& f) const {
  // Tentative collisions at each cell's majorant rate; restarting at a cell's exit is
  // exact, the exponential being memoryless. f(t, x, sigma_t(x), majorant) returns false
  // to stop; sigma_t is a Color.
  traverse(ray, t0, t1, [&](float ta, float tb, float m) {
    if (m <= 0) return true;
    const float inv = 1.0f / m;
    float t = ta;
    for (int i = 0; i < (1 << 20); ++i) {
      t -= std::log1p(-rng.next1D()) * inv;
      if (t >= tb) return true;
      Vec3 x = ray.at(t);
      if (!f(t, x, sigmaT(x), m)) return false;
    }
    return true;
  });
}

FlightSample HeterogeneousMedium::sampleFlight(const Ray& ray, float tMax, int hero,
                                               Rng& rng) const {
  FlightSample fs;
  fs.t = tMax;
  float t0, t1;
  if (majorant_ <= 0 || !clip(ray, tMax, t0, t1)) return fs;
  // Delta tracking by the hero channel: a tentative collision is real with probability
  // sigma_t,h / majorant. Channel k would have made the same events with probabilities
  // sigma_t,k / majorant (real) and 1 - sigma_t,k / majorant (null); the majorant's
  // exponentials are the same for every channel and cancel (null-collision spectral
  // MIS: Miller et al. 2019, eq. 20's ratio form as in pbrt-v4). The values come out
  // relative to the hero's density (heroPdf 1), which keeps long runs of null events
  // from underflowing. With a grey density every ratio is 1: the collision weight is
  // the albedo, as in plain delta tracking.
  Color ratio(1.0f);  // each channel's density of the null events so far over the hero's
  track(ray, t0, t1, rng, [&](float t, const Vec3& x, const Color& st, float m) {
    if (rng.next1D() * m < st[hero]) {
      fs.scattered = true;
      fs.t = t;
      Color r = chromatic_ ? ratio * (st / st[hero]) : ratio;
      fs.f = r * albedo_->lookupColor(x);
      fs.pdf = r;
      return false;
    }
    if (chromatic_) ratio *= (Color(m) - st) / (m - st[hero]);
    return true;
  });
  if (!fs.scattered) fs.f = fs.pdf = ratio;
  return fs;
}

Color HeterogeneousMedium::transmittance(const Ray& ray, float tMax, Rng& rng) const {
  float t0, t1;
  if (majorant_ <= 0 || !clip(ray, tMax, t0, t1)) return Color(1.0f);
  // Ratio tracking: the product of (1 - sigma_t / majorant) at the tentative collisions,
  // per channel.
  Color tr(1.0f);
  track(ray, t0, t1, rng, [&](float, const Vec3&, const Color& st, float m) {
    tr *= Color(1.0f) - st / m;
    return tr.maxValue() > 0;
  });
  for (int c = 0; c < 3; ++c) tr[c] = std::max(tr[c], 0.0f);
  return tr;
}

Color HeterogeneousMedium::sigmaT(const Vec3& p) const {
  // The density ends at its bounds (a Mitsuba 3 grid's lookups would go on past them).
  for (int a = 0; a < 3; ++a)
    if (p[a] < bounds_.lo[a] || p[a] > bounds_.hi[a]) return Color(0.0f);
  return chromatic_ ? density_->lookupColor(p) * scale_ : Color(scale_ * density_->lookupFloat(p));
}

Color HeterogeneousMedium::sigmaS(const Vec3& p) const {
  return sigmaT(p) * albedo_->lookupColor(p);
}

std::string HeterogeneousMedium::describe() const {
  return fmt::format(
      "heterogeneous density={} albedo={} scale={} majorant={} ({}x{}x{} majorant cells) "
      "phase={}",
      density_->describe(), albedo_->describe(), scale_, majorant_, res_[0], res_[1], res_[2],
      phase_->describe());
}

}  // namespace haze
