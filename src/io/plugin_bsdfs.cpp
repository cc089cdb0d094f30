// <bsdf>: one builder per plugin type and the table that names them (bsdfRegistry), the
// only list of the BSDF types haze builds.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "io/plugins.h"
#include "scene/blend_bsdf.h"
#include "scene/bump_map.h"
#include "scene/ior.h"
#include "scene/mask_bsdf.h"
#include "scene/principled.h"
#include "scene/rough_bsdfs.h"

namespace haze::loader {

using xml::joinNames;
using xml::suggestion;

float getIOR(const xml::Params& p, const std::string& name, const std::string& def) {
  auto kind = p.kindOf(name);
  float v;
  if (kind && (*kind == Properties::Kind::Float || *kind == Properties::Kind::Integer)) {
    v = p.props.getFloat(name);
  } else {
    std::string s = p.props.getString(name, def);
    if (auto named = lookupNamedIOR(s)) {
      v = *named;
    } else {
      char* end = nullptr;
      double d = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size())
        p.props.fail(name,
                     fmt::format("is \"{}\": neither a number nor a known material{}; "
                                 "known: {}",
                                 s, suggestion(s, namedIORList()), joinNames(namedIORList())));
      if (!std::isfinite(d)) p.props.fail(name, "must be a finite number");
      v = float(d);
    }
  }
  if (!(v > 0))
    p.props.fail(name, fmt::format("is {}: an index of refraction must be positive", v));
  return v;
}

