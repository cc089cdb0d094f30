// A typed settings struct described by one table: each row names a member, its range
// and its meaning; the default is the struct's own initial value. Parsing from a
// plugin's Properties, the echo `haze info` prints and the plugin table's rows (hence
// docs/scene-format.md) all come from the same rows, so they cannot drift apart.
#pragma once
#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "scene/plugin_table.h"
#include "scene/properties.h"

namespace haze {

template <class S>
struct SettingRow {
  using Member = std::variant<uint64_t S::*, int S::*, float S::*, bool S::*, std::string S::*>;
  const char* name;
  Member member;
  const char* meaning;
  double lo = 0, hi = 0;             // numbers: the allowed range
  bool openLo = false;               // (lo, hi] instead of [lo, hi]
  std::vector<std::string> choices;  // strings: the allowed values
  const char* zero = nullptr;        // what a value of 0 means, shown after it
};

// The rows by kind (every field given, so tables read as one line per setting).
template <class S, class T>
SettingRow<S> numberRow(const char* name, T S::*member, const char* meaning, double lo, double hi,
                        bool openLo = false, const char* zero = nullptr) {
  return {name, member, meaning, lo, hi, openLo, {}, zero};
}
template <class S>
SettingRow<S> flagRow(const char* name, bool S::*member, const char* meaning) {
  return {name, member, meaning, 0, 0, false, {}, nullptr};
}
template <class S>
SettingRow<S> choiceRow(const char* name, std::string S::*member, const char* meaning,
                        std::vector<std::string> choices) {
  return {name, member, meaning, 0, 0, false, std::move(choices), nullptr};
}

namespace settings_detail {
template <class S, class T>
std::string show(const SettingRow<S>& row, const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else {
    std::string s = fmt::format("{}", v);
    if (row.zero && v == T(0)) s += fmt::format(" ({})", row.zero);
    return s;
  }
}
}  // namespace settings_detail

// Reads every row's setting from props, checking ranges and choices (Properties reports
// a bad value with its file and line); names no row reads are left to checkAllUsed.
template <class S>
S parseSettings(const std::vector<SettingRow<S>>& rows, const Properties& props) {
  S s;
  for (const SettingRow<S>& row : rows) {
    std::visit(
        [&](auto m) {
          using T = std::decay_t<decltype(s.*m)>;
          if constexpr (std::is_same_v<T, bool>)
            s.*m = props.getBool(row.name, s.*m);
          else if constexpr (std::is_same_v<T, std::string>)
            s.*m = props.getEnum(row.name, s.*m, row.choices);
          else if constexpr (std::is_same_v<T, float>)
            s.*m = props.getFloatInRange(row.name, s.*m, float(row.lo), float(row.hi), row.openLo);
          else
            s.*m = T(props.getIntInRange(row.name, int(s.*m), int(row.lo), int(row.hi)));
        },
        row.member);
  }
  return s;
}

// Every setting with the value in force, in the table's order.
template <class S>
std::vector<std::pair<std::string, std::string>> echoSettings(
    const std::vector<SettingRow<S>>& rows, const S& s) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const SettingRow<S>& row : rows)
    std::visit([&](auto m) { out.emplace_back(row.name, settings_detail::show(row, s.*m)); },
               row.member);
  return out;
}

// The plugin table's rows: kind, default and meaning with the allowed range.
template <class S>
std::vector<ParamInfo> settingsParamInfos(const std::vector<SettingRow<S>>& rows) {
  std::vector<ParamInfo> out;
  const S defaults{};
  for (const SettingRow<S>& row : rows)
    std::visit(
        [&](auto m) {
          using T = std::decay_t<decltype(defaults.*m)>;
          ParamInfo p;
          p.name = row.name;
          p.def = settings_detail::show(row, defaults.*m);
          p.meaning = row.meaning;
          if constexpr (std::is_same_v<T, bool>) {
            p.kind = "boolean";
          } else if constexpr (std::is_same_v<T, std::string>) {
            p.kind = "string";
            std::string list;
            for (const std::string& c : row.choices) list += (list.empty() ? "" : ", ") + c;
            p.meaning += "; one of " + list;
          } else {
            p.kind = std::is_same_v<T, float> ? "float" : "integer";
            p.meaning += fmt::format("; in {}{}, {}]", row.openLo ? "(" : "[", row.lo, row.hi);
          }
          out.push_back(std::move(p));
        },
        row.member);
  return out;
}

}  // namespace haze
