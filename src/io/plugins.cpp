#include "io/plugins.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/log.h"
#include "io/plugin_envmap.h"
#include "io/vdb_io.h"
#include "io/vol_io.h"
#include "scene/ior.h"

namespace haze::loader {

using xml::joinNames;
using xml::suggestion;

namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string childDesc(const Child& c) {
  if (!c.refId.empty()) return fmt::format("<ref id=\"{}\"> (a <{}>)", c.refId, c.element);
  return fmt::format("a <{}>", c.element);
}

}  // namespace

bool hasScale(const Transform& t) {
  for (int j = 0; j < 3; ++j) {
    double l2 = 0;
    for (int i = 0; i < 3; ++i) l2 += t.matrix().m[i][j] * t.matrix().m[i][j];
    if (std::abs(std::sqrt(l2) - 1.0) > 1e-3) return true;
  }
  return false;
}

const std::vector<std::string>& pluginElements() {
  static const std::vector<std::string> names = {"bsdf",    "shape",      "medium",  "phase",
                                                 "emitter", "sensor",     "film",    "rfilter",
                                                 "sampler", "integrator", "texture", "volume"};
  return names;
}

std::optional<std::vector<std::string>> supportedTypes(const std::string& element) {
  auto names = [](const auto& registry) {
    std::vector<std::string> v;
    for (const auto& r : registry) v.emplace_back(r.type);
    return v;
  };
  if (element == "bsdf") return names(bsdfRegistry());
  if (element == "texture") return names(textureRegistry());
  if (const auto* r = Builder::registry(element)) return names(*r);
  return std::nullopt;
}

const std::vector<Registration>* Builder::registry(const std::string& e) {
  if (e == "shape") return &shapeTypes();
  if (e == "emitter") return &emitterTypes();
  if (e == "medium") return &mediumTypes();
  if (e == "volume") return &volumeTypes();
  if (e == "phase") return &phaseTypes();
  if (e == "sensor") return &sensorTypes();
  if (e == "film") return &filmTypes();
  if (e == "rfilter") return &rfilterTypes();
  if (e == "sampler") return &samplerTypes();
  return nullptr;
}

const std::vector<Registration>& Builder::mediumTypes() {
  static const std::vector<Registration> r = {{"homogeneous", &Builder::buildHomogeneous},
                                              {"heterogeneous", &Builder::buildHeterogeneous}};
  return r;
}

const std::vector<Registration>& Builder::volumeTypes() {
  static const std::vector<Registration> r = {{"constvolume", &Builder::buildConstVolume},
                                              {"gridvolume", &Builder::buildGridVolume},
                                              {"vdbvolume", &Builder::buildVdbVolume}};
  return r;
}

const std::vector<Registration>& Builder::phaseTypes() {
  static const std::vector<Registration> r = {{"isotropic", &Builder::buildIsotropic},
                                              {"hg", &Builder::buildHenyeyGreenstein}};
  return r;
}

void checkPluginType(const std::string& element, const std::string& type, const SourceLoc& loc) {
  auto supported = supportedTypes(element);
  if (!supported) return;  // integrator: any type, checked by the integrator layer
  if (contains(*supported, type)) return;
  const PluginInfo* info = findPlugin(element, type);
  if (info && info->status == PluginStatus::Unsupported)
    throwInput(loc, "unsupported {} type '{}'; supported: {}", element, type,
               joinNames(*supported));
  throwInput(loc, "unknown {} type '{}'{}; supported: {}", element, type,
             suggestion(type, *supported), joinNames(*supported));
}

std::vector<Child*> takeChildren(PluginSpec& s, const std::string& element) {
  std::vector<Child*> out;
  for (auto& c : s.children)
    if (c.element == element) {
      c.used = true;
      out.push_back(&c);
    }
  return out;
}

Child* takeOne(PluginSpec& s, const std::string& element) {
  std::vector<Child*> cs = takeChildren(s, element);
  if (cs.size() > 1)
    throwInput(cs[1]->loc, "<{} type=\"{}\"> has more than one <{}> (the first is at line {})",
               s.element, s.type, element, cs[0]->loc.line);
  return cs.empty() ? nullptr : cs[0];
}

Color getColorInRange(const Properties& p, const std::string& name, const Color& def, float lo,
                      float hi) {
  Color c = p.getColor(name, def);
  if (c.minValue() < lo || c.maxValue() > hi)
    p.fail(name, fmt::format("is ({}, {}, {}): every channel must be in [{}, {}]", c.r, c.g, c.b,
                             lo, hi));
  return c;
}

