// Microfacet normal distributions in the local shading frame (z = the macro normal):
// Beckmann and GGX, isotropic or anisotropic (alpha_u along x, alpha_v along y), with
// the Smith masking function and sampling of the visible normals.
//
// Walter, Marschner, Li & Torrance 2007, "Microfacet Models for Refraction through Rough
// Surfaces" (D, G1, the BSDFs built on them); Heitz 2014, "Understanding the
// Masking-Shadowing Function in Microfacet-Based BRDFs" (Lambda, anisotropy by
// stretching); Heitz & d'Eon 2014, "Importance Sampling Microfacet-Based BSDFs using the
// Distribution of Visible Normals" (Beckmann's visible slopes); Heitz 2018, "Sampling
// the GGX Distribution of Visible Normals" (GGX's).
#pragma once
#include <string>

#include "core/vec.h"
#include "scene/texture.h"

namespace haze {

class MicrofacetDistribution {
 public:
  enum class Type { Beckmann, GGX };
  MicrofacetDistribution(Type type, float alphaU, float alphaV);

  Type type() const { return type_; }
  float alphaU() const { return ax_; }
  float alphaV() const { return ay_; }
  bool isotropic() const { return ax_ == ay_; }

  // D(m): microfacet normals per unit projected area and solid angle; integrates to 1
  // against cos theta_m over the hemisphere (Walter et al., section 3).
  float D(const Vec3& m) const;
  // Smith's Lambda(w) for the distribution (Heitz 2014, section 5, with the stretched alpha).
  float lambda(const Vec3& w) const;
  // Masking of direction w by microfacets of normal m: 0 on the back of m (the chi+
  // factor), else 1 / (1 + Lambda(w)).
  float G1(const Vec3& w, const Vec3& m) const;
  // Separable shadowing-masking G1(wo, m) G1(wi, m) (Walter et al. eq. 23), as Mitsuba.
  float G(const Vec3& wo, const Vec3& wi, const Vec3& m) const { return G1(wo, m) * G1(wi, m); }

  // Samples a normal visible from w (w.z > 0): density D_w(m) = G1(w, m) max(0, w.m)
  // D(m) / w.z (Heitz & d'Eon 2014, section 3).
  Vec3 sampleVisible(const Vec3& w, Vec2 u) const;
  float pdfVisible(const Vec3& w, const Vec3& m) const;

  std::string describe() const;

 private:
  Vec3 sampleBeckmannVisible(const Vec3& w, Vec2 u) const;
  Vec3 sampleGGXVisible(const Vec3& w, Vec2 u) const;
  Type type_;
  float ax_, ay_;
};

// A distribution whose roughnesses may be textures (Mitsuba lets alpha, alphaU and
// alphaV be textures): the distribution at a surface point's uv.
class MicrofacetParam {
 public:
  MicrofacetParam(const MicrofacetDistribution& d) : d_(d) {}  // NOLINT: implicit
  MicrofacetParam(MicrofacetDistribution::Type type, const SpectrumParam& alphaU,
                  const SpectrumParam& alphaV)
      : d_(type, alphaU.average().average(), alphaV.average().average()),
        au_(alphaU),
        av_(alphaV),
        textured_(alphaU.textured() || alphaV.textured()) {}
  MicrofacetDistribution at(Vec2 uv) const {
    if (!textured_) return d_;
    return {d_.type(), au_.at(uv).average(), av_.at(uv).average()};
  }
  std::string describe() const {
    return textured_ ? d_.describe() + " (textured roughness; its average)" : d_.describe();
  }
  bool anisotropic() const { return textured_ || !d_.isotropic(); }

 private:
  MicrofacetDistribution d_;
  SpectrumParam au_, av_;
  bool textured_ = false;
};

// The tangent-plane part of the incident direction, scaled by the roughnesses:
// alpha_w tan theta_w = sqrt(alpha_u^2 w_x^2 + alpha_v^2 w_y^2) / w_z (Heitz 2014, section 5.4).
float stretchedTan(const Vec3& w, float alphaU, float alphaV);

// Reflects w about the microfacet normal m; refracts w through m with the relative index
// eta = n(the other side) / n(w's side), false under total internal reflection.
Vec3 reflectAbout(const Vec3& w, const Vec3& m);
bool refractThrough(const Vec3& w, const Vec3& m, float eta, Vec3& out);

}  // namespace haze