namespace {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

struct ConductorData {
  const char* name;
  Color eta, k;
};

const std::vector<ConductorData>& conductors() {
  // Mitsuba's spectral data for these metals, reduced to linear sRGB.
  static const std::vector<ConductorData> table = {
      {"Cu", {0.200438f, 0.924033f, 1.10221f}, {3.91295f, 2.45285f, 2.14219f}},
      {"Ag", {0.155265f, 0.116723f, 0.138342f}, {4.82835f, 3.12225f, 2.14696f}},
      {"Au", {0.143119f, 0.374957f, 1.44248f}, {3.98316f, 2.38572f, 1.60322f}},
      {"Al", {1.65746f, 0.880369f, 0.521229f}, {9.22387f, 6.26952f, 4.837f}},
      {"Cr", {4.36968f, 2.9167f, 1.6547f}, {5.20643f, 4.23136f, 3.75495f}},
  };
  return table;
}

// A conductor's complex index relative to the exterior, from `material` (a preset, or
// "none": a perfect mirror) and eta / k / extEta, as conductor and roughconductor read it.
struct ConductorIndex {
  Color eta, k;
  bool mirror = false;
};
ConductorIndex conductorIndex(const PluginSpec& s) {
  const Properties& p = s.params.props;
  // Mitsuba 3's conductors are perfect mirrors by default, 0.6's copper.
  std::string material = p.getString("material", s.mitsuba3 ? "none" : "Cu");
  ConductorIndex c;
  if (lowercase(material) == "none") {
    c = {Color(0.0f), Color(1.0f), true};
  } else {
    const ConductorData* found = nullptr;
    std::vector<std::string> names = {"none"};
    for (const auto& d : conductors()) {
      names.emplace_back(d.name);
      if (lowercase(d.name) == lowercase(material)) found = &d;
    }
    if (!found)
      p.fail("material", fmt::format("is \"{}\": not a conductor haze knows{}; known: {} (or "
                                     "give eta and k)",
                                     material, suggestion(material, names), joinNames(names)));
    c = {found->eta, found->k, false};
  }
  float extEta = getIOR(s.params, "extEta", "air");
  if (p.has("eta") || p.has("k")) c.mirror = false;
  c.eta = p.getNonNegativeColor("eta", c.eta) / extEta;
  c.k = p.getNonNegativeColor("k", c.k) / extEta;
  return c;
}

bool hasTexture(const PluginSpec& s, const std::string& name) {
  for (const Child& c : s.children)
    if (c.element == "texture" && c.name == name) return true;
  return false;
}

// distribution, alpha, alphaU, alphaV, each roughness a value or (where textures are
// allowed) a texture; an isotropic plugin refuses alphaU != alphaV.
MicrofacetParam microfacet(PluginSpec& s, bool anisotropic, bool textures) {
  const Properties& p = s.params.props;
  std::string name = p.getString("distribution", "beckmann");
  std::string lower = lowercase(name);
  MicrofacetDistribution::Type type;
  if (lower == "beckmann") {
    type = MicrofacetDistribution::Type::Beckmann;
  } else if (lower == "ggx") {
    type = MicrofacetDistribution::Type::GGX;
  } else if (lower == "phong" || lower == "as") {
    p.fail("distribution", fmt::format("is \"{}\": haze has the beckmann and ggx distributions "
                                       "(the image would differ)",
                                       name));
  } else {
    p.fail("distribution", fmt::format("is \"{}\": unknown{}; known: beckmann, ggx", name,
                                       suggestion(name, {"beckmann", "ggx"})));
  }
  p.getBool("sampleVisible", true);
  for (const char* n : {"alpha", "alphaU", "alphaV"})
    if (!textures && hasTexture(s, n))
      throwInput(s.loc,
                 "<bsdf type=\"{}\">: '{}' cannot be a texture in haze (the coating's "
                 "transmittance is tabulated for one roughness); give a value",
                 s.type, n);
  SpectrumParam alpha = textureParam(s, "alpha", Color(0.1f), 0.0f, 100.0f);
  auto one = [&](const char* n) {
    return hasTexture(s, n) || p.has(n) ? textureParam(s, n, Color(0.1f), 0.0f, 100.0f) : alpha;
  };
  SpectrumParam au = one("alphaU"), av = one("alphaV");
  if (!anisotropic && !(au.average() == av.average()))
    p.fail(p.has("alphaV") ? "alphaV" : "alphaU",
           fmt::format("differs from alphaU: <bsdf type=\"{}\"> is isotropic (as in Mitsuba)",
                       s.type));
  return MicrofacetParam(type, au, av);
}

MicrofacetDistribution untexturedMicrofacet(PluginSpec& s, bool anisotropic) {
  return microfacet(s, anisotropic, false).at({0, 0});
}

SpectrumParam reflectance(PluginSpec& s) {
  // Mitsuba's diffuse reads diffuseReflectance when given, else reflectance (as a value
  // or a texture).
  bool diffuseName = s.params.props.has("diffuseReflectance");
  for (const Child& c : s.children)
    if (c.element == "texture" && c.name == "diffuseReflectance") diffuseName = true;
  return textureParam(s, diffuseName ? "diffuseReflectance" : "reflectance", Color(0.5f), 0, 1);
}

// A specular factor: >= 0, a value or a texture.
SpectrumParam factor(PluginSpec& s, const char* name) {
  return textureParam(s, name, Color(1.0f), 0, kInfinity);
}

std::shared_ptr<BSDF> diffuse(PluginSpec& s) {
  return std::make_shared<DiffuseBSDF>(reflectance(s));
}

std::shared_ptr<BSDF> roughDiffuse(PluginSpec& s) {
  const Properties& p = s.params.props;
  SpectrumParam r = reflectance(s);
  float alpha = p.getFloatInRange("alpha", 0.2f, 0.0f, 100.0f);
  return std::make_shared<RoughDiffuseBSDF>(r, alpha, p.getBool("useFastApprox", false));
}

struct DielectricParams {
  float eta;
  SpectrumParam r, t;
};
DielectricParams dielectricParams(PluginSpec& s) {
  float eta = getIOR(s.params, "intIOR", "bk7") / getIOR(s.params, "extIOR", "air");
  return {eta, factor(s, "specularReflectance"), factor(s, "specularTransmittance")};
}

std::shared_ptr<BSDF> dielectric(PluginSpec& s) {
  DielectricParams d = dielectricParams(s);
  return std::make_shared<DielectricBSDF>(d.eta, d.r, d.t);
}

std::shared_ptr<BSDF> thinDielectric(PluginSpec& s) {
  DielectricParams d = dielectricParams(s);
  return std::make_shared<ThinDielectricBSDF>(d.eta, d.r, d.t);
}

std::shared_ptr<BSDF> roughDielectric(PluginSpec& s) {
  MicrofacetParam dist = microfacet(s, true, true);
  DielectricParams d = dielectricParams(s);
  return std::make_shared<RoughDielectricBSDF>(dist, d.eta, d.r, d.t);
}

std::shared_ptr<BSDF> conductor(PluginSpec& s) {
  ConductorIndex c = conductorIndex(s);
  return std::make_shared<ConductorBSDF>(c.eta, c.k, factor(s, "specularReflectance"), c.mirror);
}

std::shared_ptr<BSDF> roughConductor(PluginSpec& s) {
  MicrofacetParam dist = microfacet(s, true, true);
  ConductorIndex c = conductorIndex(s);
  return std::make_shared<RoughConductorBSDF>(dist, c.eta, c.k, factor(s, "specularReflectance"),
                                              c.mirror);
}

struct PlasticParams {
  float eta;
  SpectrumParam d, r;
  bool nonlinear;
};
PlasticParams plasticParams(PluginSpec& s) {
  float eta = getIOR(s.params, "intIOR", "polypropylene") / getIOR(s.params, "extIOR", "air");
  return {eta, textureParam(s, "diffuseReflectance", Color(0.5f), 0, 1),
          factor(s, "specularReflectance"), s.params.props.getBool("nonlinear", false)};
}

std::shared_ptr<BSDF> plastic(PluginSpec& s) {
  PlasticParams q = plasticParams(s);
  return std::make_shared<PlasticBSDF>(q.eta, q.d, q.r, q.nonlinear);
}

std::shared_ptr<BSDF> roughPlastic(PluginSpec& s) {
  MicrofacetDistribution dist = untexturedMicrofacet(s, false);
  PlasticParams q = plasticParams(s);
  return std::make_shared<RoughPlasticBSDF>(dist, q.eta, q.d, q.r, q.nonlinear);
}

// Mitsuba 3's principled and principledthin: each weight a value or a texture in
// [0, 1] (diff_trans in [0, 2]), the base colour any non-negative colour.
PrincipledInputs principledInputs(PluginSpec& s, bool thin) {
  const Properties& p = s.params.props;
  auto weight = [&](const char* n, float def, float hi = 1.0f) {
    return textureParam(s, n, Color(def), 0.0f, hi);
  };
  auto rate = [&](const char* n) { return p.getFloatInRange(n, 1.0f, 0.0f, 1e6f); };
  PrincipledInputs in;
  in.baseColor = textureParam(s, "base_color", Color(0.5f), 0.0f, kInfinity);
  in.roughness = weight("roughness", 0.5f);
  in.anisotropic = weight("anisotropic", 0.0f);
  in.specTrans = weight("spec_trans", 0.0f);
  in.specTint = weight("spec_tint", 0.0f);
  in.sheen = weight("sheen", 0.0f);
  in.sheenTint = weight("sheen_tint", 0.0f);
  in.flatness = weight("flatness", 0.0f);
  in.diffuseRate = rate("diffuse_reflectance_sampling_rate");
  if (thin) {
    in.diffTrans = weight("diff_trans", 0.0f, 2.0f);
    in.etaThin = textureParam(s, "eta", Color(1.5f), 1e-3f, 1e3f);
    in.specularRate = rate("specular_reflectance_sampling_rate");
    in.specularTransRate = rate("specular_transmittance_sampling_rate");
    in.diffuseTransRate = rate("diffuse_transmittance_sampling_rate");
    return in;
  }
  in.metallic = weight("metallic", 0.0f);
  in.clearcoat = weight("clearcoat", 0.0f);
  in.clearcoatGloss = weight("clearcoat_gloss", 0.0f);
  in.specularRate = rate("main_specular_sampling_rate");
  in.clearcoatRate = rate("clearcoat_sampling_rate");
  // Mitsuba 3 moves an index of 1 (or a specular of 0) off its value when the surface
  // refracts, where it would make the interface vanish.
  const bool refracts = hasTexture(s, "spec_trans") || in.specTrans.average().maxValue() > 0;
  if (p.has("eta") && p.has("specular"))
    p.fail("specular", "and 'eta' are both given: the index is one or the other (as in Mitsuba)");
  if (p.has("eta")) {
    in.eta = p.getFloatInRange("eta", 1.5f, 1e-3f, 1e3f);
    if (refracts && in.eta == 1.0f) in.eta = 1.001f;
  } else {
    float specular = p.getFloatInRange("specular", 0.5f, 0.0f, 10.0f);
    if (refracts && specular == 0) specular = 1e-3f;
    // Burley 2015's specular, the reflectance at normal incidence over 0.08, as an index.
    in.eta = 2.0f / (1.0f - std::sqrt(0.08f * specular)) - 1.0f;
  }
  return in;
}

std::shared_ptr<BSDF> principledBsdf(PluginSpec& s) {
  return std::make_shared<PrincipledBSDF>(principledInputs(s, false));
}

std::shared_ptr<BSDF> principledThinBsdf(PluginSpec& s) {
  return std::make_shared<PrincipledThinBSDF>(principledInputs(s, true));
}

// The one BSDF a wrapper (twosided, mask, bumpmap) holds, nested or referenced; `verb`
// says what the wrapper does to it.
std::shared_ptr<const BSDF> wrappedBsdf(PluginSpec& s, const char* verb) {
  std::vector<Child*> inner = takeChildren(s, "bsdf");
  if (inner.size() != 1)
    throwInput(inner.size() > 1 ? inner[1]->loc : s.loc,
               "<bsdf type=\"{}\"> {}s exactly one bsdf (found {})", s.type, verb, inner.size());
  if (inner[0]->obj->nullBsdf)
    throwInput(inner[0]->loc, "<bsdf type=\"{}\"> cannot {} a null bsdf", s.type, verb);
  return inner[0]->obj->bsdf;
}

std::shared_ptr<BSDF> twoSided(PluginSpec& s) {
  return std::make_shared<TwoSidedBSDF>(wrappedBsdf(s, "wrap"));
}

std::shared_ptr<BSDF> mask(PluginSpec& s) {
  std::shared_ptr<const BSDF> inner = wrappedBsdf(s, "mask");
  return std::make_shared<MaskBSDF>(inner, textureParam(s, "opacity", Color(0.5f), 0, 1));
}

// blendbsdf: two BSDFs, nested or referenced, in order, and the weight of the second.
std::shared_ptr<BSDF> blend(PluginSpec& s) {
  std::vector<Child*> inner = takeChildren(s, "bsdf");
  if (inner.size() != 2)
    throwInput(inner.size() > 2 ? inner[2]->loc : s.loc,
               "<bsdf type=\"blendbsdf\"> blends exactly two bsdfs (found {})", inner.size());
  for (Child* c : inner) {
    if (c->obj->nullBsdf) throwInput(c->loc, "<bsdf type=\"blendbsdf\"> cannot blend a null bsdf");
    if (c->obj->bsdf->perturbsNormal())
      throwInput(c->loc,
                 "<bsdf type=\"blendbsdf\">: a bump or normal map inside a blend is not "
                 "supported (haze keeps one shading normal per surface); put it around the "
                 "blend");
  }
  if (!s.params.props.has("weight") && !hasTexture(s, "weight"))
    throwInput(s.loc,
               "<bsdf type=\"blendbsdf\"> needs a 'weight' (a value or a texture in [0, 1])");
  return std::make_shared<BlendBSDF>(inner[0]->obj->bsdf, inner[1]->obj->bsdf,
                                     textureParam(s, "weight", Color(0.5f), 0.0f, 1.0f));
}

// Mitsuba 3's rules for a tilted normal (both on by default); Mitsuba 0.6 has neither.
PerturbedNormalBSDF::Rules tiltRules(PluginSpec& s) {
  const Properties& p = s.params.props;
  PerturbedNormalBSDF::Rules r;
  if (!s.mitsuba3) return r;
  r.flipInvalidNormals = p.getBool("flip_invalid_normals", true);
  r.shadowing = p.getBool("use_shadowing_function", true);
  return r;
}

// bumpmap: one nested BSDF and one displacement texture (of any name), as in Mitsuba.
std::shared_ptr<BSDF> bumpMap(PluginSpec& s) {
  std::shared_ptr<const BSDF> inner = wrappedBsdf(s, "bump");
  std::vector<Child*> tex = takeChildren(s, "texture");
  if (tex.size() != 1)
    throwInput(tex.size() > 1 ? tex[1]->loc : s.loc,
               "<bsdf type=\"bumpmap\"> takes exactly one displacement texture (found {})",
               tex.size());
  float scale = s.params.props.getFloatInRange("scale", 1.0f, -1e6f, 1e6f);
  return std::make_shared<BumpMapBSDF>(inner, tex[0]->obj->texture, scale, tiltRules(s));
}

// normalmap (Mitsuba 3): one nested BSDF and the texture named normalmap.
std::shared_ptr<BSDF> normalMap(PluginSpec& s) {
  std::shared_ptr<const BSDF> inner = wrappedBsdf(s, "tilt");
  std::shared_ptr<const Texture> normals;
  for (Child* c : takeChildren(s, "texture")) {
    if (c->name != "normalmap" || normals)
      throwInput(c->loc,
                 "<bsdf type=\"normalmap\"> takes one texture, named \"normalmap\" (this one is "
                 "named \"{}\")",
                 c->name);
    normals = c->obj->texture;
  }
  if (!normals) throwInput(s.loc, "<bsdf type=\"normalmap\"> needs a texture named \"normalmap\"");
  return std::make_shared<NormalMapBSDF>(inner, normals, tiltRules(s));
}

// null: an index-matched boundary, no BSDF at all.
std::shared_ptr<BSDF> nullBsdf(PluginSpec&) { return nullptr; }

}  // namespace

