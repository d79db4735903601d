// Typed values of plan variables and event fields: bool, int, double, string, point, list of
// points, polygon, list of proxies and a path per proxy.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/yaml_reader.h"
#include "engine/spn/token.h"

namespace flotilla::spn {

enum class ValueType : std::uint8_t {
  kBool,
  kInt,
  kDouble,
  kString,
  kPoint,
  kPoints,
  kPolygon,
  kProxies,
  kProxyPaths,
};

// A position in the world frame (metres).
struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

using ProxyPaths = std::map<ProxyId, std::vector<Point>>;  // ordered: deterministic iteration

class Value {
 public:
  using Data = std::variant<bool, std::int64_t, double, std::string, Point, std::vector<Point>,
                            std::vector<ProxyId>, ProxyPaths>;

  Value() = default;  // bool false
  static Value boolean(bool v) { return Value(ValueType::kBool, v); }
  static Value integer(std::int64_t v) { return Value(ValueType::kInt, v); }
  static Value real(double v) { return Value(ValueType::kDouble, v); }
  static Value string(std::string v) { return Value(ValueType::kString, std::move(v)); }
  static Value point(Point v) { return Value(ValueType::kPoint, v); }
  static Value points(std::vector<Point> v) { return Value(ValueType::kPoints, std::move(v)); }
  static Value polygon(std::vector<Point> v) { return Value(ValueType::kPolygon, std::move(v)); }
  static Value proxies(std::vector<ProxyId> v) { return Value(ValueType::kProxies, std::move(v)); }
  static Value proxy_paths(ProxyPaths v) { return Value(ValueType::kProxyPaths, std::move(v)); }
  // The empty / zero value of a type (a variable's value before anything wrote it).
  static Value default_of(ValueType type);

  ValueType type() const { return type_; }
  const Data& data() const { return data_; }
  bool as_bool() const { return std::get<bool>(data_); }
  std::int64_t as_int() const { return std::get<std::int64_t>(data_); }
  double as_double() const { return std::get<double>(data_); }
  const std::string& as_string() const { return std::get<std::string>(data_); }
  const Point& as_point() const { return std::get<Point>(data_); }
  const std::vector<Point>& as_points() const { return std::get<std::vector<Point>>(data_); }
  const std::vector<ProxyId>& as_proxies() const { return std::get<std::vector<ProxyId>>(data_); }
  const ProxyPaths& as_proxy_paths() const { return std::get<ProxyPaths>(data_); }

  friend bool operator==(const Value&, const Value&) = default;

 private:
  template <typename T>
  Value(ValueType type, T v) : type_(type), data_(std::move(v)) {}
  ValueType type_ = ValueType::kBool;
  Data data_ = false;
};

// "bool", "int", "double", "string", "point", "points", "polygon", "proxies", "proxy_paths".
const char* type_name(ValueType type);
std::optional<ValueType> parse_type_name(const std::string& name);
std::vector<std::string> all_type_names();

// True for types a plan may write as a constant (everything except proxies and proxy_paths, whose
// proxies only exist at run time).
bool constant_allowed(ValueType type);

// Reads a constant of `type` from YAML (`true`, `3`, `2.5`, `text`, `[x, y]`, `[[x, y], ...]`);
// reports a diagnostic naming `what` and returns nullopt when it does not fit.
std::optional<Value> parse_constant(const YamlValue& node, ValueType type, DiagnosticSink& sink,
                                    const std::string& what);

// JSON text of a value; proxies are written by name through `proxy_name`.
std::string to_json(const Value& value, const std::function<std::string(ProxyId)>& proxy_name);

// JSON string literal with escapes.
std::string json_quote(const std::string& s);
// Shortest round-trip decimal text of a double ("1", "0.1", "1e+300").
std::string format_double(double v);

}  // namespace flotilla::spn
