// The plugins haze knows, by Mitsuba element and type, each with the table of its
// parameters: Mitsuba 0.6's names (and Mitsuba 3's, derived from them), the kind of
// value, the default, what haze does with it. The loader checks scenes against it, the
// `haze plugins` command prints it, and docs/scene-format.md carries that print-out.
#pragma once
#include <string>
#include <vector>

namespace haze {

enum class ParamUse {
  Used,     // haze reads it
  Ignored,  // accepted with a warning: `meaning` says why haze does not need it
  Refused,  // an error: it changes the image in a way haze cannot render (`meaning` says)
  Child,    // a nested plugin or <ref> of that name (a volume, a medium), not a value
};

struct ParamInfo {
  std::string name;     // Mitsuba 0.6's name (or, with mitsuba3Only, Mitsuba 3's)
  std::string kind;     // float, integer, boolean, string, spectrum, point, vector, transform, ...
  std::string def;      // the default as text; "" when required or none
  std::string meaning;  // what it does in haze, or why haze ignores or refuses it
  ParamUse use = ParamUse::Used;
  std::string mitsuba3;       // Mitsuba 3's name when not the snake_case of `name` ("-": none)
  bool mitsuba3Only = false;  // a Mitsuba 3 parameter without a 0.6 counterpart
};

enum class PluginStatus {
  Supported,
  Substituted,  // rendered by another plugin of haze (`note` says which)
  Unsupported,  // a Mitsuba plugin haze refuses with an error
};

struct PluginInfo {
  std::string element, type;
  PluginStatus status = PluginStatus::Supported;
  std::string note;
  std::vector<ParamInfo> params;
  const ParamInfo* find(const std::string& name) const;
};

const std::vector<PluginInfo>& pluginTable();
// The entry for element/type, or null.
const PluginInfo* findPlugin(const std::string& element, const std::string& type);
// Mitsuba 3's spelling of a 0.6 name, by its own upgrade rule: an underscore before
// each run of capitals, lowercased (toWorld -> to_world, intIOR -> int_ior).
std::string mitsuba3Name(const std::string& name);
// The Mitsuba 3 name of a parameter (its override, or mitsuba3Name of its name).
std::string mitsuba3NameOf(const ParamInfo& p);

}  // namespace haze
