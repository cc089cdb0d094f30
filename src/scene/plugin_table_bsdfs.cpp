// The plugin table's BSDFs.
#include <fmt/format.h>

#include "scene/plugin_table_detail.h"

namespace haze::plugin_table {

namespace {

using S = PluginStatus;
using U = ParamUse;

const char* kEnergy =
    "Mitsuba's check that reflectances stay below 1; haze checks the ranges itself";

std::vector<ParamInfo> bsdfCommon() {
  return {ignored("ensureEnergyConservation", "boolean", kEnergy)};
}
std::vector<ParamInfo> dielectricParams() {
  return join(bsdfCommon(),
              {used("intIOR", "float or string", "bk7",
                    "interior index of refraction: a number or a material name"),
               used("extIOR", "float or string", "air", "exterior index of refraction"),
               used("specularReflectance", "spectrum", "1", "factor on the reflection"),
               used("specularTransmittance", "spectrum", "1", "factor on the transmission")});
}
// The microfacet BSDFs' roughness; an isotropic one refuses alphaU != alphaV.
std::vector<ParamInfo> microfacetParams(bool anisotropic) {
  auto alpha = [&](const char* name, const char* m3, const char* along) {
    std::string meaning =
        fmt::format("roughness along the {}{}", along,
                    anisotropic ? "" : "; alphaU and alphaV must agree (isotropic, as in Mitsuba)");
    ParamInfo p = used(name, "float", "alpha", "");
    p.meaning = meaning;
    return renamed(p, m3);
  };
  return {used("distribution", "string", "beckmann",
               "beckmann or ggx (Mitsuba 0.6's phong and as are refused)"),
          used("alpha", "float or texture", "0.1",
               "RMS slope of the microfacets, in [0, 100] (roughplastic: a value only)"),
          alpha("alphaU", "alpha_u", "tangent"), alpha("alphaV", "alpha_v", "bitangent"),
          used("sampleVisible", "boolean", "true",
               "accepted; haze always samples the visible normals (the same expected image)")};
}
std::vector<ParamInfo> conductorParams() {
  return {used("material", "string", "Cu",
               "Cu, Ag, Au, Al, Cr or none (a perfect mirror); Mitsuba 3's default is none"),
          used("eta", "spectrum", "", "real part of the index (replaces the material's)"),
          used("k", "spectrum", "", "imaginary part of the index"),
          used("extEta", "float or string", "air", "exterior index of refraction"),
          used("specularReflectance", "spectrum", "1", "factor on the reflection")};
}
std::vector<ParamInfo> plasticParams() {
  return {used("intIOR", "float or string", "polypropylene", "interior index of refraction"),
          used("extIOR", "float or string", "air", "exterior index of refraction"),
          used("diffuseReflectance", "spectrum", "0.5", "the substrate's albedo, in [0, 1]"),
          used("specularReflectance", "spectrum", "1", "factor on the specular reflection"),
          used("nonlinear", "boolean", "false", "internal scattering darkens the colour")};
}

}  // namespace

void addBsdfs(TableBuilder& b) {
  // --- bsdf ---
  b.add("bsdf", "diffuse",
        join(bsdfCommon(),
             {renamed(used("reflectance", "spectrum", "0.5", "albedo, in [0, 1]"), "reflectance"),
              renamed(used("diffuseReflectance", "spectrum", "",
                           "another name of reflectance (Mitsuba reads either)"),
                      "reflectance")}));
  b.add("bsdf", "dielectric", dielectricParams());
  b.add("bsdf", "thindielectric", dielectricParams());
  b.add("bsdf", "conductor", join(bsdfCommon(), conductorParams()));
  b.add("bsdf", "roughconductor",
        join(join(bsdfCommon(), microfacetParams(true)), conductorParams()));
  b.add("bsdf", "plastic", join(bsdfCommon(), plasticParams()));
  b.add("bsdf", "roughplastic", join(join(bsdfCommon(), microfacetParams(false)), plasticParams()));
  b.add("bsdf", "roughdielectric", join(microfacetParams(true), dielectricParams()));
  b.add("bsdf", "roughdiffuse",
        join(bsdfCommon(),
             {renamed(used("reflectance", "spectrum", "0.5", "albedo, in [0, 1]"), "reflectance"),
              renamed(used("diffuseReflectance", "spectrum", "",
                           "another name of reflectance (Mitsuba reads either)"),
                      "reflectance"),
              used("alpha", "float", "0.2", "RMS slope of the surface's facets, >= 0"),
              used("useFastApprox", "boolean", "false",
                   "Oren and Nayar's qualitative model instead of the full one")}));
  b.add("bsdf", "twosided",
        join(bsdfCommon(), {child("bsdf", "bsdf", "the BSDF used on both sides")}));
  b.add("bsdf", "mask",
        join(bsdfCommon(), {used("opacity", "spectrum or texture", "0.5",
                                 "in [0, 1]: where 0 the surface lets light straight through"),
                            child("bsdf", "bsdf", "the BSDF seen where the surface is opaque")}));
  b.add("bsdf", "bumpmap",
        {child("bsdf", "bsdf", "the BSDF seen through the bumped normal"),
         child("(any)", "texture",
               "the displacement: its luminance's gradient tilts the shading normal"),
         m3used("scale", "float", "1", "Mitsuba 3: factor on the displacement")},
        S::Supported, "Blinn's normal from the texture's central differences in uv");
  b.add("bsdf", "null", bsdfCommon(), S::Supported, "an index-matched boundary (of a medium)");
  b.unsupported("bsdf",
                {"coating", "roughcoating", "normalmap", "phong", "ward", "mixturebsdf",
                 "blendbsdf", "difftrans", "hk", "irawan", "principled", "pplastic", "measured"},
                "issue 14");
}

}  // namespace haze::plugin_table
