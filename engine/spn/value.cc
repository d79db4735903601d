// Typed values: names, defaults, YAML constants and JSON text.
#include "engine/spn/value.h"

#include <array>
#include <charconv>
#include <cstdio>

namespace flotilla::spn {
namespace {

constexpr std::array<const char*, 9> kTypeNames = {
    "bool", "int", "double", "string", "point", "points", "polygon", "proxies", "proxy_paths"};

std::optional<Point> parse_point(const YamlValue& node, DiagnosticSink& sink,
                                 const std::string& what) {
  auto v = node.as_vector(sink, what, 2);
  if (!v) return std::nullopt;
  return Point{(*v)[0], (*v)[1]};
}

std::optional<std::vector<Point>> parse_points(const YamlValue& node, DiagnosticSink& sink,
                                               const std::string& what) {
  if (!node.is_sequence()) {
    sink.error(node.where(), what + " must be a list of [x, y] points");
    return std::nullopt;
  }
  std::vector<Point> out;
  bool good = true;
  std::size_t i = 0;
  for (const YamlValue& e : node.elements(sink, what)) {
    auto p = parse_point(e, sink, what + "[" + std::to_string(i++) + "]");
    if (p) {
      out.push_back(*p);
    } else {
      good = false;
    }
  }
  if (!good) return std::nullopt;
  return out;
}

std::string point_json(const Point& p) {
  // Appended piece by piece: `"[" + std::string&&` trips GCC 12's bogus -Wrestrict (PR 105651).
  std::string s = "[";
  s += format_double(p.x);
  s += ',';
  s += format_double(p.y);
  s += ']';
  return s;
}

std::string points_json(const std::vector<Point>& ps) {
  std::string s = "[";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i) s += ",";
    s += point_json(ps[i]);
  }
  return s + "]";
}

}  // namespace

Value Value::default_of(ValueType type) {
  switch (type) {
    case ValueType::kBool:
      return boolean(false);
    case ValueType::kInt:
      return integer(0);
    case ValueType::kDouble:
      return real(0.0);
    case ValueType::kString:
      return string("");
    case ValueType::kPoint:
      return point({});
    case ValueType::kPoints:
      return points({});
    case ValueType::kPolygon:
      return polygon({});
    case ValueType::kProxies:
      return proxies({});
    case ValueType::kProxyPaths:
      return proxy_paths({});
  }
  return {};
}

const char* type_name(ValueType type) {
  return kTypeNames[static_cast<std::size_t>(type)];
}

std::optional<ValueType> parse_type_name(const std::string& name) {
  for (std::size_t i = 0; i < kTypeNames.size(); ++i) {
    if (name == kTypeNames[i]) return static_cast<ValueType>(i);
  }
  return std::nullopt;
}

std::vector<std::string> all_type_names() {
  return {kTypeNames.begin(), kTypeNames.end()};
}

bool constant_allowed(ValueType type) {
  return type != ValueType::kProxies && type != ValueType::kProxyPaths;
}

std::optional<Value> parse_constant(const YamlValue& node, ValueType type, DiagnosticSink& sink,
                                    const std::string& what) {
  switch (type) {
    case ValueType::kBool:
      if (auto v = node.as_bool(sink, what)) return Value::boolean(*v);
      return std::nullopt;
    case ValueType::kInt:
      if (auto v = node.as_int(sink, what)) return Value::integer(*v);
      return std::nullopt;
    case ValueType::kDouble:
      if (auto v = node.as_double(sink, what)) return Value::real(*v);
      return std::nullopt;
    case ValueType::kString:
      if (auto v = node.as_string(sink, what)) return Value::string(*v);
      return std::nullopt;
    case ValueType::kPoint:
      if (auto v = parse_point(node, sink, what)) return Value::point(*v);
      return std::nullopt;
    case ValueType::kPoints:
      if (auto v = parse_points(node, sink, what)) return Value::points(std::move(*v));
      return std::nullopt;
    case ValueType::kPolygon: {
      auto v = parse_points(node, sink, what);
      if (!v) return std::nullopt;
      if (v->size() < 3) {
        sink.error(node.where(), what + " must be a polygon of at least 3 points, got " +
                                     std::to_string(v->size()));
        return std::nullopt;
      }
      return Value::polygon(std::move(*v));
    }
    case ValueType::kProxies:
    case ValueType::kProxyPaths:
      sink.error(node.where(),
                 what + " has type " + type_name(type) +
                     ", which only exists at run time and cannot be a constant",
                 "use a variable ($name) written by an input event");
      return std::nullopt;
  }
  return std::nullopt;
}

std::string format_double(double v) {
  std::array<char, 64> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc()) return "0";
  return std::string(buf.data(), end);
}

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          std::array<char, 8> b{};
          std::snprintf(b.data(), b.size(), "\\u%04x", static_cast<unsigned>(c));
          out += b.data();
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string to_json(const Value& value, const std::function<std::string(ProxyId)>& proxy_name) {
  switch (value.type()) {
    case ValueType::kBool:
      return value.as_bool() ? "true" : "false";
    case ValueType::kInt:
      return std::to_string(value.as_int());
    case ValueType::kDouble:
      return format_double(value.as_double());
    case ValueType::kString:
      return json_quote(value.as_string());
    case ValueType::kPoint:
      return point_json(value.as_point());
    case ValueType::kPoints:
    case ValueType::kPolygon:
      return points_json(value.as_points());
    case ValueType::kProxies: {
      std::string s = "[";
      const auto& ps = value.as_proxies();
      for (std::size_t i = 0; i < ps.size(); ++i) {
        if (i) s += ",";
        s += json_quote(proxy_name(ps[i]));
      }
      return s + "]";
    }
    case ValueType::kProxyPaths: {
      std::string s = "{";
      bool first = true;
      for (const auto& [p, path] : value.as_proxy_paths()) {
        if (!first) s += ",";
        first = false;
        s += json_quote(proxy_name(p)) + ":" + points_json(path);
      }
      return s + "}";
    }
  }
  return "null";
}

}  // namespace flotilla::spn
