// The plugin table: the helpers, the shapes, textures, media and emitters, and the
// lookups. The BSDFs' entries are in plugin_table_bsdfs.cpp, the sensors' and
// integrators' in plugin_table_sensors.cpp.
#include "scene/plugin_table.h"

#include <fmt/format.h>

#include <cctype>
#include <utility>

#include "scene/plugin_table_detail.h"

namespace haze {

namespace plugin_table {

using U = ParamUse;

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

ParamInfo m3used(const char* name, const char* kind, const char* def, const char* meaning) {
  return {name, kind, def, meaning, U::Used, "", true};
}
const char* const kMotion = "haze renders no motion blur";

}  // namespace plugin_table

namespace {

using namespace plugin_table;
using S = PluginStatus;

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
std::vector<ParamInfo> mediumSampling() {
  const char* why =
      "haze samples distances by its own strategy (one hero channel per path, weighted by "
      "the balance heuristic over the channels' path densities); the expected image is the "
      "same";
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
  TableBuilder b{t};
  addBsdfs(b);

  // --- shape ---
  b.add("shape", "obj",
        join(meshParams(),
             {used("flipTexCoords", "boolean", "true", "flips the v coordinate"),
              refused("shapeIndex", "integer", "haze loads every object of the file as one mesh"),
              ignored("collapse", "boolean", "haze always merges the file's objects into one mesh"),
              ignored("loadMaterials", "boolean", "materials come from the scene file")}));
  b.add("shape", "ply",
        join(meshParams(), {ignored("srgb", "boolean", "vertex colours are not read")}));
  {
    // meshParams() with a maxSmoothAngle of its own: the loader warns about it itself and
    // replaces the file's normals by smooth ones.
    std::vector<ParamInfo> params;
    for (ParamInfo& q : meshParams())
      if (q.name != "maxSmoothAngle") params.push_back(std::move(q));
    b.add(
        "shape", "serialized",
        join(params, {used("shapeIndex", "integer", "0", "which mesh of the file, >= 0"),
                      ignored("maxSmoothAngle", "float",
                              "haze smooths the normals over all angles (replacing the file's)")}));
  }
  b.add("shape", "rectangle", shapeCommon());
  b.add("shape", "disk", shapeCommon());
  b.add("shape", "cube",
        join(shapeCommon(), {ignored("faceNormals", "boolean", "a cube's faces are flat anyway")}));
  b.add("shape", "sphere",
        join(shapeCommon(), {used("center", "point", "0, 0, 0", "centre"),
                             used("radius", "float", "1", "radius, > 0")}));
  b.add("shape", "cylinder",
        join(shapeCommon(),
             {used("p0", "point", "0, 0, 0", "start of the axis"),
              used("p1", "point", "0, 0, 1", "end of the axis, != p0"),
              used("radius", "float", "1", "radius, > 0; an open tube (no end caps)")}));
  b.add("shape", "shapegroup",
        {child("shape", "shape", "the shapes the group holds (no emitters)")}, S::Supported,
        "placed only by instances");
  b.add("shape", "instance",
        {used("toWorld", "transform", "identity", "places the group's shapes"),
         child("shapegroup", "shape", "the shapegroup (a <ref> to it)")},
        S::Supported, "flattened: each instance's triangles are stored");
  b.unsupported("shape", {"hair", "heightfield", "sdfgrid", "bsplinecurve", "linearcurve"}, "");

  // --- texture ---
  b.add("texture", "bitmap",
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
  b.add("texture", "checkerboard",
        join({used("color0", "spectrum", "0.4", "where the parities of 2u and 2v agree, >= 0"),
              used("color1", "spectrum", "0.2", "elsewhere, >= 0")},
             uvParams()));
  b.unsupported(
      "texture",
      {"gridtexture", "curvature", "vertexcolors", "wireframe", "mesh_attribute", "volume"}, "");
  b.add("texture", "scale",
        {used("scale", "spectrum", "1",
              "factor on the nested texture (the parameter it drives checks the range: a bump "
              "map's may be negative)"),
         child("texture", "texture", "the texture scaled")});

  // --- medium, volume, phase ---
  b.add("medium", "homogeneous",
        join({used("sigmaS", "spectrum", "", "scattering coefficient, >= 0 (with sigmaA)"),
              used("sigmaA", "spectrum", "", "absorption coefficient, >= 0 (with sigmaS)"),
              used("sigmaT", "spectrum or constvolume", "1 in Mitsuba 3",
                   "extinction coefficient (with albedo)"),
              used("albedo", "spectrum or volume", "0.75 in Mitsuba 3",
                   "single-scattering albedo, in [0, 1]; a gridvolume (Mitsuba 3) varies it in "
                   "space under a grey sigma_t"),
              m3used("has_spectral_extinction", "boolean", "true",
                     "false promises a grey sigma_t (haze warns if it is not, and renders it)"),
              used("scale", "float", "1", "factor on the coefficients, >= 0"),
              used("g", "float", "0",
                   "similarity: sigmaS is multiplied by 1 - g, as Mitsuba's medium does"),
              refused("material", "string", "named medium materials are not supported"),
              child("phase", "phase", "the phase function (default isotropic)")},
             mediumSampling()));
  b.add("medium", "heterogeneous",
        join({renamed(child("density", "volume",
                            "extinction coefficient, >= 0, times scale; 3 channels: a "
                            "coloured sigma_t (Mitsuba 3)"),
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
              m3ignored("has_spectral_extinction", "boolean",
                        "haze tracks a coloured sigma_t by its channels either way"),
              child("phase", "phase", "the phase function (default isotropic)")},
             mediumSampling()));
  b.add("volume", "constvolume", {used("value", "spectrum", "1", "the value everywhere")});
  b.add("volume", "gridvolume",
        {used("filename", "string", "", "a Mitsuba .vol file (1 or 3 channels)"),
         used("toWorld", "transform", "identity", "grid to world"),
         ignored("sendData", "boolean", "haze keeps every volume in memory"),
         ignored("min", "point", "haze takes the grid's box from the file"),
         ignored("max", "point", "haze takes the grid's box from the file"),
         m3used("filter_type", "string", "trilinear",
                "trilinear or nearest (Mitsuba 3: values at the cells' centres)"),
         m3used("wrap_mode", "string", "clamp",
                "clamp, repeat or mirror: what a lookup past the outer cells' centres reads"),
         m3ignored("raw", "boolean", "haze reads the values as they are"),
         m3ignored("accel", "boolean", "haze builds its own majorant grid"),
         used("use_grid_bbox", "boolean", "false",
              "Mitsuba 3: place the grid at the file's box (else the unit cube, times to_world)"),
         m3ignored("max_value", "float", "haze computes the grid's maximum")});
  b.add("volume", "vdbvolume",
        {used("filename", "string", "", "an OpenVDB file (haze's own plugin)"),
         used("grid", "string", "density", "the float grid's name"),
         used("toWorld", "transform", "identity", "grid index space to world")});
  b.unsupported("volume", {"hgridvolume", "volcache"}, "");
  b.add("phase", "isotropic", {});
  b.add("phase", "hg", {used("g", "float", "0 (0.8 in Mitsuba 3)", "mean cosine, in (-1, 1)")});
  b.unsupported("phase",
                {"rayleigh", "kkay", "microflake", "mixturephase", "sssmicroflake", "sggx",
                 "tabphase", "blendphase"},
                "");

  // --- emitter ---
  b.add(
      "emitter", "point",
      join(emitterCommon(), {used("intensity", "spectrum", "1", "radiant intensity, >= 0"),
                             used("position", "point", "0, 0, 0", "position (or toWorld's origin)"),
                             used("toWorld", "transform", "identity", "places the light")}));
  b.add("emitter", "spot",
        join(emitterCommon(),
             {used("intensity", "spectrum", "1", "intensity at the centre, >= 0"),
              used("cutoffAngle", "float", "20", "half-angle of the cone, degrees, in (0, 90]"),
              used("beamWidth", "float", "3/4 of cutoffAngle", "half-angle of full intensity"),
              used("toWorld", "transform", "identity", "places and aims the light along +z"),
              refused("texture", "texture", "textured spot lights are not supported")}));
  b.add("emitter", "directional",
        join(emitterCommon(),
             {used("irradiance", "spectrum", "1", "irradiance, >= 0"),
              used("direction", "vector", "0, 0, 1", "direction of travel (or toWorld's +z)"),
              used("toWorld", "transform", "identity", "aims the light")}));
  b.add("emitter", "constant",
        join(emitterCommon(),
             {used("radiance", "spectrum", "1", "radiance from every direction, >= 0"),
              ignored("toWorld", "transform",
                      "a constant environment looks the same in any frame")}));
  b.add("emitter", "area",
        join(emitterCommon(),
             {used("radiance", "spectrum", "", "emitted radiance, >= 0 (required)"),
              ignored("toWorld", "transform", "an area light is placed by its shape")}));
  b.add(
      "emitter", "envmap",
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
  b.add("emitter", "collimated",
        join(emitterCommon(), {used("power", "spectrum", "1", "flux along the beam, >= 0"),
                               used("toWorld", "transform", "identity",
                                    "the beam: from toWorld's origin along its +z (no scale)")}),
        S::Supported,
        "reaches the image only through photons: black with volpath (as in Mitsuba's path "
        "tracers)");
  b.unsupported("emitter", {"sunsky", "sky", "sun", "projector", "distant"}, "issue 14");

  addSensorsAndIntegrators(b);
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
