#include "scene/light.h"

#include <fmt/format.h>

#include <cmath>

#include "core/sampling.h"
#include "geometry/shape.h"

namespace haze {
namespace {
std::string colorStr(const Color& c) { return fmt::format("({}, {}, {})", c.r, c.g, c.b); }
std::string vecStr(const Vec3& c) { return fmt::format("({}, {}, {})", c.x, c.y, c.z); }
}  // namespace

// --- point ---
namespace {
// Geometry of a point emitter at p seen from ref; Li holds 1/d^2, to be scaled by the
// intensity toward ref.
LightSample pointEmitterSample(const Vec3& p, const Vec3& ref) {
  LightSample s;
  Vec3 d = p - ref;
  float d2 = lengthSquared(d);
  s.dist = std::sqrt(d2);
  s.wi = d / s.dist;
  s.Li = Color(1.0f / d2);
  s.pdf = 1;
  s.delta = true;
  return s;
}
}  // namespace

LightSample PointLight::sampleLi(const Vec3& ref, Vec2, float) const {
  LightSample s = pointEmitterSample(p_, ref);
  s.Li *= I_;
  return s;
}
EmissionSample PointLight::sampleEmission(Vec2, Vec2 uDir, float) const {
  return {{p_, sampleUniformSphere(uDir)}, I_ * (4.0f * kPi)};
}
Color PointLight::power() const { return I_ * (4.0f * kPi); }
std::string PointLight::describe() const {
  return "point position=" + vecStr(p_) + " intensity=" + colorStr(I_);
}

// --- spot ---
SpotLight::SpotLight(const Transform& toWorld, const Color& intensity, float cutoffDeg,
                     float beamDeg)
    : p_(toWorld.point({0, 0, 0})),
      frame_(normalize(toWorld.vector({0, 0, 1}))),
      I_(intensity),
      cutoff_(cutoffDeg * kPi / 180.0f),
      beam_(beamDeg * kPi / 180.0f) {
  cosCutoff_ = std::cos(cutoff_);
  cosBeam_ = std::cos(beam_);
}
float SpotLight::falloff(float cosTheta) const {
  if (cosTheta <= cosCutoff_) return 0.0f;
  if (cosTheta >= cosBeam_) return 1.0f;
  float theta = std::acos(std::clamp(cosTheta, -1.0f, 1.0f));
  return (cutoff_ - theta) / (cutoff_ - beam_);
}
LightSample SpotLight::sampleLi(const Vec3& ref, Vec2, float) const {
  LightSample s = pointEmitterSample(p_, ref);
  s.Li *= I_ * falloff(dot(-s.wi, frame_.n));
  return s;
}
EmissionSample SpotLight::sampleEmission(Vec2, Vec2 uDir, float) const {
  Vec3 local = sampleUniformCone(uDir, cosCutoff_);
  return {{p_, frame_.toWorld(local)}, I_ * (falloff(local.z) / uniformConePdf(cosCutoff_))};
}
Color SpotLight::power() const {
  // 2 pi integral of falloff(theta) sin(theta) dtheta over [0, cutoff], by quadrature.
  const int n = 1024;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    double th = (i + 0.5) * cutoff_ / n;
    sum += falloff(float(std::cos(th))) * std::sin(th);
  }
  return I_ * float(2.0 * M_PI * sum * cutoff_ / n);
}
std::string SpotLight::describe() const {
  return fmt::format("spot position={} direction={} intensity={} cutoffAngle={} beamWidth={}",
                     vecStr(p_), vecStr(frame_.n), colorStr(I_), cutoff_ * 180.0f / kPi,
                     beam_ * 180.0f / kPi);
}

// --- directional ---
LightSample DirectionalLight::sampleLi(const Vec3&, Vec2, float) const {
  LightSample s;
  s.wi = -d_;
  s.dist = kInfinity;
  s.Li = E_;
  s.pdf = 1;
  s.delta = true;
  return s;
}
void DirectionalLight::preprocess(const Bounds3& b) {
  center_ = b.empty() ? Vec3(0.0f) : b.center();
  radius_ = std::max(b.boundingRadius(), 1e-3f) * 1.01f;
}
EmissionSample DirectionalLight::sampleEmission(Vec2 uPos, Vec2, float) const {
  Frame f(d_);
  Vec2 disk = sampleConcentricDisk(uPos);
  Vec3 o = center_ + (f.s * disk.x + f.t * disk.y) * radius_ - d_ * radius_;
  return {{o, d_}, E_ * (kPi * radius_ * radius_)};
}
Color DirectionalLight::power() const { return E_ * (kPi * radius_ * radius_); }
std::string DirectionalLight::describe() const {
  return "directional direction=" + vecStr(d_) + " irradiance=" + colorStr(E_);
}

