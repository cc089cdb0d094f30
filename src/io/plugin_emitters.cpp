// <emitter>: one builder per type and the table that names them; an area emitter waits
// for the shape it is nested in (Builder::addToScene).
#include <fmt/format.h>

#include "io/plugin_envmap.h"
#include "io/plugins.h"

namespace haze::loader {

const std::vector<Registration>& Builder::emitterTypes() {
  static const std::vector<Registration> r = {
      {"point", &Builder::buildPoint},
      {"spot", &Builder::buildSpot},
      {"directional", &Builder::buildDirectional},
      {"constant", &Builder::buildConstant},
      {"envmap", &Builder::buildEnvmap},
      {"area", &Builder::buildArea},
      {"collimated", &Builder::buildCollimated},
  };
  return r;
}

void Builder::buildPoint(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  if (p.has("position") && p.has("toWorld"))
    p.fail("position", "and 'toWorld' cannot both be given");
  Vec3 pos = p.getTransform("toWorld", Transform()).point({0, 0, 0});
  pos = p.getPoint("position", pos);
  finishEmitter(s, o,
                std::make_shared<PointLight>(pos, p.getNonNegativeColor("intensity", Color(1.0f))));
}

void Builder::buildSpot(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  Transform toWorld = p.getTransform("toWorld", Transform());
  Color intensity = p.getNonNegativeColor("intensity", Color(1.0f));
  float cutoff = p.getFloatInRange("cutoffAngle", 20.0f, 0.0f, 90.0f, true, false);
  float beam = p.getFloatInRange("beamWidth", cutoff * 0.75f, 0.0f, cutoff, true, false);
  finishEmitter(s, o, std::make_shared<SpotLight>(toWorld, intensity, cutoff, beam));
}

void Builder::buildDirectional(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  if (p.has("direction") && p.has("toWorld"))
    p.fail("direction", "and 'toWorld' cannot both be given");
  Vec3 d = p.getTransform("toWorld", Transform()).vector({0, 0, 1});
  d = p.getVector("direction", d);
  if (!(length(d) > 0))
    p.fail(p.has("direction") ? "direction" : "toWorld", "gives a zero direction");
  finishEmitter(
      s, o,
      std::make_shared<DirectionalLight>(d, p.getNonNegativeColor("irradiance", Color(1.0f))));
}

void Builder::buildConstant(PluginSpec& s, Object& o) {
  finishEmitter(s, o,
                std::make_shared<ConstantEnvironment>(
                    s.params.props.getNonNegativeColor("radiance", Color(1.0f))));
}

void Builder::buildEnvmap(PluginSpec& s, Object& o) {
  finishEmitter(s, o, buildEnvironmentMap(s.params.props));
}

void Builder::buildCollimated(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  Transform toWorld = p.getTransform("toWorld", Transform());
  if (hasScale(toWorld))
    p.fail("toWorld", "must not contain a scale factor for a collimated beam (as in Mitsuba)");
  Ray beam{toWorld.point({0, 0, 0}), normalize(toWorld.vector({0, 0, 1}))};
  finishEmitter(
      s, o, std::make_shared<CollimatedLight>(beam, p.getNonNegativeColor("power", Color(1.0f))));
}

void Builder::buildArea(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  if (!p.has("radiance")) p.fail("radiance", "is required");
  o.areaEmitter = true;
  o.radiance = p.getNonNegativeColor("radiance", Color(0.0f));
  if (Child* m = takeOne(s, "medium"))
    throwInput(m->loc,
               "an area emitter sits in its shape's exterior medium; give the "
               "medium to the shape (<ref name=\"exterior\" .../>)");
}

void Builder::finishEmitter(PluginSpec& s, Object& o, std::shared_ptr<Light> light) {
  if (Child* m = takeOne(s, "medium")) light->medium = m->obj->medium.get();
  light->id = s.id;
  o.light = std::move(light);
}

}  // namespace haze::loader