std::shared_ptr<Object> Builder::build(PluginSpec& s) {
  auto o = std::make_shared<Object>();
  o->element = s.element;
  o->type = s.type;
  o->id = s.id;
  o->loc = s.loc;
  const std::string& e = s.element;
  if (e == "bsdf") {
    buildBsdf(s, *o);
  } else if (e == "texture") {
    buildTexture(s, *o);
  } else if (const auto* types = registry(e)) {
    const Registration* r = findRegistration(*types, s.type);
    if (!r) throwInput(s.loc, "unknown {} type '{}'", e, s.type);  // checkPluginType said so
    (this->*(r->build))(s, *o);
  } else if (e != "integrator") {
    throwInput(s.loc, "<{}> is not supported", e);
  }
  if (e == "integrator") {
    // A wrapper (Mitsuba's adaptive, irrcache, aov, a fork's statistics) renders what the
    // integrator inside it renders: haze renders that one.
    if (s.params.props.strict() && !findPlugin("integrator", s.type))
      throwInput(s.loc,
                 "unknown integrator type '{}' (an error with --strict; haze would render it "
                 "with volpath)",
                 s.type);
    if (Child* inner = takeOne(s, "integrator")) {
      logWarning(
          fmt::format("{}: <integrator type=\"{}\"> wraps <integrator type=\"{}\">; "
                      "haze renders the inner one and ignores the wrapper's parameters",
                      s.loc.str(), s.type, inner->obj->integrator.pluginType()));
      o->integrator = inner->obj->integrator;
      for (const auto& [name, value] : s.params.props.entries()) s.params.props.declare(name);
    } else {
      s.params.props.checkAllUsed(true);
      o->integrator = s.params.props;  // the rest read by the integrator
    }
  } else {
    s.params.props.checkAllUsed();
  }
  for (const auto& c : s.children)
    if (!c.used)
      throwInput(c.loc, "<{} type=\"{}\"> cannot contain {}", s.element, s.type, childDesc(c));
  if (o->shape) o->shape->loc = s.loc;
  if (o->light) o->light->loc = s.loc;
  if (o->camera) o->camera->loc = s.loc;
  return o;
}

void Builder::buildIsotropic(PluginSpec&, Object& o) {
  o.phase = std::make_shared<IsotropicPhase>();
}

void Builder::buildHenyeyGreenstein(PluginSpec& s, Object& o) {
  const float def = s.mitsuba3 ? 0.8f : 0.0f;  // Mitsuba 3's hg defaults to g = 0.8
  float g = s.params.props.getFloatInRange("g", def, -1.0f, 1.0f, true, true);
  o.phase = std::make_shared<HenyeyGreenstein>(g);
}

void Builder::buildConstVolume(PluginSpec& s, Object& o) {
  o.volume = std::make_shared<ConstVolume>(s.params.props.getColor("value", Color(1.0f)));
}

namespace {
std::string volumePath(const Properties& p) {
  std::string name = p.getString("filename");
  SourceLoc at = p.locOf("filename");
  auto path = xml::resolvePath(name, at.file);
  if (!path) throwInput(at, "volume file '{}' not found", name);
  return *path;
}
}  // namespace

void Builder::buildVdbVolume(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  std::string path = volumePath(p);
  Transform toWorld = p.getTransform("toWorld", Transform());
  o.volume = readVdbVolume(path, p.getString("grid", "density"), toWorld, p.locOf("filename"));
}