// --- collimated beam ---
LightSample CollimatedLight::sampleLi(const Vec3&, Vec2, float) const {
  return {};  // pdf 0: no point off the beam receives its light directly
}
EmissionSample CollimatedLight::sampleEmission(Vec2, Vec2, float) const {
  return {beam_, P_};  // every photon leaves along the beam with the whole power
}
std::string CollimatedLight::describe() const {
  return "collimated origin=" + vecStr(beam_.o) + " direction=" + vecStr(beam_.d) +
         " power=" + colorStr(P_);
}

// --- constant environment ---
LightSample ConstantEnvironment::sampleLi(const Vec3&, Vec2 u, float) const {
  LightSample s;
  s.wi = sampleUniformSphere(u);
  s.dist = kInfinity;
  s.Li = L_;
  s.pdf = uniformSpherePdf();
  return s;
}
float ConstantEnvironment::pdfLi(const Vec3&, const Vec3&, const Vec3&, const Vec3&) const {
  return uniformSpherePdf();
}
Color ConstantEnvironment::Le(const Vec3&, const Vec3&) const { return L_; }
void ConstantEnvironment::preprocess(const Bounds3& b) {
  center_ = b.empty() ? Vec3(0.0f) : b.center();
  radius_ = std::max(b.boundingRadius(), 1e-3f) * 1.01f;
}
EmissionSample ConstantEnvironment::sampleEmission(Vec2 uPos, Vec2 uDir, float) const {
  Vec3 d = sampleUniformSphere(uDir);
  Frame f(d);
  Vec2 disk = sampleConcentricDisk(uPos);
  Vec3 o = center_ + (f.s * disk.x + f.t * disk.y) * radius_ - d * radius_;
  // weight = L / (pdf_dir * pdf_pos) = L * 4 pi * pi R^2.
  return {{o, d}, L_ * (4.0f * kPi * kPi * radius_ * radius_)};
}
Color ConstantEnvironment::power() const { return L_ * (4.0f * kPi * kPi * radius_ * radius_); }
std::string ConstantEnvironment::describe() const { return "constant radiance=" + colorStr(L_); }

// --- area ---
LightSample AreaLight::sampleLi(const Vec3& ref, Vec2 u, float uSel) const {
  LightSample s;
  Shape::AreaSample a = shape_->sampleArea(u, uSel);
  Vec3 d = a.p - ref;
  float d2 = lengthSquared(d);
  if (d2 <= 0) return s;
  s.dist = std::sqrt(d2);
  s.wi = d / s.dist;
  float cosL = dot(a.n, -s.wi);
  if (cosL <= 0) return s;  // back side: emits nothing, pdf 0 marks the sample void
  s.pdf = d2 / (cosL * shape_->area());
  s.Li = L_;
  return s;
}
float AreaLight::pdfLi(const Vec3& ref, const Vec3& wi, const Vec3& pL, const Vec3& nL) const {
  float cosL = dot(nL, -wi);
  if (cosL <= 0) return 0.0f;
  return lengthSquared(pL - ref) / (cosL * shape_->area());
}
Color AreaLight::Le(const Vec3& nL, const Vec3& w) const {
  return dot(nL, w) > 0 ? L_ : Color(0.0f);
}
EmissionSample AreaLight::sampleEmission(Vec2 uPos, Vec2 uDir, float uSel) const {
  Shape::AreaSample a = shape_->sampleArea(uPos, uSel);
  Vec3 local = sampleCosineHemisphere(uDir);
  Vec3 d = Frame(a.n).toWorld(local);
  return {{a.p, d}, L_ * (kPi * shape_->area()), a.n};
}
Color AreaLight::power() const { return L_ * (kPi * shape_->area()); }
std::string AreaLight::describe() const {
  return fmt::format("area radiance={} on shape '{}' ({}), area={}", colorStr(L_), shape_->id,
                     shape_->type, shape_->area());
}

}  // namespace haze
