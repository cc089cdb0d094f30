// Named indices of refraction, as Mitsuba 0.6 accepts them for intIOR, extIOR and
// extEta (its table of the same names and values, after Bolz's Wikipedia list).
#pragma once
#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace haze {

struct NamedIOR {
  const char* name;
  float value;
};

inline const std::vector<NamedIOR>& namedIORs() {
  static const std::vector<NamedIOR> table = {
      {"vacuum", 1.0f},      {"helium", 1.00004f},         {"hydrogen", 1.00013f},
      {"air", 1.00028f},     {"carbon dioxide", 1.00045f}, {"water", 1.3330f},
      {"acetone", 1.36f},    {"ethanol", 1.361f},          {"carbon tetrachloride", 1.461f},
      {"glycerol", 1.4729f}, {"benzene", 1.501f},          {"silicone oil", 1.52045f},
      {"bromine", 1.661f},   {"water ice", 1.31f},         {"fused quartz", 1.458f},
      {"pyrex", 1.470f},     {"acrylic glass", 1.49f},     {"polypropylene", 1.49f},
      {"bk7", 1.5046f},      {"sodium chloride", 1.544f},  {"amber", 1.55f},
      {"pet", 1.575f},       {"diamond", 2.419f},
  };
  return table;
}

// The IOR of a material name (case-insensitive), or none.
inline std::optional<float> lookupNamedIOR(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  for (const auto& e : namedIORs())
    if (name == e.name) return e.value;
  return std::nullopt;
}

inline std::vector<std::string> namedIORList() {
  std::vector<std::string> names;
  for (const auto& e : namedIORs()) names.emplace_back(e.name);
  return names;
}

}  // namespace haze
