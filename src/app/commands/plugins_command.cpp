// `haze plugins`: the plugin table (scene/plugin_table.h) for people, and as the
// Markdown that docs/scene-format.md carries (a test holds the two equal).
#include <fmt/format.h>

#include "app/commands/commands.h"
#include "scene/plugin_table.h"

namespace haze {

namespace {

const char* statusName(PluginStatus s) {
  switch (s) {
    case PluginStatus::Supported:
      return "supported";
    case PluginStatus::Substituted:
      return "substituted";
    case PluginStatus::Unsupported:
      return "not supported";
  }
  return "";
}

const char* useName(ParamUse u) {
  switch (u) {
    case ParamUse::Used:
      return "used";
    case ParamUse::Ignored:
      return "ignored (warning)";
    case ParamUse::Refused:
      return "refused (error)";
    case ParamUse::Child:
      return "nested plugin";
  }
  return "";
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

int runPlugins(bool markdown) {
  for (const PluginInfo& p : pluginTable()) {
    std::string head = fmt::format("{} {}: {}{}", p.element, p.type, statusName(p.status),
                                   p.note.empty() ? "" : " (" + p.note + ")");
    if (!markdown) {
      fmt::print("{}\n", head);
      for (const ParamInfo& q : p.params)
        fmt::print("  {:<26} {:<24} {:<17} default {:<12} {}\n", q.name,
                   q.mitsuba3Only ? "(Mitsuba 3 only)" : mitsuba3NameOf(q), useName(q.use),
                   q.def.empty() ? "-" : q.def, q.meaning);
      continue;
    }
    fmt::print("#### `{}` `{}` — {}{}\n\n", p.element, p.type, statusName(p.status),
               p.note.empty() ? "" : fmt::format(": {}", p.note));
    if (p.params.empty()) {
      fmt::print("No parameters.\n\n");
      continue;
    }
    fmt::print("| Mitsuba 0.6 | Mitsuba 3 | kind | default | haze | meaning |\n");
    fmt::print("|---|---|---|---|---|---|\n");
    auto code = [](const std::string& name) {
      return name == "-" ? std::string("—") : fmt::format("`{}`", name);
    };
    for (const ParamInfo& q : p.params)
      fmt::print("| {} | {} | {} | {} | {} | {} |\n", q.mitsuba3Only ? "—" : code(q.name),
                 code(mitsuba3NameOf(q)), q.kind, escape(q.def), useName(q.use), escape(q.meaning));
    fmt::print("\n");
  }
  return 0;
}

}  // namespace haze