void Builder::buildGridVolume(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  std::string path = volumePath(p), name = p.getString("filename");
  SourceLoc at = p.locOf("filename");
  Transform toWorld = p.getTransform("toWorld", Transform());
  GridData grid = readVol(path, at);
  // Mitsuba 3 places a grid in the unit cube (times to_world) unless use_grid_bbox.
  if (s.mitsuba3 && !p.getBool("use_grid_bbox", false)) grid.box = Bounds3{Vec3(0.0f), Vec3(1.0f)};
  p.declare("use_grid_bbox");
  // A simulator's rounding leaves densities a little below 0: up to 1% of the largest
  // value they become 0, with a warning; more negative ones stay an error (the medium
  // refuses them).
  float lo = kInfinity, hi = -kInfinity;
  for (float v : grid.values) lo = std::min(lo, v), hi = std::max(hi, v);
  if (lo < 0 && lo >= -0.01f * std::max(hi, 0.0f)) {
    size_t n = 0;
    for (float& v : grid.values) n += v < 0 ? (v = 0, 1) : 0;
    logWarning(fmt::format("{}: volume file '{}': {} values below 0 (the lowest {}) are taken as 0",
                           at.str(), name, n, lo));
  }
  // Mitsuba 3 samples a grid as a texture: values at the cells' centres, wrapped past them.
  GridLayout layout = s.mitsuba3 ? GridLayout::Cells : GridLayout::Nodes;
  std::string wrap = "clamp";
  bool nearest = false;
  if (s.mitsuba3) {
    wrap = p.getEnum("wrap_mode", "clamp", {"clamp", "repeat", "mirror"});
    nearest = p.getEnum("filter_type", "trilinear", {"trilinear", "nearest"}) == "nearest";
  }
  o.volume = std::make_shared<GridVolume>(std::move(grid), toWorld, name, layout,
                                          wrap == "repeat"   ? GridWrap::Repeat
                                          : wrap == "mirror" ? GridWrap::Mirror
                                                             : GridWrap::Clamp,
                                          nearest);
}

void Builder::buildHeterogeneous(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  std::shared_ptr<const Volume> density, albedo;
  for (Child* c : takeChildren(s, "volume")) {
    if (c->name == "density" && !density)
      density = c->obj->volume;
    else if (c->name == "albedo" && !albedo)
      albedo = c->obj->volume;
    else
      throwInput(c->loc,
                 "<medium type=\"heterogeneous\"> takes one volume named \"density\" and one "
                 "named \"albedo\" (this one is named \"{}\")",
                 c->name);
  }
  if (!density)
    throwInput(s.loc, "<medium type=\"heterogeneous\"> needs a volume named \"density\"");
  // Mitsuba 3 also takes the albedo as a value, and defaults it to 0.75 (0.6: 1).
  if (!albedo && p.has("albedo"))
    albedo = std::make_shared<ConstVolume>(getColorInRange(p, "albedo", Color(1.0f), 0, 1));
  if (!albedo) albedo = std::make_shared<ConstVolume>(Color(s.mitsuba3 ? 0.75f : 1.0f));
  // A coloured density is Mitsuba 3's RGB sigma_t; Mitsuba 0.6 refuses it.
  if (density->channels() > 1 && !s.mitsuba3)
    logWarning(
        fmt::format("{}: the density volume ({}) has {} channels: haze takes it as a "
                    "coloured sigma_t, as Mitsuba 3 does (Mitsuba 0.6 refuses it)",
                    s.loc.str(), density->describe(), density->channels()));
  // Densities must be >= 0 and albedos in [0, 1], at every stored value.
  auto check = [&](const Volume& v, const char* what, float hi, const char* rule) {
    auto [lo, top] = v.valueRange();
    if (!(lo >= 0 && top <= hi))
      throwInput(s.loc,
                 "<medium type=\"heterogeneous\">: the {} volume ({}) has values in [{}, {}]; "
                 "{}",
                 what, v.describe(), lo, top, rule);
  };
  check(*density, "density", kInfinity, "a density must be >= 0");
  check(*albedo, "albedo", 1.0f, "an albedo must be in [0, 1]");
  float scale = p.getFloatInRange("scale", 1.0f, 0.0f, 1e30f);
  p.getEnum("method", "woodcock", {"woodcock", "simpson"});
  auto m = std::make_shared<HeterogeneousMedium>(density, albedo, scale);
  if (Child* ph = takeOne(s, "phase")) m->setPhase(ph->obj->phase);
  m->id = s.id;
  o.medium = m;
  scene_.media.push_back(m);
}

// Mitsuba 3 reads a homogeneous medium's albedo and sigma_t as volumes: a constvolume
// stands for its value; an albedo grid is returned (the medium's extinction stays
// constant, its albedo varies).
std::shared_ptr<const Volume> homogeneousVolumes(PluginSpec& s) {
  std::shared_ptr<const Volume> albedoGrid;
  for (Child* c : takeChildren(s, "volume")) {
    if (c->name != "albedo" && c->name != "sigmaT")
      throwInput(c->loc,
                 "<medium type=\"homogeneous\"> takes volumes named \"albedo\" and \"sigma_t\" "
                 "(this one is named \"{}\")",
                 c->name);
    const std::string shown = c->name == "sigmaT" ? "sigma_t" : c->name;
    if (s.params.props.has(c->name))
      throwInput(c->loc, "<medium type=\"homogeneous\">: '{}' is given as a value and as a volume",
                 shown);
    const Volume& v = *c->obj->volume;
    if (dynamic_cast<const ConstVolume*>(&v)) {
      s.params.props.replace(c->name, Properties::Kind::Color, v.lookupColor(Vec3(0.0f)), c->loc);
    } else if (c->name == "albedo") {
      albedoGrid = c->obj->volume;
    } else {
      throwInput(c->loc,
                 "<medium type=\"homogeneous\">: sigma_t given as {} varies in space: that is a "
                 "heterogeneous medium (give it as its density)",
                 v.describe());
    }
  }
  return albedoGrid;
}

