// Emitters: what next-event estimation samples (sampleLi) and what photon tracing
// emits (sampleEmission).
#pragma once
#include <string>

#include "core/color.h"
#include "core/error.h"
#include "core/transform.h"
#include "core/vec.h"

namespace haze {

struct Shape;
class Medium;

struct LightSample {
  Vec3 wi;                 // from the reference point toward the light
  float dist = kInfinity;  // distance to the light point (kInfinity: at infinity)
  Color Li;                // incident radiance (delta lights: intensity / d^2 or irradiance)
  float pdf = 0;           // solid-angle density; 1 for delta lights
  bool delta = false;
};

struct EmissionSample {
  Ray ray;
  Color weight;  // emitted flux carried by this sample: Le cos / (pdf_pos pdf_dir)
  Vec3 n{0.0f};  // surface normal at the origin (area lights), zero otherwise
};

class Light {
 public:
  virtual ~Light() = default;
  virtual LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const = 0;
  // Solid-angle density sampleLi would have for the point pL (normal nL) on the light,
  // or for direction wi toward an infinite light.
  virtual float pdfLi(const Vec3& ref, const Vec3& wi, const Vec3& pL, const Vec3& nL) const {
    (void)ref, (void)wi, (void)pL, (void)nL;
    return 0.0f;
  }
  // Radiance leaving point pL with normal nL toward direction w (area lights), or
  // arriving along direction -w from infinity (environment).
  virtual Color Le(const Vec3& nL, const Vec3& w) const {
    (void)nL, (void)w;
    return Color(0.0f);
  }
  virtual EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const = 0;
  virtual Color power() const = 0;
  virtual bool isDelta() const = 0;
  virtual bool isInfinite() const { return false; }
  // Whether sampleLi can reach the light. One it cannot (a collimated beam) reaches the
  // image only through photons, so the photon tracer stores its unscattered photons too.
  virtual bool sampledDirectly() const { return true; }
  virtual void preprocess(const Bounds3& sceneBounds) { (void)sceneBounds; }
  virtual std::string describe() const = 0;

  const Medium* medium = nullptr;  // the medium the light sits in
  std::string id;
  SourceLoc loc;  // where the scene file declares it
};

class PointLight final : public Light {
 public:
  PointLight(const Vec3& p, const Color& intensity) : p_(p), I_(intensity) {}
  LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const override;
  EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const override;
  Color power() const override;
  bool isDelta() const override { return true; }
  std::string describe() const override;
  const Vec3& position() const { return p_; }

 private:
  Vec3 p_;
  Color I_;
};

// Spot light at toWorld's origin along its +z; full intensity inside beamWidth, falling
// linearly in angle to zero at cutoffAngle (Mitsuba's spot).
class SpotLight final : public Light {
 public:
  SpotLight(const Transform& toWorld, const Color& intensity, float cutoffDeg, float beamDeg);
  LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const override;
  EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const override;
  Color power() const override;
  bool isDelta() const override { return true; }
  std::string describe() const override;
  float falloff(float cosTheta) const;
  float cosCutoff() const { return cosCutoff_; }
  const Vec3& position() const { return p_; }

 private:
  Vec3 p_;
  Frame frame_;
  Color I_;
  float cutoff_, beam_, cosCutoff_, cosBeam_;
};

class DirectionalLight final : public Light {
 public:
  DirectionalLight(const Vec3& direction, const Color& irradiance)
      : d_(normalize(direction)), E_(irradiance) {}
  LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const override;
  EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const override;
  Color power() const override;
  bool isDelta() const override { return true; }
  bool isInfinite() const override { return true; }
  void preprocess(const Bounds3& b) override;
  std::string describe() const override;

 private:
  Vec3 d_;  // direction light travels
  Color E_;
  Vec3 center_;
  float radius_ = 1;
};

// A collimated beam (Mitsuba's collimated): flux `power` along one ray, the limit of a
// spot light as its cone closes. Its position and direction are both deltas, so neither
// next-event estimation nor a camera path reaches it: only photons carry its light.
class CollimatedLight final : public Light {
 public:
  CollimatedLight(const Ray& beam, const Color& power) : beam_(beam), P_(power) {}
  LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const override;
  EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const override;
  Color power() const override { return P_; }
  bool isDelta() const override { return true; }
  bool sampledDirectly() const override { return false; }
  std::string describe() const override;

 private:
  Ray beam_;
  Color P_;
};

class ConstantEnvironment final : public Light {
 public:
  explicit ConstantEnvironment(const Color& radiance) : L_(radiance) {}
  LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const override;
  float pdfLi(const Vec3& ref, const Vec3& wi, const Vec3& pL, const Vec3& nL) const override;
  Color Le(const Vec3& nL, const Vec3& w) const override;
  EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const override;
  Color power() const override;
  bool isDelta() const override { return false; }
  bool isInfinite() const override { return true; }
  void preprocess(const Bounds3& b) override;
  std::string describe() const override;

 private:
  Color L_;
  Vec3 center_;
  float radius_ = 1;
};

// A diffuse area emitter on a shape: radiance L leaves the side the normal points to.
class AreaLight final : public Light {
 public:
  AreaLight(const Shape* shape, const Color& radiance) : shape_(shape), L_(radiance) {}
  LightSample sampleLi(const Vec3& ref, Vec2 u, float uSel) const override;
  float pdfLi(const Vec3& ref, const Vec3& wi, const Vec3& pL, const Vec3& nL) const override;
  Color Le(const Vec3& nL, const Vec3& w) const override;
  EmissionSample sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const override;
  Color power() const override;
  bool isDelta() const override { return false; }
  std::string describe() const override;
  const Shape* shape() const { return shape_; }

 private:
  const Shape* shape_;
  Color L_;
};

}  // namespace haze
