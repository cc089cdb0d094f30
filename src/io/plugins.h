// Building haze objects from parsed Mitsuba plugin elements: each <bsdf>, <shape>,
// <medium>, <phase>, <emitter>, <sensor>, <film>, <rfilter>, <sampler> and
// <integrator> becomes an Object, validated against Mitsuba 0.6's parameter names,
// defaults and ranges. Internal to the scene loader.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/xml_parse.h"
#include "scene/scene.h"
#include "scene/texture.h"

namespace haze::loader {

// A built plugin; which members are meaningful depends on `element`.
struct Object {
  std::string element, type, id;
  SourceLoc loc;
  std::shared_ptr<const BSDF> bsdf;  // bsdf (null when nullBsdf)
  bool nullBsdf = false;
  std::shared_ptr<Medium> medium;
  std::shared_ptr<const PhaseFunction> phase;
  std::shared_ptr<const Volume> volume;    // volume
  std::shared_ptr<const Texture> texture;  // texture
  std::shared_ptr<Light> light;            // emitter, except area emitters
  bool areaEmitter = false;                // emitter type="area": waits for its shape
  Color radiance;                          // area emitter
  std::optional<Shape> shape;              // shape, until added to the scene
  std::vector<Shape> groupShapes;          // shapegroup: its shapes; instance: their copies
  std::shared_ptr<Object> shapeEmitter;    // shape: its area emitter, if any
  std::shared_ptr<Object> shapeSensor;     // shape: its irradiance meter, if any
  std::optional<Camera> camera;            // sensor
  Film film;                               // sensor, film
  FilmFilter filter;                       // rfilter
  int sampleCount = 4;                     // sensor, sampler
  Properties integrator;                   // integrator
};

// A nested plugin element or a <ref>, as its parent sees it.
struct Child {
  std::string element;  // of the object (for a ref: of the referenced object)
  std::string name;     // the name attribute, or ""
  SourceLoc loc;
  std::shared_ptr<Object> obj;
  std::string refId;  // set for <ref>
  bool used = false;
};

struct PluginSpec {
  std::string element, type, id;
  SourceLoc loc;
  xml::Params params;
  std::vector<Child> children;
  bool mitsuba3 = false;  // from a Mitsuba 2/3 file (names already mapped to 0.6's)
};

// The plugin elements the loader knows.
const std::vector<std::string>& pluginElements();
// The types haze builds for an element (its registry), or none for an element of any
// type (integrator).
std::optional<std::vector<std::string>> supportedTypes(const std::string& element);
// Throws for an unknown or unsupported type, before the element's contents are read.
void checkPluginType(const std::string& element, const std::string& type, const SourceLoc& loc);

// The children of `s` that are `element`s, marked used.
std::vector<Child*> takeChildren(PluginSpec& s, const std::string& element);
// At most one child of that element (else an error naming both lines), marked used.
Child* takeOne(PluginSpec& s, const std::string& element);
// An index of refraction given as a number (<float>, or a numeric <string>) or as a
// material name from Mitsuba's table.
float getIOR(const xml::Params& p, const std::string& name, const std::string& def);
// Whether a transform scales (a column of its 3x3 part is not of unit length; mirroring
// is no scale). Mitsuba forbids scale in cameras' and beams' toWorld.
bool hasScale(const Transform& t);
// A colour parameter with every channel in [lo, hi].
Color getColorInRange(const Properties& p, const std::string& name, const Color& def, float lo,
                      float hi);

// The sensor nested in a shape (an irradiancemeter), completed with a copy of the shape
// it measures (plugin_sensors.cpp).
std::shared_ptr<Object> sensorOnShape(const Child& sensor, const Shape& shape,
                                      const SourceLoc& shapeLoc);

// The plugin types of a kind and their builders: one table per kind, in the file that
// builds that kind. The table is the list of the types haze supports (checkPluginType
// and the PluginTable test read it); adding a plugin is its builder and one line here.
using BsdfBuildFn = std::shared_ptr<BSDF> (*)(PluginSpec&);  // null: the null BSDF
struct BsdfRegistration {
  const char* type;
  BsdfBuildFn build;
};
const std::vector<BsdfRegistration>& bsdfRegistry();  // plugin_bsdfs.cpp
using TextureBuildFn = std::shared_ptr<const Texture> (*)(PluginSpec&);
struct TextureRegistration {
  const char* type;
  TextureBuildFn build;
};
const std::vector<TextureRegistration>& textureRegistry();  // plugin_textures.cpp

// A parameter that a nested or referenced <texture name="..."> may give instead of a
// value; a texture's values are checked against [lo, hi] as a value's channels are.
SpectrumParam textureParam(PluginSpec& s, const std::string& name, const Color& def, float lo,
                           float hi);

template <class Registration>
const Registration* findRegistration(const std::vector<Registration>& table,
                                     const std::string& type) {
  for (const auto& r : table)
    if (type == r.type) return &r;
  return nullptr;
}

class Builder;
// The other kinds' builders are members of Builder (they add to the scene).
using BuildFn = void (Builder::*)(PluginSpec&, Object&);
struct Registration {
  const char* type;
  BuildFn build;
};

class Builder {
 public:
  explicit Builder(Scene& scene) : scene_(scene) {}
  // A film size that replaces every film's (0: the scene's own).
  void overrideFilmSize(int width, int height) {
    filmWidth_ = width;
    filmHeight_ = height;
  }
  // Builds the object; every parameter and child must have been used.
  std::shared_ptr<Object> build(PluginSpec& spec);
  // A plugin given directly inside <scene>.
  void addToScene(const std::shared_ptr<Object>& obj);
  // Creates the area lights (once scene.shapes is final) and fills scene.lights.
  void finish();
  // No <sensor>: a perspective camera that sees the whole scene, as Mitsuba makes.
  static Camera defaultCamera(const Bounds3& bounds, const Film& film);
  // The types of an element and their builders (null for bsdf and texture, which have
  // registries of their own, and for integrator, which takes any type). One table per
  // element, in the file that builds it.
  static const std::vector<Registration>* registry(const std::string& element);