const std::vector<BsdfRegistration>& bsdfRegistry() {
  static const std::vector<BsdfRegistration> r = {
      {"diffuse", diffuse},
      {"roughdiffuse", roughDiffuse},
      {"dielectric", dielectric},
      {"thindielectric", thinDielectric},
      {"roughdielectric", roughDielectric},
      {"conductor", conductor},
      {"roughconductor", roughConductor},
      {"plastic", plastic},
      {"roughplastic", roughPlastic},
      {"principled", principledBsdf},
      {"principledthin", principledThinBsdf},
      {"twosided", twoSided},
      {"mask", mask},
      {"bumpmap", bumpMap},
      {"normalmap", normalMap},
      {"blendbsdf", blend},
      {"null", nullBsdf},
  };
  return r;
}

void Builder::buildBsdf(PluginSpec& s, Object& o) {
  const BsdfRegistration* r = findRegistration(bsdfRegistry(), s.type);
  if (!r) throwInput(s.loc, "unknown bsdf type '{}'", s.type);  // checkPluginType said so
  std::shared_ptr<BSDF> b = r->build(s);
  if (!b) {
    o.nullBsdf = true;
    return;
  }
  b->id = s.id;
  o.bsdf = b;
  scene_.bsdfs.push_back(b);
}

}  // namespace haze::loader
