#include "scene/properties.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/log.h"

namespace haze {

std::string kindName(Properties::Kind k) {
  switch (k) {
    case Properties::Kind::Boolean:
      return "boolean";
    case Properties::Kind::Integer:
      return "integer";
    case Properties::Kind::Float:
      return "float";
    case Properties::Kind::String:
      return "string";
    case Properties::Kind::Color:
      return "rgb/spectrum";
    case Properties::Kind::Point:
      return "point";
    case Properties::Kind::Vector:
      return "vector";
    case Properties::Kind::Transform:
      return "transform";
  }
  return "?";
}

std::string nearestName(const std::string& name, const std::vector<std::string>& candidates) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  std::string a = lower(name);
  std::string best;
  size_t bestD = std::string::npos;
  for (const auto& c : candidates) {
    std::string b = lower(c);
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      std::swap(prev, cur);
    }
    size_t d = prev[b.size()];
    if (d < bestD) {
      bestD = d;
      best = c;
    }
  }
  if (best.empty() || bestD > std::max<size_t>(2, a.size() / 3)) return {};
  return best;
}

std::string Properties::pluginName() const { return fmt::format("<{} type=\"{}\">", kind_, type_); }

void Properties::set(const std::string& name, Kind kind, Value v, const SourceLoc& loc) {
  if (values_.count(name))
    throwInput(loc, "parameter '{}' of {} is given twice (first at line {})", spelled(name),
               pluginName(), values_[name].loc.line);
  values_[name] = Entry{kind, std::move(v), loc};
  order_.push_back(name);
}

void Properties::replace(const std::string& name, Kind kind, Value v, const SourceLoc& loc) {
  if (!values_.count(name)) order_.push_back(name);
  values_[name] = Entry{kind, std::move(v), loc};
}

bool Properties::has(const std::string& name) const {
  queried_.insert(name);
  return values_.count(name) > 0;
}

SourceLoc Properties::locOf(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? loc_ : it->second.loc;
}

std::string Properties::spelled(const std::string& name) const {
  if (!mitsuba3_) return name;
  const ParamInfo* info = plugin_ ? plugin_->find(name) : nullptr;
  return info ? mitsuba3NameOf(*info) : mitsuba3Name(name);
}

void Properties::fail(const std::string& name, const std::string& what) const {
  throw InputError(locOf(name),
                   fmt::format("{}: parameter '{}' {}", pluginName(), spelled(name), what));
}

const Properties::Entry* Properties::find(const std::string& name, Kind want) const {
  queried_.insert(name);
  auto it = values_.find(name);
  if (it == values_.end()) return nullptr;
  const Entry& e = it->second;
  bool ok = e.kind == want || (want == Kind::Float && e.kind == Kind::Integer) ||
            (want == Kind::Color && (e.kind == Kind::Float || e.kind == Kind::Integer)) ||
            (want == Kind::Point && e.kind == Kind::Vector) ||
            (want == Kind::Vector && e.kind == Kind::Point);
  auto article = [](const std::string& k) { return std::strchr("aeiou", k[0]) ? "an" : "a"; };
  if (!ok)
    fail(name, fmt::format("must be {} {} (found {} {})", article(kindName(want)), kindName(want),
                           article(kindName(e.kind)), kindName(e.kind)));
  return &e;
}

namespace {
double asDouble(const Properties::Value& v) {
  if (auto* i = std::get_if<long long>(&v)) return double(*i);
  return std::get<double>(v);
}
}  // namespace

bool Properties::getBool(const std::string& name, bool def) const {
  const Entry* e = find(name, Kind::Boolean);
  return e ? std::get<bool>(e->value) : def;
}
int Properties::getInt(const std::string& name, int def) const {
  const Entry* e = find(name, Kind::Integer);
  if (!e) return def;
  long long v = std::get<long long>(e->value);
  if (v < -2147483647LL || v > 2147483647LL) fail(name, "is out of the integer range");
  return int(v);
}
int Properties::getInt(const std::string& name) const {
  if (!has(name)) fail(name, "is required");
  return getInt(name, 0);
}
float Properties::getFloat(const std::string& name, float def) const {
  const Entry* e = find(name, Kind::Float);
  if (!e) return def;
  double v = asDouble(e->value);
  if (!std::isfinite(v)) fail(name, "must be a finite number");
  return float(v);
}
float Properties::getFloat(const std::string& name) const {
  if (!has(name)) fail(name, "is required");
  return getFloat(name, 0.0f);
}
std::string Properties::getString(const std::string& name, const std::string& def) const {
  const Entry* e = find(name, Kind::String);
  return e ? std::get<std::string>(e->value) : def;
}
std::string Properties::getString(const std::string& name) const {
  if (!has(name)) fail(name, "is required");
  return getString(name, "");
}
Color Properties::getColor(const std::string& name, const Color& def) const {
  const Entry* e = find(name, Kind::Color);
  if (!e) return def;
  Color c = e->kind == Kind::Color ? std::get<Color>(e->value) : Color(float(asDouble(e->value)));
  if (!c.isFinite()) fail(name, "must be finite");
  return c;
}
Color Properties::getColor(const std::string& name) const {
  if (!has(name)) fail(name, "is required");
  return getColor(name, Color(0.0f));
}
Vec3 Properties::getPoint(const std::string& name, const Vec3& def) const {
  const Entry* e = find(name, Kind::Point);
  if (!e) return def;
  Vec3 v = std::get<Vec3>(e->value);
  if (!isFinite(v)) fail(name, "must be finite");
  return v;
}
Vec3 Properties::getVector(const std::string& name, const Vec3& def) const {
  const Entry* e = find(name, Kind::Vector);
  if (!e) return def;
  Vec3 v = std::get<Vec3>(e->value);
  if (!isFinite(v)) fail(name, "must be finite");
  return v;
}
Transform Properties::getTransform(const std::string& name, const Transform& def) const {
  const Entry* e = find(name, Kind::Transform);
  return e ? std::get<Transform>(e->value) : def;
}

