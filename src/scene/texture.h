// Textures: colours that vary over a surface with its (u, v) coordinates, as Mitsuba's
// 2D textures (bitmap, checkerboard, scale). A BSDF parameter that Mitsuba lets a
// texture drive is a SpectrumParam: a constant colour or a texture.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/vec.h"

namespace haze {

// The uv mapping before a lookup, an affine map: Mitsuba 0.6's (u uscale + uoffset,
// v vscale + voffset), or Mitsuba 3's to_uv transform.
struct UVTransform {
  float a = 1, b = 0, c = 0, d = 0, e = 1, f = 0;  // u' = a u + b v + c, v' = d u + e v + f
  static UVTransform scaleOffset(float us, float vs, float uo, float vo) {
    return {us, 0, uo, 0, vs, vo};
  }
  Vec2 apply(Vec2 uv) const { return {a * uv.x + b * uv.y + c, d * uv.x + e * uv.y + f}; }
};

class Texture {
 public:
  virtual ~Texture() = default;
  virtual Color eval(Vec2 uv) const = 0;
  // The smallest and largest value of any channel anywhere (for load-time range checks).
  virtual float minimum() const = 0;
  virtual float maximum() const = 0;
  // The mean over the texture (for sampling weights, as Mitsuba's getAverage()).
  virtual Color average() const = 0;
  virtual std::string describe() const = 0;
};

class CheckerboardTexture final : public Texture {
 public:
  CheckerboardTexture(const Color& c0, const Color& c1, const UVTransform& t)
      : c0_(c0), c1_(c1), uv_(t) {}
  Color eval(Vec2 uv) const override;
  float minimum() const override { return std::min(c0_.minValue(), c1_.minValue()); }
  float maximum() const override { return std::max(c0_.maxValue(), c1_.maxValue()); }
  Color average() const override { return (c0_ + c1_) * 0.5f; }
  std::string describe() const override;

 private:
  Color c0_, c1_;
  UVTransform uv_;
};

// A bitmap image in linear values, looked up bilinearly (or at the nearest texel), top
// row at v = 0 as Mitsuba's bitmap.
class BitmapTexture final : public Texture {
 public:
  enum class Wrap { Repeat, Mirror, Clamp, Zero, One };
  BitmapTexture(int width, int height, std::vector<Color> texels, Wrap wrapU, Wrap wrapV,
                bool nearest, const UVTransform& t, std::string name);
  Color eval(Vec2 uv) const override;
  float minimum() const override { return min_; }
  float maximum() const override { return max_; }
  Color average() const override { return mean_; }
  std::string describe() const override;

 private:
  // The texel at integer coordinates under the wrap modes (Zero / One outside).
  Color texel(long x, long y) const;
  int w_, h_;
  std::vector<Color> texels_;
  Wrap wrapU_, wrapV_;
  bool nearest_;
  UVTransform uv_;
  std::string name_;
  float min_ = 0, max_ = 0;
  Color mean_;
};

// A texture times a constant colour.
class ScaleTexture final : public Texture {
 public:
  ScaleTexture(std::shared_ptr<const Texture> inner, const Color& scale)
      : inner_(std::move(inner)), scale_(scale) {}
  Color eval(Vec2 uv) const override { return inner_->eval(uv) * scale_; }
  float minimum() const override;
  float maximum() const override;
  Color average() const override { return inner_->average() * scale_; }
  std::string describe() const override;

 private:
  std::shared_ptr<const Texture> inner_;
  Color scale_;
};

// A constant colour, or a texture evaluated at the surface point's uv.
class SpectrumParam {
 public:
  SpectrumParam(const Color& c = Color(0.0f)) : c_(c) {}  // NOLINT: implicit on purpose
  explicit SpectrumParam(std::shared_ptr<const Texture> t) : c_(t->average()), t_(std::move(t)) {}
  Color at(Vec2 uv) const { return t_ ? t_->eval(uv) : c_; }
  // The constant, or the texture's average.
  const Color& average() const { return c_; }
  bool textured() const { return t_ != nullptr; }
  std::string describe() const;

 private:
  Color c_;
  std::shared_ptr<const Texture> t_;
};

}  // namespace haze
