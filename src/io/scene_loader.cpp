// The walk over a scene file: <scene>, <include>, <default>, ids and <ref>s, and
// plugin elements handed to the Builder (plugins.h) in document order, as Mitsuba
// instantiates them (so an id must be defined before it is referenced).
#include "io/scene_loader.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/log.h"
#include "io/plugins.h"
#include "io/xml_parse.h"
#include "scene/plugin_table.h"

namespace haze {

namespace {

using loader::Child;
using loader::Object;
using loader::PluginSpec;
using xml::joinNames;
using xml::Node;
using xml::suggestion;

class Loader {
 public:
  Loader(Scene& scene, const std::map<std::string, std::string>& defines,
         const LoadOptions& options)
      : attrs_(defines), builder_(scene), options_(options) {}

  void loadRoot(const std::string& path) { loadFile(path, SourceLoc{}); }
  void finish() { builder_.finish(); }

 private:
  struct IdEntry {
    std::shared_ptr<Object> obj;
    SourceLoc loc;
  };

  void loadFile(const std::string& path, const SourceLoc& from);
  void sceneChildren(const Node& root);
  void include(const Node& n);
  std::shared_ptr<Object> plugin(const Node& n);
  Child ref(const Node& n);
  [[noreturn]] void unknownElement(const Node& n, const std::string& where,
                                   const std::vector<std::string>& allowed);

  xml::Attributes attrs_;
  loader::Builder builder_;
  std::vector<std::unique_ptr<xml::File>> files_;
  std::vector<std::pair<std::string, std::string>> includeStack_;  // (canonical, shown)
  std::map<std::string, IdEntry> ids_;
  LoadOptions options_;
  bool mitsuba3_ = false;  // the file being read is a Mitsuba 2/3 scene
};

// A Mitsuba 2/3 plugin's parameter and child names to 0.6's: each name that is the
// Mitsuba 3 spelling of a parameter in the plugin's table becomes that parameter.
void toMitsuba06Names(PluginSpec& spec) {
  spec.mitsuba3 = true;
  const PluginInfo* info = findPlugin(spec.element, spec.type);
  if (!info) return;
  auto map = [&](const std::string& name) -> std::string {
    for (const ParamInfo& p : info->params)
      if (!p.mitsuba3Only && mitsuba3NameOf(p) == name) return p.name;
    return name;
  };
  for (const auto& [name, value] : spec.params.props.entries()) {
    std::string old = map(name);
    if (old == name || !spec.params.props.rename(name, old)) continue;
    auto k = spec.params.kinds.find(name);
    if (k != spec.params.kinds.end()) {
      spec.params.kinds[old] = k->second;
      spec.params.kinds.erase(name);
    }
  }
  for (Child& c : spec.children)
    if (!c.name.empty()) c.name = map(c.name);
}

std::string canonical(const std::string& path) {
  std::error_code ec;
  auto p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

void Loader::loadFile(const std::string& path, const SourceLoc& from) {
  files_.push_back(xml::parseFile(path, from));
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
  if (auto v = attrs_.get(r, "version")) {
    int major = std::atoi(v->c_str());
    if (major >= 4)
      throwInput(r.loc(), "scene version {}: haze reads Mitsuba 0.3-0.6, 2 and 3 scenes", *v);
    mitsuba3 = major >= 2;
  }
  includeStack_.emplace_back(canonical(path), path);
  const bool outer = mitsuba3_;
  mitsuba3_ = mitsuba3;
  sceneChildren(r);
  mitsuba3_ = outer;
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
    std::string e = n.name();
    if (e == "include") {
      include(n);
    } else if (e == "default") {
      attrs_.check(n, {"name", "value"});
      std::string name = attrs_.require(n, "name");
      if (name.empty()) throwInput(n.loc(), "<default> has an empty name");
      attrs_.addDefault(name, attrs_.require(n, "value"));
    } else if (e == "ref") {
      throwInput(n.loc(), "<ref> belongs inside a plugin (a shape, sensor, ...), not in <scene>");
    } else if (xml::isPropertyElement(e)) {
      throwInput(n.loc(), "<{}> at scene level: parameters belong inside a plugin", e);
    } else if (std::find(sceneElements.begin(), sceneElements.end(), e) != sceneElements.end()) {
      builder_.addToScene(plugin(n));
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
  std::string e = n.name();
  if (e == "texture")
    throwInput(n.loc(), "textures are not supported yet; use rgb/spectrum values");
  attrs_.check(n, {"type", "id", "name"});
  PluginSpec spec;
  spec.element = e;
  spec.loc = n.loc();
  spec.type = attrs_.require(n, "type");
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
    std::string ce = cn.name();
    if (xml::isPropertyElement(ce)) {
      xml::readProperty(attrs_, cn, spec.params);
    } else if (ce == "ref") {
      spec.children.push_back(ref(cn));
    } else if (std::find(plugins.begin(), plugins.end(), ce) != plugins.end()) {
      if (e == "integrator" && ce == "integrator")
        throwInput(cn.loc(), "nested integrators are not supported");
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
  std::shared_ptr<Object> obj = builder_.build(spec);
  if (!spec.id.empty()) ids_[spec.id] = {obj, spec.loc};
  return obj;
}

}  // namespace

std::unique_ptr<Scene> loadScene(const std::string& path,
                                 const std::map<std::string, std::string>& defines,
                                 const LoadOptions& options) {
  auto scene = std::make_unique<Scene>();
  scene->sourceFile = path;
  {
    Loader loader(*scene, defines, options);
    loader.loadRoot(path);
    loader.finish();
  }
  scene->finalize();
  if (!scene->camera) {
    logWarning(
        fmt::format("{}: no <sensor>; using a 45 degree perspective camera that sees the "
                    "whole scene",
                    path));
    scene->camera = loader::Builder::defaultCamera(scene->bounds, scene->film);
  }
  return scene;
}

}  // namespace haze