 private:
  static const std::vector<Registration>& shapeTypes();    // plugin_shapes.cpp
  static const std::vector<Registration>& emitterTypes();  // plugin_emitters.cpp
  static const std::vector<Registration>& mediumTypes();   // plugins.cpp (also volume, phase)
  static const std::vector<Registration>& volumeTypes();
  static const std::vector<Registration>& phaseTypes();
  static const std::vector<Registration>& sensorTypes();  // plugin_sensors.cpp (and the rest)
  static const std::vector<Registration>& filmTypes();
  static const std::vector<Registration>& rfilterTypes();
  static const std::vector<Registration>& samplerTypes();

  void buildBsdf(PluginSpec& s, Object& o);
  void buildTexture(PluginSpec& s, Object& o);
  void buildHomogeneous(PluginSpec& s, Object& o);
  void buildHeterogeneous(PluginSpec& s, Object& o);
  void buildConstVolume(PluginSpec& s, Object& o);
  void buildGridVolume(PluginSpec& s, Object& o);
  void buildVdbVolume(PluginSpec& s, Object& o);
  void buildIsotropic(PluginSpec& s, Object& o);
  void buildHenyeyGreenstein(PluginSpec& s, Object& o);
  // Shapes: each type's geometry, then what every shape takes (finishShape).
  void buildMeshFile(PluginSpec& s, Object& o);
  void buildRectangle(PluginSpec& s, Object& o);
  void buildCube(PluginSpec& s, Object& o);
  void buildDisk(PluginSpec& s, Object& o);
  void buildCylinder(PluginSpec& s, Object& o);
  void buildSphere(PluginSpec& s, Object& o);
  void buildShapeGroup(PluginSpec& s, Object& o);
  void buildInstance(PluginSpec& s, Object& o);
  void finishMesh(PluginSpec& s, Object& o, TriangleMesh mesh);
  void finishShape(PluginSpec& s, Object& o, Shape shape);
  // Emitters: each type's light, then the medium it sits in (finishEmitter).
  void buildPoint(PluginSpec& s, Object& o);
  void buildSpot(PluginSpec& s, Object& o);
  void buildDirectional(PluginSpec& s, Object& o);
  void buildConstant(PluginSpec& s, Object& o);
  void buildEnvmap(PluginSpec& s, Object& o);
  void buildCollimated(PluginSpec& s, Object& o);
  void buildArea(PluginSpec& s, Object& o);
  void finishEmitter(PluginSpec& s, Object& o, std::shared_ptr<Light> light);
  void buildSensor(PluginSpec& s, Object& o);
  void buildFilm(PluginSpec& s, Object& o);
  void buildRFilter(PluginSpec& s, Object& o);
  void buildSubstitutedRFilter(PluginSpec& s, Object& o);
  void buildSampler(PluginSpec& s, Object& o);
  const BSDF* defaultBsdf(float reflectance);

  struct LightSlot {
    std::shared_ptr<Light> light;  // or, for an area light:
    size_t shapeIndex = 0;
    Color radiance;
    std::string id;
  };
  Scene& scene_;
  int filmWidth_ = 0, filmHeight_ = 0;  // overrideFilmSize
  std::vector<LightSlot> slots_;
  std::shared_ptr<const BSDF> defaultGrey_, defaultBlack_;
  SourceLoc sensorLoc_, integratorLoc_, environmentLoc_;
};

}  // namespace haze::loader
