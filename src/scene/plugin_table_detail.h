// The plugin table's parts (plugin_table.cpp, plugin_table_bsdfs.cpp,
// plugin_table_sensors.cpp): the helpers that write a parameter's row, and the functions
// that add each kind's entries.
#pragma once
#include <initializer_list>
#include <string>
#include <vector>

#include "scene/plugin_table.h"

namespace haze::plugin_table {

ParamInfo used(const char* name, const char* kind, const char* def, const char* meaning);
ParamInfo ignored(const char* name, const char* kind, const char* why);
ParamInfo refused(const char* name, const char* kind, const char* why);
ParamInfo child(const char* name, const char* kind, const char* meaning);
// A Mitsuba 3 parameter with no 0.6 counterpart, accepted with a warning.
ParamInfo m3ignored(const char* name, const char* kind, const char* why);
// A Mitsuba 3 parameter without a 0.6 counterpart that haze reads.
ParamInfo m3used(const char* name, const char* kind, const char* def, const char* meaning);
ParamInfo renamed(ParamInfo p, std::string mitsuba3);
std::vector<ParamInfo> join(std::vector<ParamInfo> a, const std::vector<ParamInfo>& b);

extern const char* const kMotion;

// Adds entries to the table, in the order `haze plugins` prints them.
struct TableBuilder {
  std::vector<PluginInfo>& t;
  void add(const char* element, const char* type, std::vector<ParamInfo> params,
           PluginStatus status = PluginStatus::Supported, const char* note = "") {
    t.push_back({element, type, status, note, std::move(params)});
  }
  void unsupported(const char* element, std::initializer_list<const char*> types,
                   const char* note) {
    for (const char* type : types) add(element, type, {}, PluginStatus::Unsupported, note);
  }
};

void addBsdfs(TableBuilder& b);                  // plugin_table_bsdfs.cpp
void addSensorsAndIntegrators(TableBuilder& b);  // plugin_table_sensors.cpp

}  // namespace haze::plugin_table
