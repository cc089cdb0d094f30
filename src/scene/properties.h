// The parameters of one plugin as read from a scene file, with the place each came
// from. Plugins read their parameters through the typed getters, which validate
// ranges; every name a plugin asks for (present or not) is an allowed name, and
// checkAllUsed() turns the rest into "unknown parameter" errors with a suggestion.
#pragma once
#include <map>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "core/color.h"
#include "core/error.h"
#include "core/transform.h"
#include "scene/plugin_table.h"

namespace haze {

class Properties {
 public:
  using Value = std::variant<bool, long long, double, std::string, Color, Vec3, Transform>;
  enum class Kind { Boolean, Integer, Float, String, Color, Point, Vector, Transform };

  Properties() = default;
  Properties(std::string pluginKind, std::string pluginType, SourceLoc loc)
      : kind_(std::move(pluginKind)), type_(std::move(pluginType)), loc_(std::move(loc)) {}

  const std::string& pluginKind() const { return kind_; }
  const std::string& pluginType() const { return type_; }
  const SourceLoc& loc() const { return loc_; }
  // "<bsdf type="diffuse">" for messages.
  std::string pluginName() const;

  // Throws on a duplicate name.
  void set(const std::string& name, Kind kind, Value v, const SourceLoc& loc);
  // Sets or replaces a value (command-line overrides).
  void replace(const std::string& name, Kind kind, Value v, const SourceLoc& loc);
  bool has(const std::string& name) const;
  // Marks a name as known without reading it (e.g. parameters read conditionally).
  void declare(const std::string& name) const { queried_.insert(name); }
  SourceLoc locOf(const std::string& name) const;

  bool getBool(const std::string& name, bool def) const;
  int getInt(const std::string& name, int def) const;
  int getInt(const std::string& name) const;
  float getFloat(const std::string& name, float def) const;
  float getFloat(const std::string& name) const;
  std::string getString(const std::string& name, const std::string& def) const;
  std::string getString(const std::string& name) const;
  Color getColor(const std::string& name, const Color& def) const;
  Color getColor(const std::string& name) const;
  Vec3 getPoint(const std::string& name, const Vec3& def) const;
  Vec3 getVector(const std::string& name, const Vec3& def) const;
  Transform getTransform(const std::string& name, const Transform& def) const;

  // Validating getters.
  float getFloatInRange(const std::string& name, float def, float lo, float hi, bool openLo = false,
                        bool openHi = false) const;
  int getIntInRange(const std::string& name, int def, int lo, int hi) const;
  Color getNonNegativeColor(const std::string& name, const Color& def) const;
  std::string getEnum(const std::string& name, const std::string& def,
                      const std::vector<std::string>& allowed) const;

  // The plugin's parameter table (plugin_table.h), which checkAllUsed() consults.
  void setPlugin(const PluginInfo* info) { plugin_ = info; }
  // Strict: a parameter haze does not read is an error instead of a warning.
  void setStrict(bool strict) { strict_ = strict; }
  // Names in messages take Mitsuba 3's spelling (pixel_format, not pixelFormat): the
  // spelling of the file the parameters came from.
  void useMitsuba3Spelling() { mitsuba3_ = true; }
  // A parameter's name as the scene file spells it.
  std::string spelled(const std::string& name) const;
  bool strict() const { return strict_; }
  // The parameters nobody asked for: those the table marks ignored get a warning with
  // its reason, refused ones an error; unknown names a warning ("did you mean"). Strict,
  // or given on the command line (-P), every one is an error.
  // atLoad (the integrator's parameters, checked when the scene loads, before an
  // integrator reads them): names the table marks used are left for the integrator, the
  // others reported now and not again.
  void checkAllUsed(bool atLoad = false) const;
  // Renames a parameter (its value and place kept); false if `from` is not there.
  bool rename(const std::string& from, const std::string& to);
  // Gives `to` the value of `from` unless `to` is set.
  void alias(const std::string& from, const std::string& to);

  // Every (name, value as text) pair, for `haze info`.
  std::vector<std::pair<std::string, std::string>> entries() const;

  [[noreturn]] void fail(const std::string& name, const std::string& what) const;

 private:
  struct Entry {
    Kind kind;
    Value value;
    SourceLoc loc;
  };
  const Entry* find(const std::string& name, Kind want) const;
  std::string kind_, type_;
  SourceLoc loc_;
  std::map<std::string, Entry> values_;
  std::vector<std::string> order_;
  mutable std::set<std::string> queried_;
  const PluginInfo* plugin_ = nullptr;
  bool strict_ = false;
  bool mitsuba3_ = false;
};

// The closest name to `name` among `candidates` by edit distance, or "" if none is close.
std::string nearestName(const std::string& name, const std::vector<std::string>& candidates);
std::string kindName(Properties::Kind k);

}  // namespace haze
