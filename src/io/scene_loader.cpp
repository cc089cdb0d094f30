// The walk over a scene file: <scene>, <include>, <default>, ids and <ref>s, and
// plugin elements handed to the Builder (plugins.h) in document order, as Mitsuba
// instantiates them (so an id must be defined before it is referenced).
#include "io/scene_loader.h"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "core/log.h"
#include "io/medium_checks.h"
#include "io/mitsuba_versions.h"
#include "io/plugins.h"
#include "io/xml_parse.h"
#include "scene/plugin_table.h"

namespace haze {

namespace {

using loader::Child;
using loader::Object;
using loader::PluginSpec;
using loader::toMitsuba06Names;
using loader::upgradedType;
using loader::upgradeOldNames;
using xml::joinNames;
using xml::Node;
using xml::suggestion;

class Loader {
 public:
  Loader(Scene& scene, const std::map<std::string, std::string>& defines,
         const LoadOptions& options)
      : attrs_(defines), builder_(scene), options_(options), scene_(scene) {
    if (options.filmWidth > 0) builder_.overrideFilmSize(options.filmWidth, options.filmHeight);
  }

  // text: the root file's contents, given instead of read from path.
  void loadRoot(const std::string& path, const std::string* text = nullptr) {
    // Files named in included files are also looked up beside the main scene file, as
    // Mitsuba's file resolver does.
    searchPaths_.add(std::filesystem::path(path).parent_path().string());
    loadFile(path, SourceLoc{}, text);
  }
  void finish() { builder_.finish(); }

 private:
  struct IdEntry {
    std::shared_ptr<Object> obj;
    SourceLoc loc;
  };

  void loadFile(const std::string& path, const SourceLoc& from, const std::string* text = nullptr);
  void sceneChildren(const Node& root);
  void include(const Node& n);
  std::shared_ptr<Object> plugin(const Node& n);
  Child ref(const Node& n);
  // Mitsuba 3 resolves references after reading the whole file: a <ref> to an id defined
  // later at the top level of a file read so far builds that element now.
  bool buildForward(const std::string& id);
  // A top-level plugin joins the scene (a Mitsuba 3 area emitter with an id is only a
  // declaration, for the shapes that reference it).
  void addToScene(const std::shared_ptr<Object>& obj) {
    if (mitsuba3_ && obj->areaEmitter && !obj->id.empty()) return;
    builder_.addToScene(obj);
  }
  [[noreturn]] void unknownElement(const Node& n, const std::string& where,
                                   const std::vector<std::string>& allowed);