float Properties::getFloatInRange(const std::string& name, float def, float lo, float hi,
                                  bool openLo, bool openHi) const {
  float v = getFloat(name, def);
  bool bad = (openLo ? v <= lo : v < lo) || (openHi ? v >= hi : v > hi);
  if (bad) {
    std::string range = fmt::format("{}{}, {}{}", openLo ? "(" : "[", lo, hi, openHi ? ")" : "]");
    if (hi >= 1e30f) range = fmt::format("{} {}", openLo ? ">" : ">=", lo);
    fail(name, fmt::format("is {}, allowed: {}", v, range));
  }
  return v;
}
int Properties::getIntInRange(const std::string& name, int def, int lo, int hi) const {
  int v = getInt(name, def);
  if (v < lo || v > hi) fail(name, fmt::format("is {}, allowed: [{}, {}]", v, lo, hi));
  return v;
}
Color Properties::getNonNegativeColor(const std::string& name, const Color& def) const {
  Color c = getColor(name, def);
  if (c.minValue() < 0)
    fail(name, fmt::format("is ({}, {}, {}): must not be negative", c.r, c.g, c.b));
  return c;
}
std::string Properties::getEnum(const std::string& name, const std::string& def,
                                const std::vector<std::string>& allowed) const {
  std::string v = getString(name, def);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list = fmt::format("{}", fmt::join(allowed, ", "));
    std::string near = nearestName(v, allowed);
    fail(name, fmt::format("is \"{}\", allowed: {}{}", v, list,
                           near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
  }
  return v;
}

bool Properties::rename(const std::string& from, const std::string& to) {
  auto it = values_.find(from);
  if (it == values_.end() || values_.count(to)) return false;
  values_[to] = it->second;
  values_.erase(it);
  std::replace(order_.begin(), order_.end(), from, to);
  return true;
}

void Properties::alias(const std::string& from, const std::string& to) {
  queried_.insert(from);
  auto it = values_.find(from);
  if (it == values_.end() || values_.count(to)) return;
  values_[to] = it->second;
  order_.push_back(to);
}

void Properties::checkAllUsed(bool atLoad) const {
  if (atLoad && !plugin_ && !strict_) {
    // A plugin haze has no table for (a fork's integrator, rendered by a substitute):
    // its parameters in one line, not one each.
    std::vector<std::string> names;
    for (const auto& n : order_)
      if (!queried_.count(n)) names.push_back(n);
    for (auto& n : names) {
      queried_.insert(n);
      n = spelled(n);
    }
    if (!names.empty())
      logWarning(fmt::format("{}: {}: {} parameters haze does not know are ignored: {}", loc_.str(),
                             pluginName(), names.size(), fmt::join(names, ", ")));
    return;
  }
  for (const auto& n : order_) {
    if (queried_.count(n)) continue;
    const SourceLoc loc = locOf(n);
    const ParamInfo* info = plugin_ ? plugin_->find(n) : nullptr;
    if (info && info->use == ParamUse::Used) continue;  // read only in other settings
    if (info && info->use == ParamUse::Refused) fail(n, "is not supported: " + info->meaning);
    std::string msg;
    if (info) {
      msg = fmt::format("{}: parameter '{}' is ignored ({})", pluginName(), spelled(n),
                        info->meaning);
    } else {
      std::vector<std::string> allowed(queried_.begin(), queried_.end());
      if (plugin_)
        for (const auto& p : plugin_->params)
          if (p.use != ParamUse::Child && !queried_.count(p.name)) allowed.push_back(p.name);
      for (std::string& a : allowed) a = spelled(a);
      std::string near = nearestName(spelled(n), allowed);
      msg = fmt::format("{}: unknown parameter '{}'{}", pluginName(), spelled(n),
                        near.empty() ? "" : " (did you mean '" + near + "'?)");
    }
    if (atLoad) queried_.insert(n);  // reported now, not again by the integrator
    if (strict_ || loc.overriding)
      throw InputError(loc, msg + (info ? " (an error with --strict)" : ""));
    logWarning(fmt::format("{}: {}{}", loc.str(), msg, info ? "" : "; haze ignores it"));
  }
}

std::vector<std::pair<std::string, std::string>> Properties::entries() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& n : order_) {
    const Value& v = values_.at(n).value;
    std::string s = std::visit(
        [](const auto& x) -> std::string {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
          if constexpr (std::is_same_v<T, long long>) return fmt::format("{}", x);
          if constexpr (std::is_same_v<T, double>) return fmt::format("{}", x);
          if constexpr (std::is_same_v<T, std::string>) return x;
          if constexpr (std::is_same_v<T, Color>) return fmt::format("{}, {}, {}", x.r, x.g, x.b);
          if constexpr (std::is_same_v<T, Vec3>) return fmt::format("{}, {}, {}", x.x, x.y, x.z);
          if constexpr (std::is_same_v<T, Transform>) return "(transform)";
          return "";
        },
        v);
    out.emplace_back(n, s);
  }
  return out;
}

}  // namespace haze