void Builder::buildHomogeneous(PluginSpec& s, Object& o) {
  const Properties& p = s.params.props;
  const std::shared_ptr<const Volume> albedoGrid = homogeneousVolumes(s);
  if (albedoGrid && !p.has("albedo"))  // a placeholder, the grid checked and used below
    s.params.props.replace("albedo", Properties::Kind::Float, 0.5, s.loc);
  if (p.has("material"))
    p.fail("material",
           "names a medium material: named medium materials are not supported; "
           "give sigmaS/sigmaA");
  if (s.mitsuba3 && !p.has("sigmaS") && !p.has("sigmaA")) {
    // Mitsuba 3's homogeneous: sigma_t defaults to 1 and albedo to 0.75.
    if (!p.has("sigmaT")) s.params.props.replace("sigmaT", Properties::Kind::Float, 1.0, s.loc);
    if (!p.has("albedo")) s.params.props.replace("albedo", Properties::Kind::Float, 0.75, s.loc);
  }
  bool hs = p.has("sigmaS"), ha = p.has("sigmaA"), ht = p.has("sigmaT"), hal = p.has("albedo");
  if ((hs || ha) && (ht || hal)) {
    std::string second = ht ? "sigmaT" : "albedo";
    p.fail(second, fmt::format("cannot be mixed with {}: give sigmaS and sigmaA, or sigmaT and "
                               "albedo",
                               hs ? "sigmaS" : "sigmaA"));
  }
  Color sigmaS, sigmaA;
  if (hs && ha) {
    sigmaS = p.getNonNegativeColor("sigmaS", Color(0.0f));
    sigmaA = p.getNonNegativeColor("sigmaA", Color(0.0f));
  } else if (ht && hal) {
    Color sigmaT = p.getNonNegativeColor("sigmaT", Color(0.0f));
    Color albedo = getColorInRange(p, "albedo", Color(0.0f), 0, 1);
    sigmaS = sigmaT * albedo;
    sigmaA = sigmaT * (Color(1.0f) - albedo);
  } else {
    throwInput(s.loc,
               "<medium type=\"homogeneous\"> needs sigmaS and sigmaA, or sigmaT and albedo");
  }
  float scale = p.getFloatInRange("scale", 1.0f, 0.0f, 1e30f);
  // Mitsuba 3's promise that the extinction is grey (false): its volpath then samples
  // and weighs distances by one channel, which is right only when it is.
  const Color sigmaT = sigmaS + sigmaA;
  if (!p.getBool("has_spectral_extinction", true) && sigmaT.minValue() != sigmaT.maxValue())
    logWarning(
        fmt::format("{}: has_spectral_extinction is false, but sigma_t ({}, {}, {}) is "
                    "coloured: haze renders the coloured extinction (Mitsuba 3 would not)",
                    p.locOf("has_spectral_extinction").str(), sigmaT.r, sigmaT.g, sigmaT.b));
  // Mitsuba's Medium takes a g of the medium itself as a similarity relation: the
  // scattering coefficient becomes sigmaS (1 - g) (the phase function stays as given).
  sigmaS = sigmaS * (1.0f - p.getFloatInRange("g", 0.0f, -1.0f, 1.0f, true, true));
  if (albedoGrid) {
    auto [lo, hi] = albedoGrid->valueRange();
    if (!(lo >= 0 && hi <= 1))
      throwInput(s.loc,
                 "<medium type=\"homogeneous\">: the albedo volume ({}) has values in [{}, {}]; an "
                 "albedo must be in [0, 1]",
                 albedoGrid->describe(), lo, hi);
    if (sigmaT.minValue() != sigmaT.maxValue())
      throwInput(s.loc,
                 "<medium type=\"homogeneous\">: an albedo volume with a coloured sigma_t is not "
                 "supported (haze's varying albedo goes with a grey extinction)");
    auto m = std::make_shared<HeterogeneousMedium>(std::make_shared<ConstVolume>(sigmaT),
                                                   albedoGrid, scale);
    if (Child* ph = takeOne(s, "phase")) m->setPhase(ph->obj->phase);
    m->id = s.id;
    o.medium = m;
    scene_.media.push_back(m);
    return;
  }
  auto m = std::make_shared<HomogeneousMedium>(sigmaA * scale, sigmaS * scale);
  if (Child* ph = takeOne(s, "phase")) m->setPhase(ph->obj->phase);
  m->id = s.id;
  o.medium = m;
  scene_.media.push_back(m);
}