  xml::Attributes attrs_;
  loader::Builder builder_;
  std::vector<std::unique_ptr<xml::File>> files_;
  std::vector<std::pair<std::string, std::string>> includeStack_;  // (canonical, shown)
  std::map<std::string, IdEntry> ids_;
  LoadOptions options_;
  bool mitsuba3_ = false;  // the file being read is a Mitsuba 2/3 scene
  int minor_ = 6;          // the 0.x file's minor version (Mitsuba's upgrade rules below 6)
  // Elements Mitsuba 0.4 renamed (camera, luminaire), in older files.
  std::string elementName(const Node& n) const {
    static const std::map<std::string, std::string> renamed = {{"camera", "sensor"},
                                                               {"luminaire", "emitter"}};
    std::string e = n.name();
    auto it = renamed.find(e);
    return !mitsuba3_ && minor_ < 4 && it != renamed.end() ? it->second : e;
  }
  std::set<const void*> built_;  // top-level nodes built early (forward references)
  xml::SearchPaths searchPaths_;
  Scene& scene_;
};

bool Loader::buildForward(const std::string& id) {
  for (const auto& f : files_) {
    pugi::xml_node root = f->doc.document_element();
    for (pugi::xml_node c : root.children()) {
      if (c.type() != pugi::node_element || built_.count(c.internal_object())) continue;
      if (std::string(c.attribute("id").value()) != id) continue;
      Node n{f.get(), c};
      const auto& plugins = loader::pluginElements();
      if (std::find(plugins.begin(), plugins.end(), n.name()) == plugins.end()) return false;
      built_.insert(c.internal_object());
      addToScene(plugin(n));
      return true;
    }
  }
  return false;
}

std::string canonical(const std::string& path) {
  std::error_code ec;
  auto p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

void Loader::loadFile(const std::string& path, const SourceLoc& from, const std::string* text) {
  files_.push_back(text ? xml::parseText(path, *text) : xml::parseFile(path, from));
  const xml::File& f = *files_.back();
  pugi::xml_node root;
  for (pugi::xml_node c : f.doc.children()) {
    if (c.type() != pugi::node_element) continue;
    if (root) throwInput(Node{&f, c}.loc(), "a scene file has one root element <scene>");
    root = c;
  }
  if (!root) throw InputError(SourceLoc{path, 1}, "no <scene> element");
  Node r{&f, root};
  if (r.name() != "scene")
    throwInput(r.loc(), "the root element is <{}>; expected <scene>", r.name());
  attrs_.check(r, {"version"});
  // Mitsuba 2 and 3 files: their snake_case names are mapped to 0.6's by the plugin
  // table (Mitsuba 3's own upgrade rule, in reverse), with Mitsuba 3's defaults.
  bool mitsuba3 = false;
  int minor = 6;
  if (auto v = attrs_.get(r, "version")) {
    int major = std::atoi(v->c_str());
    if (major >= 4)
      throwInput(r.loc(), "scene version {}: haze reads Mitsuba 0.3-0.6, 2 and 3 scenes", *v);
    mitsuba3 = major >= 2;
    size_t dot = v->find('.');
    minor = major == 0 && dot != std::string::npos ? std::atoi(v->c_str() + dot + 1) : 6;
  }
  // The depth rule is the main file's Mitsuba's.
  if (includeStack_.empty()) scene_.crossingsCount = !mitsuba3;
  includeStack_.emplace_back(canonical(path), path);
  const bool outer = mitsuba3_;
  const int outerMinor = minor_;
  mitsuba3_ = mitsuba3;
  minor_ = minor;
  sceneChildren(r);
  mitsuba3_ = outer;
  minor_ = outerMinor;
  includeStack_.pop_back();
}

void Loader::sceneChildren(const Node& root) {
  static const std::vector<std::string> sceneElements = [] {
    std::vector<std::string> v = loader::pluginElements();
    v.insert(v.end(), {"include", "default"});
    return v;
  }();
  for (pugi::xml_node c : root.node.children()) {
    Node n{root.file, c};
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata)
      throwInput(n.loc(), "unexpected text in <scene>");
    if (c.type() != pugi::node_element) continue;
    std::string e = elementName(n);
    if (e == "include") {
      include(n);
    } else if (e == "default") {
      attrs_.check(n, {"name", "value"});
      std::string name = attrs_.require(n, "name");
      if (name.empty()) throwInput(n.loc(), "<default> has an empty name");
      attrs_.addDefault(name, attrs_.require(n, "value"));
    } else if (e == "alias") {
      // <alias id="a" as="b"/>: b names the object a names.
      attrs_.check(n, {"id", "as"});
      std::string id = attrs_.require(n, "id"), as = attrs_.require(n, "as");
      auto it = ids_.find(id);
      if (it == ids_.end()) throwInput(n.loc(), "<alias>: unknown id '{}'", id);
      if (ids_.count(as)) throwInput(n.loc(), "<alias>: the id '{}' is already used", as);
      ids_[as] = {it->second.obj, n.loc()};
    } else if (e == "null") {
      // <null id="x"/>: references to x add nothing (Mitsuba's way to switch a ref off).
      attrs_.check(n, {"id"});
      std::string id = attrs_.require(n, "id");
      if (ids_.count(id)) throwInput(n.loc(), "duplicate id '{}'", id);
      auto nothing = std::make_shared<Object>();
      nothing->element = "null";
      ids_[id] = {nothing, n.loc()};
    } else if (e == "ref") {
      throwInput(n.loc(), "<ref> belongs inside a plugin (a shape, sensor, ...), not in <scene>");
    } else if (xml::isPropertyElement(e)) {
      // Mitsuba 0.6 allows properties of the scene itself (none changes the image).
      logWarning(
          fmt::format("{}: <{}> at scene level is ignored (parameters belong inside a "
                      "plugin)",
                      n.loc().str(), e));
    } else if (e == "path" && mitsuba3_) {
      // Mitsuba 3: another folder in which to look for files.
      attrs_.check(n, {"value"});
      std::string dir = attrs_.require(n, "value");
      namespace fs = std::filesystem;
      fs::path p(dir);
      if (p.is_relative()) p = fs::path(n.file->path).parent_path() / p;
      searchPaths_.add(p.lexically_normal().string());
    } else if (std::find(sceneElements.begin(), sceneElements.end(), e) != sceneElements.end()) {
      if (built_.count(c.internal_object())) continue;  // built early, for a forward <ref>
      addToScene(plugin(n));
    } else {
      unknownElement(n, "<scene>", sceneElements);
    }
  }
}

void Loader::include(const Node& n) {
  attrs_.check(n, {"filename"});
  std::string name = attrs_.require(n, "filename");
  auto path = xml::resolvePath(name, n.file->path);
  if (!path)
    throwInput(n.loc(),
               "included file '{}' not found (looked next to {} and in the working "
               "directory)",
               name, n.file->path);
  std::string canon = canonical(*path);
  for (const auto& [c, shown] : includeStack_)
    if (c == canon) {
      std::string chain;
      for (const auto& entry : includeStack_) chain += entry.second + " -> ";
      throwInput(n.loc(), "include loop: '{}' includes itself ({}{})", *path, chain, *path);
    }
  loadFile(*path, n.loc());
}

void Loader::unknownElement(const Node& n, const std::string& where,
                            const std::vector<std::string>& allowed) {
  throwInput(n.loc(), "unknown element <{}> in {}{}; allowed: {}", n.name(), where,
             suggestion(n.name(), allowed), joinNames(allowed));
}

Child Loader::ref(const Node& n) {
  attrs_.check(n, {"id", "name"});
  std::string id = attrs_.require(n, "id");
  auto it = ids_.find(id);
  if (it == ids_.end() && mitsuba3_ && buildForward(id)) it = ids_.find(id);
  if (it == ids_.end()) {
    std::vector<std::string> known;
    for (const auto& [k, v] : ids_) known.push_back(k);
    throwInput(n.loc(), "<ref>: unknown id '{}'{} (an id must be defined before it is used)", id,
               suggestion(id, known));
  }
  Child c;
  c.element = it->second.obj->element;
  c.name = attrs_.get(n, "name").value_or("");
  c.loc = n.loc();
  c.obj = it->second.obj;
  c.refId = id;
  for (const auto& ch : n.node.children())
    if (ch.type() == pugi::node_element || ch.type() == pugi::node_pcdata)
      throwInput(n.loc(), "<ref> cannot have contents");
  return c;
}

std::shared_ptr<Object> Loader::plugin(const Node& n) {
  std::string e = elementName(n);
  attrs_.check(n, {"type", "id", "name"});
  PluginSpec spec;
  spec.element = e;
  spec.loc = n.loc();
  spec.type = attrs_.require(n, "type");
  if (!mitsuba3_ && minor_ < 4) spec.type = upgradedType(e, spec.type, minor_);
  loader::checkPluginType(e, spec.type, spec.loc);
  if (auto id = attrs_.get(n, "id")) {
    if (id->empty()) throwInput(spec.loc, "<{}>: the id is empty", e);
    auto it = ids_.find(*id);
    if (it != ids_.end())
      throwInput(spec.loc, "duplicate id '{}' (already used at {})", *id, it->second.loc.str());
    spec.id = *id;
  }
  spec.params.props = Properties(e, spec.type, spec.loc);
  spec.params.props.setPlugin(findPlugin(e, spec.type));
  spec.params.props.setStrict(options_.strict);

  static const std::vector<std::string> allowed = [] {
    std::vector<std::string> v = loader::pluginElements();
    v.insert(v.end(), {"ref", "integer", "float", "boolean", "string", "rgb", "srgb", "spectrum",
                       "point", "vector", "transform"});
    return v;
  }();
  const auto& plugins = loader::pluginElements();
  for (pugi::xml_node c : n.node.children()) {
    Node cn{n.file, c};
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata)
      throwInput(cn.loc(), "unexpected text in <{}>", e);
    if (c.type() != pugi::node_element) continue;
    std::string ce = elementName(cn);
    if (xml::isPropertyElement(ce)) {
      xml::readProperty(attrs_, cn, spec.params);
    } else if (ce == "ref") {
      Child c = ref(cn);
      if (c.element != "null") spec.children.push_back(std::move(c));
    } else if (std::find(plugins.begin(), plugins.end(), ce) != plugins.end()) {
      Child child;
      child.element = ce;
      child.loc = cn.loc();
      child.name = attrs_.get(cn, "name").value_or("");
      child.obj = plugin(cn);
      spec.children.push_back(std::move(child));
    } else if (ce == "include" || ce == "default") {
      throwInput(cn.loc(), "<{}> belongs directly in <scene>", ce);
    } else {
      unknownElement(cn, fmt::format("<{}>", e), allowed);
    }
  }
  if (mitsuba3_) toMitsuba06Names(spec);
  if (!mitsuba3_ && minor_ < 4) upgradeOldNames(spec, n.name(), minor_);
  std::shared_ptr<Object> obj = builder_.build(spec);
  if (!spec.id.empty()) ids_[spec.id] = {obj, spec.loc};
  return obj;
}

}  // namespace

