// Mitsuba's `envmap` emitter: an infinitely distant light whose radiance is a
// latitude-longitude image, importance-sampled by luminance.
#pragma once
#include <string>
#include <vector>

#include "scene/light.h"

namespace haze {

// A piecewise-constant density on [0, 1) from non-negative cell weights.
class PiecewiseConstant1D {
 public:
  PiecewiseConstant1D() = default;
  explicit PiecewiseConstant1D(std::vector<float> weights);
  // A point of [0, 1) drawn in proportion to the weights; *cell is its cell and *pdf the
  // density there (weight / mean weight). All-zero weights: uniform.
  float sample(float u, int* cell, float* pdf) const;
  float pdf(int cell) const { return mean_ > 0 ? float(w_[size_t(cell)] / mean_) : 1.0f; }
  double total() const { return total_; }
  int size() const { return int(w_.size()); }

 private:
  std::vector<float> w_;
  std::vector<double> cdf_;  // size() + 1 entries, from 0 to 1
  double total_ = 0, mean_ = 0;
};

// The map's frame is Mitsuba 0.6's (src/emitters/envmap.cpp): for a direction d toward
// the light, in the map's own frame (world directions through the inverse of toWorld),
//   u = atan2(d.x, -d.z) / (2 pi),  v = acos(d.y) / pi,
// so +y is up (the top row of the image, v = 0), u = 0 (the left and right edges) lies
// toward -z, u = 1/4 toward +x, u = 1/2 (the middle column) toward +z, u = 3/4 toward -x.
// Texel (i, j) is centred on ((i + 0.5) / width, (j + 0.5) / height); lookups are
// bilinear between texel centres, wrapping in u and clamped in v.
class EnvironmentMap final : public Light {
 public:
  // `pixels`: linear RGB radiance (the scale applied), row-major, top row first, every
  // value finite and >= 0. Only toWorld's rotation is used (the loader checks that its
  // linear part is a rotation, possibly with a mirror and a uniform scale).
  EnvironmentMap(int width, int height, std::vector<Color> pixels, const Transform& toWorld,
                 std::string name);

  LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const override;
  float pdfLi(const Vec3& ref, const Vec3& wi, const Vec3& pL, const Vec3& nL) const override;
  Color Le(const Vec3& nL, const Vec3& w) const override;
  EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const override;
  Color power() const override;
  bool isDelta() const override { return false; }
  bool isInfinite() const override { return true; }
  void preprocess(const Bounds3& b) override;
  std::string describe() const override;

  // Mitsuba's (u, v) of a unit direction in the map's frame, u in (-1/2, 1/2], and back.
  static Vec2 uvOf(const Vec3& local);
  static Vec3 directionOf(Vec2 uv);
  Vec3 toLocal(const Vec3& world) const;
  Vec3 toWorld(const Vec3& local) const;
  // Bilinear lookup at (u, v) (any u: it wraps).
  Color lookup(Vec2 uv) const;
  // The radiance arriving from world direction wi (pointing toward the light).
  Color radianceFrom(const Vec3& wi) const { return lookup(uvOf(toLocal(wi))); }
  // A world direction toward the light, drawn in proportion to luminance, and its
  // solid-angle density (0: a void sample).
  Vec3 sampleDirection(Vec2 u, float* pdf) const;
  // The solid-angle density of sampleDirection for world direction wi.
  float pdfDirection(const Vec3& wi) const;
  // The density of sampleDirection over the (u, v) square at (u, v).
  float pdfUV(Vec2 uv) const;
  // The integral of the radiance over the sphere of directions, per channel.
  const Color& radianceIntegral() const { return integral_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  const Color& texel(int x, int y) const { return px_[size_t(y) * size_t(w_) + size_t(x)]; }
  void buildDistribution();
  void computeIntegral();

  int w_, h_;
  std::vector<Color> px_;
  Vec3 ex_, ey_, ez_;  // the map's axes in world space (toWorld's rotation)
  std::string name_;
  PiecewiseConstant1D rows_;
  std::vector<PiecewiseConstant1D> cols_;  // one per row
  Color integral_;
  Vec3 center_;
  float radius_ = 1;
};

}  // namespace haze
