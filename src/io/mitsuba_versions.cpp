#include "io/mitsuba_versions.h"

#include "scene/plugin_table.h"

namespace haze::loader {

// A Mitsuba 2/3 plugin's parameter and child names to 0.6's: each name that is the
// Mitsuba 3 spelling of a parameter in the plugin's table becomes that parameter.
void toMitsuba06Names(PluginSpec& spec) {
  spec.mitsuba3 = true;
  spec.params.props.useMitsuba3Spelling();
  const PluginInfo* info = findPlugin(spec.element, spec.type);
  if (!info) return;
  auto map = [&](const std::string& name) -> std::string {
    for (const ParamInfo& p : info->params)
      if (!p.mitsuba3Only && mitsuba3NameOf(p) == name) return p.name;
    return name;
  };
  for (const auto& [name, value] : spec.params.props.entries()) {
    std::string old = map(name);
    if (old != name) spec.params.rename(name, old);
  }
  for (Child& c : spec.children)
    if (!c.name.empty()) c.name = map(c.name);
}

// Mitsuba's upgrade rules for 0.2 and 0.3 files (its data/schema/upgrade_*.xsl, which
// mtsgui applies), for what haze reads: renamed plugins and parameters, and the
// camera's handedness flip of 0.4. (0.5's only rule renames bump, which haze lacks.)
std::string upgradedType(const std::string& element, const std::string& type, int minor) {
  if (minor < 3 && element == "bsdf" && type == "lambertian") return "diffuse";
  if (element == "film" && type == "exrfilm") return "hdrfilm";
  if (element == "film" && type == "pngfilm") return "ldrfilm";
  return type;
}

void upgradeOldNames(PluginSpec& spec, const std::string& tag, int minor) {
  Properties& p = spec.params.props;
  auto rename = [&](const char* from, const char* to) { spec.params.rename(from, to); };
  if (minor < 3) {  // 0.2 -> 0.3
    if (spec.element == "shape" && spec.type == "sphere") rename("inverted", "flipNormals");
    rename("sizeMultiplier", "densityMultiplier");
  }
  // 0.3 -> 0.4
  if (tag == "luminaire" && (spec.type == "area" || spec.type == "constant"))
    rename("intensity", "radiance");
  if (tag == "luminaire" && spec.type == "directional") rename("intensity", "irradiance");
  if (spec.element == "integrator") rename("luminaireSamples", "emitterSamples");
  if (spec.element == "sampler") rename("depth", "dimension");
  if (spec.element == "film") rename("alpha", "pixelFormat");
  rename("focusDepth", "focusDistance");
  rename("intensityScale", "scale");
  rename("densityMultiplier", "scale");
  if (tag == "camera") {
    if (spec.type == "perspective" && !p.has("fovAxis")) {
      // mapSmallerSide (default true) became fovAxis.
      bool smaller = !p.has("mapSmallerSide") || p.getBool("mapSmallerSide", true);
      p.replace("fovAxis", Properties::Kind::String, std::string(smaller ? "smaller" : "larger"),
                spec.loc);
      spec.params.kinds["fovAxis"] = Properties::Kind::String;
    }
    // 0.4 mirrored the camera's x ("fix the handedness").
    Transform t = p.getTransform("toWorld", Transform());
    p.replace("toWorld", Properties::Kind::Transform, t * Transform::scale({-1, 1, 1}),
              p.locOf("toWorld"));
  }
}

}  // namespace haze::loader