void Builder::addToScene(const std::shared_ptr<Object>& o) {
  const std::string& e = o->element;
  if (e == "shape" && o->type == "shapegroup") {
    // Declared for instances; its shapes are not in the scene themselves.
  } else if (e == "shape" && o->type == "instance") {
    for (Shape& sh : o->groupShapes) scene_.shapes.push_back(std::move(sh));
    o->groupShapes.clear();
  } else if (e == "shape") {
    size_t index = scene_.shapes.size();
    scene_.shapes.push_back(std::move(*o->shape));
    o->shape.reset();
    if (o->shapeSensor) addToScene(o->shapeSensor);  // its irradiance meter
    if (o->shapeEmitter) {
      // Light sampling divides by the area: an emitter of zero area would give NaNs.
      scene_.shapes[index].finalize();  // computes the area (Scene::finalize does it again)
      const float area = scene_.shapes[index].area();
      if (!(area > 0) || !std::isfinite(area))
        throwInput(o->shapeEmitter->loc,
                   "<emitter type=\"area\"> on a shape of surface area {} (every triangle "
                   "degenerate?): an area light needs a positive, finite area",
                   area);
      slots_.push_back({nullptr, index, o->shapeEmitter->radiance, o->shapeEmitter->id});
    }
  } else if (e == "emitter") {
    if (o->areaEmitter) throwInput(o->loc, "area emitters must be nested in a shape");
    if (o->type == "constant" || o->type == "envmap") {
      if (scene_.environment)
        throwInput(o->loc, "only one environment emitter is allowed (the first is at {})",
                   environmentLoc_.str());
      scene_.environment = o->light.get();
      environmentLoc_ = o->loc;
    }
    slots_.push_back({o->light, 0, Color(), o->id});
  } else if (e == "sensor") {
    if (scene_.camera)
      throwInput(o->loc, "more than one <sensor> (the first is at {}); haze renders one",
                 sensorLoc_.str());
    if (o->camera->kind() == Camera::Kind::IrradianceMeter && !o->camera->meterShape())
      throwInput(o->loc, "an irradiancemeter must be nested in the <shape> it measures");
    sensorLoc_ = o->loc;
    scene_.camera = o->camera;
    scene_.film = o->film;
    scene_.sampleCount = o->sampleCount;
  } else if (e == "integrator") {
    if (!integratorLoc_.file.empty())
      throwInput(o->loc, "more than one <integrator> (the first is at {})", integratorLoc_.str());
    integratorLoc_ = o->loc;
    scene_.integrator = o->integrator;
  } else if (e == "film" || e == "sampler") {
    throwInput(o->loc, "<{}> belongs inside a <sensor>", e);
  } else if (e == "rfilter") {
    throwInput(o->loc, "<rfilter> belongs inside a <film>");
  }
  // bsdf, medium, phase: declared for later <ref>s; already owned by the scene.
}

void Builder::finish() {
  for (auto& slot : slots_) {
    if (slot.light) {
      scene_.lights.push_back(slot.light);
      continue;
    }
    Shape& shape = scene_.shapes[slot.shapeIndex];
    auto l = std::make_shared<AreaLight>(&shape, slot.radiance);
    l->id = slot.id;
    l->medium = shape.exterior;
    shape.areaLight = l.get();
    scene_.lights.push_back(l);
  }
  slots_.clear();
}

const BSDF* Builder::defaultBsdf(float reflectance) {
  auto& slot = reflectance > 0 ? defaultGrey_ : defaultBlack_;
  if (!slot) {
    slot = std::make_shared<DiffuseBSDF>(Color(reflectance));
    scene_.bsdfs.push_back(slot);
  }
  return slot.get();
}

}  // namespace haze::loader
