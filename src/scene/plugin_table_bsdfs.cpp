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

// Mitsuba 3's principled BSDFs' inputs (each a value or a texture; a colour texture
// given for a weight is read through its luminance).
std::vector<ParamInfo> principledCommon() {
  return {m3used("base_color", "spectrum or texture", "0.5", "the colour, >= 0"),
          m3used("roughness", "float or texture", "0.5",
                 "in [0, 1]: the specular lobes' GGX alpha is its square"),
          m3used("anisotropic", "float or texture", "0",
                 "in [0, 1]: alpha_u / alpha_v = 1 / (1 - 0.9 anisotropic)"),
          m3used("spec_trans", "float or texture", "0",
                 "in [0, 1]: the share of the specular lobe that refracts"),
          m3used("spec_tint", "float or texture", "0",
                 "in [0, 1]: tints the specular reflection towards the base colour"),
          m3used("sheen", "float or texture", "0", "in [0, 1]: the grazing sheen lobe's weight"),
          m3used("sheen_tint", "float or texture", "0",
                 "in [0, 1]: tints the sheen towards the base colour"),
          m3used("flatness", "float or texture", "0",
                 "in [0, 1]: blends the diffuse towards Hanrahan-Krueger's flat subsurface look"),
          m3used("diffuse_reflectance_sampling_rate", "float", "1",
                 "the diffuse lobe's sampling weight (noise only)")};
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
  b.add("bsdf", "principled",
        join(principledCommon(),
             {m3used("metallic", "float or texture", "0",
                     "in [0, 1]: blends towards a metal tinted by the base colour"),
              m3used("eta", "float", "1.5 (from specular)",
                     "the interior over the exterior index; not with specular"),
              m3used("specular", "float", "0.5",
                     "the index as Burley's specular: eta = 2 / (1 - sqrt(0.08 specular)) - 1"),
              m3used("clearcoat", "float or texture", "0", "in [0, 1]: the clearcoat's weight"),
              m3used("clearcoat_gloss", "float or texture", "0",
                     "in [0, 1]: the clearcoat's GTR1 alpha from 0.1 (0) to 0.001 (1)"),
              m3used("main_specular_sampling_rate", "float", "1",
                     "the specular lobe's sampling weight (noise only)"),
              m3used("clearcoat_sampling_rate", "float", "1",
                     "the clearcoat's sampling weight (noise only)")}),
        S::Supported, "Mitsuba 3's principled BSDF (Burley 2012 and 2015), with its weights");
  b.add("bsdf", "principledthin",
        join(principledCommon(),
             {m3used("eta", "float or texture", "1.5", "the sheet's index of refraction"),
              m3used("diff_trans", "float or texture", "0",
                     "in [0, 2]: the share of the diffuse light transmitted, times 2"),
              m3used("specular_reflectance_sampling_rate", "float", "1",
                     "the specular reflection's sampling weight (noise only)"),
              m3used("specular_transmittance_sampling_rate", "float", "1",
                     "the specular transmission's sampling weight (noise only)"),
              m3used("diffuse_transmittance_sampling_rate", "float", "1",
                     "the diffuse transmission's sampling weight (noise only)")}),
        S::Supported, "Mitsuba 3's thin principled BSDF (Burley 2015, section 4)");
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
         m3used("scale", "float", "1", "Mitsuba 3: factor on the displacement"),
         m3used("flip_invalid_normals", "boolean", "true",
                "Mitsuba 3: mirror a tilted normal the viewer sees from behind"),
         m3used("use_shadowing_function", "boolean", "true",
                "Mitsuba 3: Estevez et al.'s shadowing of the tilt (the bump terminator)")},
        S::Supported, "Blinn's normal from the texture's central differences in uv");
  b.add("bsdf", "normalmap",
        {child("bsdf", "bsdf", "the BSDF seen through the map's normal"),
         child("normalmap", "texture",
               "the normals: 2 rgb - 1 in the shading frame (tangent along dp/du); give the "
               "bitmap raw=\"true\""),
         m3used("flip_invalid_normals", "boolean", "true",
                "mirror a normal the viewer sees from behind"),
         m3used("use_shadowing_function", "boolean", "true",
                "Estevez et al.'s shadowing of the tilt (the bump terminator)")},
        S::Supported, "Mitsuba 3's normal map");
  b.add("bsdf", "blendbsdf",
        join(bsdfCommon(),
             {used("weight", "float or texture", "",
                   "required, in [0, 1]: the second BSDF's share, (1 - weight) the first's"),
              child("bsdf", "bsdf", "the two BSDFs blended, in order")}));
  b.add("bsdf", "null", bsdfCommon(), S::Supported, "an index-matched boundary (of a medium)");
  b.unsupported("bsdf",
                {"coating", "roughcoating", "phong", "ward", "mixturebsdf", "difftrans", "hk",
                 "irawan", "pplastic", "measured"},
                "not in haze");
}

}  // namespace haze::plugin_table