namespace {
std::unique_ptr<Scene> load(const std::string& path, const std::string* text,
                            const std::map<std::string, std::string>& defines,
                            const LoadOptions& options) {
  auto scene = std::make_unique<Scene>();
  scene->sourceFile = path;
  xml::takeFilesRead();  // forget any earlier load's
  {
    Loader loader(*scene, defines, options);
    loader.loadRoot(path, text);
    loader.finish();
  }
  scene->filesRead = xml::takeFilesRead();
  scene->finalize();
  placeAreaLightsInMedia(*scene);
  checkMediumPlacement(*scene);
  if (!scene->camera) {
    logWarning(
        fmt::format("{}: no <sensor>; using a 45 degree perspective camera that sees the "
                    "whole scene",
                    path));
    if (options.filmWidth > 0) {
      scene->film.width = options.filmWidth;
      scene->film.height = options.filmHeight;
    }
    scene->camera = loader::Builder::defaultCamera(scene->bounds, scene->film);
  }
  return scene;
}
}  // namespace

std::unique_ptr<Scene> loadScene(const std::string& path,
                                 const std::map<std::string, std::string>& defines,
                                 const LoadOptions& options) {
  return load(path, nullptr, defines, options);
}

std::unique_ptr<Scene> loadSceneString(const std::string& text, const std::string& baseDir,
                                       const std::map<std::string, std::string>& defines,
                                       const LoadOptions& options) {
  const std::string name =
      (std::filesystem::path(baseDir.empty() ? "." : baseDir) / kStringSceneName)
          .lexically_normal()
          .string();
  return load(name, &text, defines, options);
}

}  // namespace haze
