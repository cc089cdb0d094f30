#include "scene/plugin_table.h"

#include <fmt/format.h>

#include <cctype>
#include <utility>

namespace haze {

namespace {

using U = ParamUse;
using S = PluginStatus;

ParamInfo used(const char* name, const char* kind, const char* def, const char* meaning) {
  return {name, kind, def, meaning, U::Used, "", false};
}
ParamInfo ignored(const char* name, const char* kind, const char* why) {
  return {name, kind, "", why, U::Ignored, "", false};
}
ParamInfo refused(const char* name, const char* kind, const char* why) {
  return {name, kind, "", why, U::Refused, "", false};
}
ParamInfo child(const char* name, const char* kind, const char* meaning) {
  return {name, kind, "", meaning, U::Child, "", false};
}
// A Mitsuba 3 parameter with no 0.6 counterpart, accepted with a warning.
ParamInfo m3ignored(const char* name, const char* kind, const char* why) {
  return {name, kind, "", why, U::Ignored, "", true};
}
ParamInfo renamed(ParamInfo p, std::string mitsuba3) {
  p.mitsuba3 = std::move(mitsuba3);
  return p;
}

std::vector<ParamInfo> join(std::vector<ParamInfo> a, const std::vector<ParamInfo>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const char* kEnergy =
    "Mitsuba's check that reflectances stay below 1; haze checks the ranges itself";
const char* kMotion = "haze renders no motion blur";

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
// Mitsuba 0.6's uv mapping of 2D textures, and Mitsuba 3's.
std::vector<ParamInfo> uvParams() {
  return {used("uoffset", "float", "0", "added to u (after uscale)"),
          used("voffset", "float", "0", "added to v (after vscale)"),
          used("uscale", "float", "1", "factor on u"),
          used("vscale", "float", "1", "factor on v"),
          {"to_uv", "transform", "identity", "Mitsuba 3: the uv transform (its 2D affine part)",
           ParamUse::Used, "", true}};
}
std::vector<ParamInfo> emitterCommon() {
  return {ignored("samplingWeight", "float",
                  "haze chooses lights in proportion to their power; the image is the same")};
}
std::vector<ParamInfo> shapeCommon() {
  return {used("toWorld", "transform", "identity", "object to world"),
          used("flipNormals", "boolean", "false", "turns the normals around"),
          child("interior", "medium", "the medium inside the closed shape"),
          child("exterior", "medium", "the medium outside")};
}
std::vector<ParamInfo> meshParams() {
  return join(shapeCommon(),
              {used("filename", "string", "", "the mesh file"),
               used("faceNormals", "boolean", "false", "flat shading (ignore vertex normals)"),
               ignored("maxSmoothAngle", "float",
                       "normals are used as the file gives them, or smoothed over all angles")});
}
std::vector<ParamInfo> sensorCommon() {
  return {used("toWorld", "transform", "identity", "camera to world"),
          used("nearClip", "float", "0.01", "near clip distance, > 0"),
          used("farClip", "float", "10000", "far clip distance, > nearClip"),
          ignored("shutterOpen", "float", kMotion),
          ignored("shutterClose", "float", kMotion),
          ignored("focusDistance", "float", "a pinhole camera has no focus")};
}
std::vector<ParamInfo> shutter() {
  return {ignored("shutterOpen", "float", kMotion), ignored("shutterClose", "float", kMotion)};
}
// A Mitsuba 3 parameter without a 0.6 counterpart that haze reads.
ParamInfo m3used(const char* name, const char* kind, const char* def, const char* meaning) {
  return {name, kind, def, meaning, U::Used, "", true};
}
std::vector<ParamInfo> fovParams() {
  return {used("fov", "float", "", "field of view, degrees, in (0, 180)"),
          used("fovAxis", "string", "x", "x, y, diagonal, smaller or larger"),
          used("focalLength", "string", "50mm", "35 mm equivalent focal length (without fov)")};
}
std::vector<ParamInfo> filmParams(bool ldr) {
  const char* why = "haze writes the format that the output file's extension names";
  std::vector<ParamInfo> p = {
      used("width", "integer", "768", "image width in pixels"),
      used("height", "integer", "576", "image height in pixels"),
      ignored("pixelFormat", "string", why),
      ignored("fileFormat", "string", why),
      ignored("banner", "boolean", "haze writes no banner"),
      ignored("highQualityEdges", "boolean", "the filter's footprint is not clipped"),
      ignored("cropOffsetX", "integer", "haze renders the whole film; crop the image after"),
      ignored("cropOffsetY", "integer", "haze renders the whole film; crop the image after"),
      ignored("cropWidth", "integer", "haze renders the whole film; crop the image after"),
      ignored("cropHeight", "integer", "haze renders the whole film; crop the image after"),
      m3ignored("sample_border", "boolean", "haze does not render past the film's border"),
      m3ignored("compensate", "boolean", "haze accumulates in double precision")};
  if (ldr) {
    p.push_back(used("tonemapMethod", "string", "gamma",
                     "gamma or reinhard: how haze writes the PNG (the .exr stays linear)"));
    p.push_back(used("gamma", "float", "-1", "the PNG's gamma curve, > 0; -1 is sRGB"));
    p.push_back(
        used("exposure", "float", "0", "gamma: the PNG's exposure in f-stops (x 2^exposure)"));
    p.push_back(
        used("key", "float", "0.18", "reinhard: the log-average luminance's value, in (0, 1]"));
    p.push_back(used("burn", "float", "0", "reinhard: how far highlights burn out, in [0, 1]"));
  } else {
    p.push_back(ignored("componentFormat", "string", why));
    p.push_back(ignored("attachLog", "boolean", "haze writes no log into the image"));
    p.push_back(ignored("channelNames", "string", why));
  }
  return p;
}
std::vector<ParamInfo> samplerParams(bool dimension, bool scramble) {
  std::vector<ParamInfo> p = {
      used("sampleCount", "integer", "4", "samples per pixel, in [1, 2^30]"),
      m3ignored("seed", "integer", "haze's seed is --seed")};
  const char* why = "haze draws independent samples (the same expected image)";
  if (dimension) p.push_back(ignored("dimension", "integer", why));
  if (scramble) p.push_back(ignored("scramble", "integer", why));
  return p;
}
std::vector<ParamInfo> pathParams() {
  return {used("maxDepth", "integer", "-1", "longest path (-1: no limit)"),
          used("rrDepth", "integer", "5", "Russian roulette from this depth on, >= 1"),
          used("hideEmitters", "boolean", "false", "emitters seen directly are black"),
          ignored("strictNormals", "boolean", "haze uses the geometric normal for the side test")};
}
std::vector<ParamInfo> mediumSampling() {
  const char* why =
      "haze samples distances by its own strategy (a channel chosen by the throughput, "
      "weighted by the balance heuristic); the expected image is the same";
  return {ignored("strategy", "string", why),
          ignored("mediumSamplingWeight", "float", why),
          ignored("samplingDensity", "float", why),
          ignored("channel", "integer", why),
          ignored("monochromatic", "boolean", why),
          ignored("intIOR", "float", "read and unused by Mitsuba as well"),
          ignored("extIOR", "float", "read and unused by Mitsuba as well"),
          refused("densityMultiplier", "float", "renamed 'scale' in Mitsuba 0.4"),
          refused("sizeMultiplier", "float", "renamed 'scale' in Mitsuba 0.4"),
          m3ignored("sample_emitters", "boolean",
                    "haze always samples the emitters in media (the same expected image)")};
}

std::vector<PluginInfo> makeTable() {
  std::vector<PluginInfo> t;
  auto add = [&](const char* element, const char* type, std::vector<ParamInfo> params,
                 S status = S::Supported, const char* note = "") {
    t.push_back({element, type, status, note, std::move(params)});
  };
  auto unsupported = [&](const char* element, std::initializer_list<const char*> types,
                         const char* note) {
    for (const char* type : types) add(element, type, {}, S::Unsupported, note);
  };

  // --- bsdf ---
  add("bsdf", "diffuse",
      join(bsdfCommon(),
           {renamed(used("reflectance", "spectrum", "0.5", "albedo, in [0, 1]"), "reflectance"),
            renamed(used("diffuseReflectance", "spectrum", "",
                         "another name of reflectance (Mitsuba reads either)"),
                    "reflectance")}));
  add("bsdf", "dielectric", dielectricParams());
  add("bsdf", "thindielectric", dielectricParams());
  add("bsdf", "conductor", join(bsdfCommon(), conductorParams()));
  add("bsdf", "roughconductor",
      join(join(bsdfCommon(), microfacetParams(true)), conductorParams()));
  add("bsdf", "plastic", join(bsdfCommon(), plasticParams()));
  add("bsdf", "roughplastic", join(join(bsdfCommon(), microfacetParams(false)), plasticParams()));
  add("bsdf", "roughdielectric", join(microfacetParams(true), dielectricParams()));
  add("bsdf", "roughdiffuse",
      join(bsdfCommon(),
           {renamed(used("reflectance", "spectrum", "0.5", "albedo, in [0, 1]"), "reflectance"),
            renamed(used("diffuseReflectance", "spectrum", "",
                         "another name of reflectance (Mitsuba reads either)"),
                    "reflectance"),
            used("alpha", "float", "0.2", "RMS slope of the surface's facets, >= 0"),
            used("useFastApprox", "boolean", "false",
                 "Oren and Nayar's qualitative model instead of the full one")}));
  add("bsdf", "twosided",
      join(bsdfCommon(), {child("bsdf", "bsdf", "the BSDF used on both sides")}));
  add("bsdf", "mask",
      join(bsdfCommon(), {used("opacity", "spectrum or texture", "0.5",
                               "in [0, 1]: where 0 the surface lets light straight through"),
                          child("bsdf", "bsdf", "the BSDF seen where the surface is opaque")}));
  add("bsdf", "null", bsdfCommon(), S::Supported, "an index-matched boundary (of a medium)");
  unsupported("bsdf",
              {"coating", "roughcoating", "bumpmap", "normalmap", "phong", "ward", "mixturebsdf",
               "blendbsdf", "difftrans", "hk", "irawan", "principled", "pplastic", "measured"},
              "issue 14");

  // --- shape ---
  add("shape", "obj",
      join(meshParams(),
           {used("flipTexCoords", "boolean", "true", "flips the v coordinate"),
            refused("shapeIndex", "integer", "haze loads every object of the file as one mesh"),
            ignored("collapse", "boolean", "haze always merges the file's objects into one mesh"),
            ignored("loadMaterials", "boolean", "materials come from the scene file")}));
  add("shape", "ply",
      join(meshParams(), {ignored("srgb", "boolean", "vertex colours are not read")}));
  {
    // meshParams() with a maxSmoothAngle of its own: the loader warns about it itself and
    // replaces the file's normals by smooth ones.
    std::vector<ParamInfo> params;
    for (ParamInfo& q : meshParams())
      if (q.name != "maxSmoothAngle") params.push_back(std::move(q));
    add("shape", "serialized",
        join(params, {used("shapeIndex", "integer", "0", "which mesh of the file, >= 0"),
                      ignored("maxSmoothAngle", "float",
                              "haze smooths the normals over all angles (replacing the file's)")}));
  }
  add("shape", "rectangle", shapeCommon());
  add("shape", "disk", shapeCommon());
  add("shape", "cube",
      join(shapeCommon(), {ignored("faceNormals", "boolean", "a cube's faces are flat anyway")}));
  add("shape", "sphere",
      join(shapeCommon(), {used("center", "point", "0, 0, 0", "centre"),
                           used("radius", "float", "1", "radius, > 0")}));
  add("shape", "cylinder",
      join(shapeCommon(),
           {used("p0", "point", "0, 0, 0", "start of the axis"),
            used("p1", "point", "0, 0, 1", "end of the axis, != p0"),
            used("radius", "float", "1", "radius, > 0; an open tube (no end caps)")}));
  add("shape", "shapegroup", {child("shape", "shape", "the shapes the group holds (no emitters)")},
      S::Supported, "placed only by instances");
  add("shape", "instance",
      {used("toWorld", "transform", "identity", "places the group's shapes"),
       child("shapegroup", "shape", "the shapegroup (a <ref> to it)")},
      S::Supported, "flattened: each instance's triangles are stored");
  unsupported("shape", {"hair", "heightfield", "sdfgrid", "bsplinecurve", "linearcurve"}, "");

  // --- texture ---
  add("texture", "bitmap",
      join({used("filename", "string", "", "the image (any format OpenImageIO reads)"),
            used("wrapMode", "string", "repeat",
                 "repeat, mirror, clamp, zero (black) or one (white), for u and v"),
            used("wrapModeU", "string", "wrapMode", "the wrap mode along u"),
            used("wrapModeV", "string", "wrapMode", "the wrap mode along v"),
            used("gamma", "float", "0",
                 "0: the file's own (sRGB for 8- and 16-bit images, linear for float ones), "
                 "-1: sRGB, else the power that linearises"),
            used("filterType", "string", "ewa",
                 "nearest; ewa and trilinear are looked up bilinearly (haze has no MIP maps: "
                 "a warning when given)"),
            used("maxAnisotropy", "float", "20", "accepted (EWA filtering's bound)"),
            used("cache", "boolean", "", "accepted (Mitsuba's MIP map cache files)"),
            used("channel", "string", "", "r, g, b or a: one channel of the file, as grey"),
            {"raw", "boolean", "false", "Mitsuba 3: the values as they are (no gamma)",
             ParamUse::Used, "", true},
            m3ignored("accel", "boolean", "haze looks textures up directly")},
           uvParams()));
  add("texture", "checkerboard",
      join({used("color0", "spectrum", "0.4", "where the parities of 2u and 2v agree, >= 0"),
            used("color1", "spectrum", "0.2", "elsewhere, >= 0")},
           uvParams()));
  unsupported("texture",
              {"gridtexture", "curvature", "vertexcolors", "wireframe", "mesh_attribute", "volume"},
              "");
  add("texture", "scale",
      {used("scale", "spectrum", "1", "factor on the nested texture, >= 0"),
       child("texture", "texture", "the texture scaled")});

  // --- medium, volume, phase ---
  add("medium", "homogeneous",
      join({used("sigmaS", "spectrum", "", "scattering coefficient, >= 0 (with sigmaA)"),
            used("sigmaA", "spectrum", "", "absorption coefficient, >= 0 (with sigmaS)"),
            used("sigmaT", "spectrum", "1 in Mitsuba 3", "extinction coefficient (with albedo)"),
            used("albedo", "spectrum", "0.75 in Mitsuba 3", "single-scattering albedo, in [0, 1]"),
            used("scale", "float", "1", "factor on the coefficients, >= 0"),
            used("g", "float", "0",
                 "similarity: sigmaS is multiplied by 1 - g, as Mitsuba's medium does"),
            refused("material", "string", "named medium materials are not supported (issue 14)"),
            child("phase", "phase", "the phase function (default isotropic)")},
           mediumSampling()));
  add("medium", "heterogeneous",
      join({renamed(child("density", "volume", "extinction coefficient, >= 0, times scale"),
                    "sigma_t"),
            child("albedo", "volume", "single-scattering albedo, in [0, 1] (default 1)"),
            refused("orientation", "volume", "microflake orientation volumes are not supported"),
            used("scale", "float", "1", "factor on the density, >= 0"),
            used("method", "string", "woodcock", "woodcock or simpson: haze tracks either way"),
            ignored("stepSize", "float",
                    "haze samples heterogeneous media by delta and ratio tracking"),
            refused("sigmaS", "spectrum", "a heterogeneous medium takes a density volume"),
            refused("sigmaA", "spectrum", "a heterogeneous medium takes a density volume"),
            renamed(
                ignored("sigmaT", "spectrum", "Mitsuba 0.6 reads it and uses the density volume"),
                "-"),
            ignored("material", "string", "Mitsuba 0.6 reads it and uses the density volume"),
            ignored("g", "float", "Mitsuba 0.6 reads it and uses the density volume"),
            child("phase", "phase", "the phase function (default isotropic)")},
           mediumSampling()));
  add("volume", "constvolume", {used("value", "spectrum", "1", "the value everywhere")});
  add("volume", "gridvolume",
      {used("filename", "string", "", "a Mitsuba .vol file (1 or 3 channels)"),
       used("toWorld", "transform", "identity", "grid to world"),
       ignored("sendData", "boolean", "haze keeps every volume in memory"),
       ignored("min", "point", "haze takes the grid's box from the file"),
       ignored("max", "point", "haze takes the grid's box from the file"),
       m3ignored("filter_type", "string", "haze interpolates trilinearly"),
       m3ignored("wrap_mode", "string", "haze clamps to the grid"),
       m3ignored("raw", "boolean", "haze reads the values as they are"),
       m3ignored("accel", "boolean", "haze builds its own majorant grid"),
       used("use_grid_bbox", "boolean", "false",
            "Mitsuba 3: place the grid at the file's box (else the unit cube, times to_world)"),
       m3ignored("max_value", "float", "haze computes the grid's maximum")});
  add("volume", "vdbvolume",
      {used("filename", "string", "", "an OpenVDB file (haze's own plugin)"),
       used("grid", "string", "density", "the float grid's name"),
       used("toWorld", "transform", "identity", "grid index space to world")});
  unsupported("volume", {"hgridvolume", "volcache"}, "");
  add("phase", "isotropic", {});
  add("phase", "hg", {used("g", "float", "0 (0.8 in Mitsuba 3)", "mean cosine, in (-1, 1)")});
  unsupported("phase",
              {"rayleigh", "kkay", "microflake", "mixturephase", "sssmicroflake", "sggx",
               "tabphase", "blendphase"},
              "");

  // --- emitter ---
  add("emitter", "point",
      join(emitterCommon(), {used("intensity", "spectrum", "1", "radiant intensity, >= 0"),
                             used("position", "point", "0, 0, 0", "position (or toWorld's origin)"),
                             used("toWorld", "transform", "identity", "places the light")}));
  add("emitter", "spot",
      join(emitterCommon(),
           {used("intensity", "spectrum", "1", "intensity at the centre, >= 0"),
            used("cutoffAngle", "float", "20", "half-angle of the cone, degrees, in (0, 90]"),
            used("beamWidth", "float", "3/4 of cutoffAngle", "half-angle of full intensity"),
            used("toWorld", "transform", "identity", "places and aims the light along +z"),
            refused("texture", "texture", "textured spot lights are not supported")}));
  add("emitter", "directional",
      join(emitterCommon(),
           {used("irradiance", "spectrum", "1", "irradiance, >= 0"),
            used("direction", "vector", "0, 0, 1", "direction of travel (or toWorld's +z)"),
            used("toWorld", "transform", "identity", "aims the light")}));
  add("emitter", "constant",
      join(
          emitterCommon(),
          {used("radiance", "spectrum", "1", "radiance from every direction, >= 0"),
           ignored("toWorld", "transform", "a constant environment looks the same in any frame")}));
  add("emitter", "area",
      join(emitterCommon(),
           {used("radiance", "spectrum", "", "emitted radiance, >= 0 (required)"),
            ignored("toWorld", "transform", "an area light is placed by its shape")}));
  add("emitter", "envmap",
      join(emitterCommon(),
           {used("filename", "string", "", "latitude-longitude radiance image (required)"),
            used("scale", "float", "1", "factor on the image's values, >= 0"),
            used("toWorld", "transform", "identity", "rotates the map (+y up, u = 0 toward -z)"),
            used("gamma", "float", "0",
                 "0: the file's (sRGB if 8- or 16-bit, else linear); -1: sRGB; else in (0, 10]"),
            ignored("cache", "boolean", "haze keeps no MIP-map cache file; the image is the same"),
            refused("bitmap", "data", "Mitsuba's in-memory image from another plugin"),
            refused("intensityScale", "float", "renamed 'scale' (Mitsuba 0.6 refuses it too)"),
            m3ignored("mis_compensation", "boolean", "haze samples by luminance; same image")}));
  unsupported("emitter", {"sunsky", "sky", "sun", "collimated", "projector", "distant"},
              "issue 14");

  // --- sensor, film, rfilter, sampler ---
  add("sensor", "perspective",
      join(join(sensorCommon(), fovParams()),
           {m3ignored("principal_point_offset_x", "float", "haze's principal point is the centre"),
            m3ignored("principal_point_offset_y", "float",
                      "haze's principal point is the centre")}));
  add("sensor", "orthographic", sensorCommon());
  {
    std::vector<ParamInfo> lens;
    for (ParamInfo& q : sensorCommon())
      if (q.name != "focusDistance") lens.push_back(std::move(q));
    add("sensor", "thinlens",
        join(join(lens, fovParams()),
             {used("apertureRadius", "float", "", "lens radius in scene units, >= 0 (required)"),
              used("focusDistance", "float", "farClip",
                   "distance of the sharp plane along the view axis, > 0")}));
  }
  add("sensor", "spherical",
      join({used("toWorld", "transform", "identity",
                 "places the panorama's centre (no scale): +y is the top row, -z the left edge")},
           shutter()));
  add("sensor", "radiancemeter",
      join({used("toWorld", "transform", "identity",
                 "the ray: from toWorld's origin along its +z (no scale); a 1x1 film"),
            m3used("origin", "point", "0, 0, 0", "Mitsuba 3: the ray's origin (without to_world)"),
            m3used("direction", "vector", "0, 0, 1",
                   "Mitsuba 3: the ray's direction (without to_world)")},
           shutter()));
  add("sensor", "irradiancemeter",
      join({refused("toWorld", "transform",
                    "an irradiance meter takes its place from its parent shape")},
           shutter()),
      S::Supported, "nested in the shape it measures: the irradiance averaged over it, 1x1");
  unsupported("sensor", {"telecentric", "fluencemeter", "perspective_rdist", "batch"}, "");
  add("film", "hdrfilm", filmParams(false));
  add("film", "ldrfilm", filmParams(true));
  {
    const char* why = "haze writes the format that the output file's extension names";
    std::vector<ParamInfo> m;
    for (ParamInfo& q : filmParams(false)) {
      if (q.name == "componentFormat" || q.name == "attachLog" || q.name == "channelNames" ||
          q.name == "banner")
        continue;
      if (q.name == "width") q = used("width", "integer", "1", "image width in pixels");
      if (q.name == "height") q = used("height", "integer", "1", "image height in pixels");
      m.push_back(std::move(q));
    }
    m.push_back(ignored("digits", "integer", why));
    m.push_back(ignored("variable", "string", why));
    add("film", "mfilm", m, S::Substituted,
        "rendered as an hdrfilm (box filter by default), with a warning: haze writes the format "
        "the -o file names");
  }
  unsupported("film", {"tiledhdrfilm", "specfilm"}, "");
  add("rfilter", "box", {used("radius", "float", "0.5", "half-width in pixels, > 0")});
  add("rfilter", "tent", {used("radius", "float", "1", "half-width in pixels, > 0")});
  add("rfilter", "gaussian", {used("stddev", "float", "0.5", "standard deviation in pixels, > 0")});
  const char* asGaussian = "rendered with a gaussian of standard deviation 0.5 (with a warning)";
  add("rfilter", "mitchell", {ignored("B", "float", asGaussian), ignored("C", "float", asGaussian)},
      S::Substituted, asGaussian);
  add("rfilter", "catmullrom", {}, S::Substituted, asGaussian);
  add("rfilter", "lanczos", {ignored("lobes", "integer", asGaussian)}, S::Substituted, asGaussian);
  add("sampler", "independent", samplerParams(false, false));
  const char* independent = "haze draws independent samples (the same expected image)";
  add("sampler", "stratified", samplerParams(true, false), S::Substituted, independent);
  add("sampler", "ldsampler", samplerParams(true, false), S::Substituted, independent);
  add("sampler", "halton", samplerParams(false, true), S::Substituted, independent);
  add("sampler", "hammersley", samplerParams(false, true), S::Substituted, independent);
  add("sampler", "sobol", samplerParams(false, true), S::Substituted, independent);
  add("sampler", "multijitter", samplerParams(false, false), S::Substituted, independent);
  add("sampler", "orthogonal", samplerParams(false, false), S::Substituted, independent);

  // --- integrator ---
  add("integrator", "volpath", pathParams());
  add("integrator", "volpath_simple", pathParams(), S::Supported, "the same as volpath");
  add("integrator", "photonmapper",
      {used("globalPhotons", "integer", "250000", "photons in the surface map"),
       used("causticPhotons", "integer", "250000", "photons in the caustic map"),
       used("volumePhotons", "integer", "250000", "photons in the volume map"),
       used("directSamples", "integer", "16", "light samples at a diffuse surface"),
       used("glossySamples", "integer", "32", "BSDF samples at a glossy surface"),
       used("maxDepth", "integer", "-1", "longest path (-1: no limit)"),
       used("rrDepth", "integer", "5", "Russian roulette from this depth on"),
       used("globalLookupRadius", "float", "0.05", "surface lookup radius, of the scene's size"),
       used("causticLookupRadius", "float", "0.0125", "caustic lookup radius, of the scene's size"),
       used("lookupSize", "integer", "120", "photons per surface lookup"),
       ignored("globalLookupSize", "integer", "haze's surface lookups use lookupSize"),
       ignored("causticLookupSize", "integer", "haze's surface lookups use lookupSize"),
       used("volumeLookupSize", "integer", "120", "photons per volume lookup"),
       used("hideEmitters", "boolean", "false", "emitters seen directly are black"),
       ignored("granularity", "integer", "haze sizes its photon batches itself"),
       ignored("maxSpecularDepth", "integer",
               "specular chains end by maxDepth and Russian roulette"),
       ignored("gatherLocally", "boolean", "haze gathers every photon map locally"),
       ignored("autoCancelGathering", "boolean", "haze's photon tracing has a path cap instead"),
       used("volumeEstimate", "string", "march", "haze: march (Jensen 98) or beam (Jarosz 08)"),
       used("stepSize", "float", "0 (automatic)", "haze: the march's step"),
       used("volumeLookupRadius", "float", "0 (unbounded)", "haze: volume lookup radius"),
       used("volumeDirect", "string", "photons", "haze: photons or sampled single scattering"),
       used("beamRadii", "string", "adaptive", "haze: adaptive or fixed photon radii"),
       used("radiusScale", "float", "1", "haze: factor on the beam radii"),
       used("volumeKernel", "string", "constant", "haze: constant or biweight"),
       used("alpha", "float", "0.5", "haze: progressive radius reduction, in (0, 1]"),
       used("beamQuery", "string", "bvh", "haze: bvh or embree")});
  const char* asVolpath = "rendered with volpath, which converges to the same image";
  const char* sampling = "a sampling choice of that integrator; volpath's image is the same";
  auto samplingParams = [&](std::initializer_list<const char*> names) {
    std::vector<ParamInfo> p = pathParams();
    for (const char* n : names) p.push_back(ignored(n, "", sampling));
    return p;
  };
  add("integrator", "path", pathParams(), S::Substituted, asVolpath);
  add("integrator", "direct", samplingParams({"shadingSamples", "emitterSamples", "bsdfSamples"}),
      S::Substituted, "rendered with volpath with maxDepth 2 (direct illumination only)");
  add("integrator", "bdpt", samplingParams({"lightImage", "sampleDirect", "showWeighted"}),
      S::Substituted, asVolpath);
  add("integrator", "ptracer", samplingParams({"bruteForce", "granularity"}), S::Substituted,
      asVolpath);
  add("integrator", "pssmlt",
      samplingParams({"bidirectional", "pLarge", "directSamples", "luminanceSamples", "twoStage"}),
      S::Substituted, asVolpath);
  add("integrator", "mlt",
      samplingParams({"directSamples", "luminanceSamples", "twoStage", "bidirectionalMutation",
                      "lensPerturbation", "multiChainPerturbation", "causticPerturbation",
                      "manifoldPerturbation", "lambda"}),
      S::Substituted, asVolpath);
  add("integrator", "erpt",
      samplingParams({"numChains", "maxChains", "chainLength", "directSamples", "lensPerturbation",
                      "multiChainPerturbation", "causticPerturbation", "manifoldPerturbation",
                      "lambda"}),
      S::Substituted, asVolpath);
  for (const char* type : {"volpathmis", "prbvolpath", "prb", "prb_basic"})
    add("integrator", type, pathParams(), S::Substituted, asVolpath);
  const char* asPhotons = "rendered with photonmapper (progressive passes under --time)";
  for (const char* type : {"ppm", "sppm"})
    add("integrator", type,
        {renamed(used("photonCount", "integer", "250000", "photons per pass, in each map"), "-"),
         used("maxDepth", "integer", "-1", "longest path"),
         used("rrDepth", "integer", "3", "Russian roulette from this depth on"),
         used("alpha", "float", "0.7", "progressive radius reduction"),
         ignored("initialRadius", "float", "haze sizes its radii from the photon density"),
         ignored("granularity", "integer", "haze sizes its photon batches itself"),
         ignored("autoCancelGathering", "boolean", "haze's photon tracing has a path cap instead"),
         ignored("maxPasses", "integer", "give --spp or --time")},
        S::Substituted, asPhotons);
  return t;
}

}  // namespace

const ParamInfo* PluginInfo::find(const std::string& name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

const std::vector<PluginInfo>& pluginTable() {
  static const std::vector<PluginInfo> table = makeTable();
  return table;
}

const PluginInfo* findPlugin(const std::string& element, const std::string& type) {
  for (const auto& p : pluginTable())
    if (p.element == element && p.type == type) return &p;
  return nullptr;
}

std::string mitsuba3Name(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(name[i]);
    bool upper = std::isupper(c);
    if (upper && i > 0 && !std::isupper(static_cast<unsigned char>(name[i - 1]))) out += '_';
    out += char(std::tolower(c));
  }
  return out;
}

std::string mitsuba3NameOf(const ParamInfo& p) {
  if (p.mitsuba3Only) return p.name;
  if (!p.mitsuba3.empty()) return p.mitsuba3;
  return mitsuba3Name(p.name);
}

}  // namespace haze
