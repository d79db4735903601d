// Key-by-key merging of scenario mappings across included files, without copying nodes.
#include "engine/world/layered_yaml.h"

#include <algorithm>
#include <memory>

namespace flotilla::world {
namespace {

// The scalar `type` of a mapping, or "" when it has none.
std::string type_of(const YamlValue& v) {
  const YAML::Node t = v.node()["type"];
  return t.IsDefined() && t.IsScalar() ? t.Scalar() : std::string();
}

// yaml-cpp keeps both entries of a repeated key and lookups see only the first: report the rest.
void report_duplicate_keys(const YamlValue& map, DiagnosticSink& sink, const std::string& what) {
  if (!map.is_map()) return;
  std::vector<std::pair<std::string, SourceLocation>> seen;
  auto path = std::make_shared<const std::string>(map.path());
  for (auto it = map.node().begin(); it != map.node().end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string key = it->first.Scalar();
    const SourceLocation where = YamlValue(it->first, path).where();
    auto first = std::find_if(seen.begin(), seen.end(),
                              [&](const auto& entry) { return entry.first == key; });
    if (first != seen.end()) {
      sink.error(where, "duplicate key '" + key + "' in " + what,
                 "first given at line " + std::to_string(first->second.line) +
                     "; only one of them would be used");
    } else {
      seen.emplace_back(key, where);
    }
  }
}

}  // namespace

LayeredValue::LayeredValue(YamlValue single) {
  if (single.defined()) layers_.push_back(std::move(single));
}

LayeredValue::LayeredValue(std::vector<YamlValue> layers) : layers_(std::move(layers)) {}

SourceLocation LayeredValue::where() const {
  return defined() ? layers_.front().where() : SourceLocation{};
}

LayeredMap::LayeredMap(const LayeredValue& value, DiagnosticSink& sink, std::string what)
    : sink_(sink), what_(std::move(what)) {
  if (!value.defined()) {
    readers_.emplace_back(YamlValue(), sink_, what_);  // reports "must be a mapping"
  } else {
    for (const YamlValue& layer : value.layers()) readers_.emplace_back(layer, sink_, what_);
  }
  ok_ = readers_.front().ok();
  for (const MapReader& r : readers_) report_duplicate_keys(r.value(), sink_, what_);
}

LayeredValue LayeredMap::get(const std::string& key) {
  std::vector<YamlValue> found;
  for (MapReader& r : readers_) {
    YamlValue v = r.get(key);
    if (v.defined()) found.push_back(std::move(v));
  }
  if (found.empty() || found.front().is_null()) return {};
  std::vector<YamlValue> chain{found.front()};
  if (found.front().is_map()) {
    const std::string type = type_of(found.front());
    for (std::size_t i = 1; i < found.size(); ++i) {
      // A lower non-mapping (or null) is replaced whole; so is a mapping of another `type`.
      if (!found[i].is_map()) break;
      const std::string lower_type = type_of(found[i]);
      if (!type.empty() && !lower_type.empty() && lower_type != type) break;
      chain.push_back(found[i]);
    }
  }
  return LayeredValue(std::move(chain));
}

LayeredValue LayeredMap::required(const std::string& key) {
  LayeredValue v = get(key);
  if (ok_ && !v.defined()) sink_.error(where(), what_ + " is missing the key '" + key + "'");
  return v;
}

std::optional<double> LayeredMap::required_double(const std::string& key) {
  LayeredValue v = required(key);
  if (!v.defined()) return std::nullopt;
  return v.top().as_double(sink_, child(key));
}

std::optional<double> LayeredMap::optional_double(const std::string& key) {
  LayeredValue v = get(key);
  if (!v.defined()) return std::nullopt;
  return v.top().as_double(sink_, child(key));
}

double LayeredMap::optional_double(const std::string& key, double fallback) {
  return optional_double(key).value_or(fallback);
}

std::optional<std::string> LayeredMap::required_string(const std::string& key) {
  LayeredValue v = required(key);
  if (!v.defined()) return std::nullopt;
  return v.top().as_string(sink_, child(key));
}

std::string LayeredMap::optional_string(const std::string& key, const std::string& fallback) {
  LayeredValue v = get(key);
  if (!v.defined()) return fallback;
  return v.top().as_string(sink_, child(key)).value_or(fallback);
}

bool LayeredMap::optional_bool(const std::string& key, bool fallback) {
  LayeredValue v = get(key);
  if (!v.defined()) return fallback;
  return v.top().as_bool(sink_, child(key)).value_or(fallback);
}

std::optional<double> LayeredMap::number(const std::string& key, const Bounds& bounds) {
  LayeredValue v = get(key);
  if (!v.defined()) return std::nullopt;
  return v.top().as_double(sink_, child(key), bounds);
}

std::optional<double> LayeredMap::required_number(const std::string& key, const Bounds& bounds) {
  LayeredValue v = required(key);
  if (!v.defined()) return std::nullopt;
  return v.top().as_double(sink_, child(key), bounds);
}

double LayeredMap::number(const std::string& key, const Bounds& bounds, double fallback) {
  return number(key, bounds).value_or(fallback);
}

std::optional<long long> LayeredMap::integer(const std::string& key, const Bounds& bounds) {
  LayeredValue v = get(key);
  if (!v.defined()) return std::nullopt;
  return v.top().as_int(sink_, child(key), bounds);
}

std::optional<long long> LayeredMap::required_integer(const std::string& key,
                                                      const Bounds& bounds) {
  LayeredValue v = required(key);
  if (!v.defined()) return std::nullopt;
  return v.top().as_int(sink_, child(key), bounds);
}

long long LayeredMap::integer(const std::string& key, const Bounds& bounds, long long fallback) {
  return integer(key, bounds).value_or(fallback);
}

void LayeredMap::allow(const std::vector<std::string>& keys) {
  for (MapReader& r : readers_) r.allow(keys);
}

void LayeredMap::finish() {
  // Lowest priority first, so the messages follow the order the files were included in.
  for (auto it = readers_.rbegin(); it != readers_.rend(); ++it) it->finish();
}

SourceLocation LayeredMap::where() const {
  return readers_.front().value().where();
}

}  // namespace flotilla::world
