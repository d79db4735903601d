// Strict YAML access with source locations on top of yaml-cpp.
#include "engine/core/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "engine/core/file_io.h"

namespace flotilla {
namespace {

const std::string& empty_path() {
  static const std::string kEmpty;
  return kEmpty;
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

// Node tags: a quoted scalar has tag "!" in yaml-cpp; those are strings, never numbers or booleans.
bool is_quoted(const YAML::Node& n) {
  return n.Tag() == "!";
}

}  // namespace

bool Bounds::contains(double x) const {
  const bool above_min = min_open ? x > min : x >= min;
  const bool below_max = max_open ? x < max : x <= max;
  return above_min && below_max;
}

std::string Bounds::violation(const std::string& what, double x, bool integer) const {
  if (contains(x)) return "";
  auto num = [integer](double v) {
    return integer ? std::to_string(static_cast<long long>(v)) : format_number(v);
  };
  std::string rule;
  if (interval && integer) {
    rule = "between " + num(min) + " and " + num(max);
  } else if (interval) {
    rule = std::string("in ") + (min_open ? "(" : "[") + num(min) + ", " + num(max) +
           (max_open ? ")" : "]");
  } else if (!integer && min > 0.0 && x <= 0.0) {
    rule = "> 0";  // a positive minimum: say first that the value must be positive
  } else if (!(min_open ? x > min : x >= min)) {
    rule = (min_open ? "> " : ">= ") + num(min);
  } else {
    rule = (max_open ? "< " : "<= ") + num(max);
  }
  return what + " must be " + rule + ", got " + num(x);
}

const std::string& Bounds::hint(double x, bool integer) const {
  static const std::string kNone;
  if (!integer && !interval && min > 0.0 && x <= 0.0) return kNone;  // "must be > 0" needs no hint
  return (min_open ? x > min : x >= min) ? max_hint : min_hint;
}

const std::string& YamlValue::path() const {
  return path_ ? *path_ : empty_path();
}

SourceLocation YamlValue::where() const {
  SourceLocation loc{path(), 0, 0};
  if (node_.IsDefined()) {
    const YAML::Mark m = node_.Mark();
    if (m.line >= 0) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  }
  return loc;
}

std::optional<double> YamlValue::as_double(DiagnosticSink& sink, const std::string& what) const {
  if (node_.IsScalar() && !is_quoted(node_)) {
    const std::string& s = node_.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size() && std::isfinite(v)) return v;
    if (s == ".inf" || s == "-.inf" || s == ".nan") {
      sink.error(where(), what + " must be a finite number, got '" + s + "'");
      return std::nullopt;
    }
  }
  sink.error(where(), what + " must be a number, got " + describe(node_));
  return std::nullopt;
}

std::optional<long long> YamlValue::as_int(DiagnosticSink& sink, const std::string& what) const {
  if (node_.IsScalar() && !is_quoted(node_)) {
    const std::string& s = node_.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0) return v;
  }
  sink.error(where(), what + " must be an integer, got " + describe(node_));
  return std::nullopt;
}

std::optional<double> YamlValue::as_double(DiagnosticSink& sink, const std::string& what,
                                           const Bounds& bounds) const {
  const auto v = as_double(sink, what);
  if (!v) return std::nullopt;
  if (!bounds.contains(*v)) {
    sink.error(where(), bounds.violation(what, *v), bounds.hint(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<long long> YamlValue::as_int(DiagnosticSink& sink, const std::string& what,
                                           const Bounds& bounds) const {
  const auto v = as_int(sink, what);
  if (!v) return std::nullopt;
  const auto x = static_cast<double>(*v);
  if (!bounds.contains(x)) {
    sink.error(where(), bounds.violation(what, x, true), bounds.hint(x, true));
    return std::nullopt;
  }
  return v;
}

std::optional<std::size_t> choice_index(const YamlValue& v, DiagnosticSink& sink,
                                        const std::string& what, const std::string& noun,
                                        const std::vector<std::string>& names) {
  const auto word = v.as_string(sink, what);
  if (!word) return std::nullopt;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == *word) return i;
  }
  sink.error(v.where(), what + ": unknown " + noun + " '" + *word + "'",
             did_you_mean(*word, names));
  return std::nullopt;
}

std::optional<bool> YamlValue::as_bool(DiagnosticSink& sink, const std::string& what) const {
  if (node_.IsScalar() && !is_quoted(node_)) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  }
  sink.error(where(), what + " must be true or false, got " + describe(node_));
  return std::nullopt;
}

std::optional<std::string> YamlValue::as_string(DiagnosticSink& sink,
                                                const std::string& what) const {
  if (node_.IsScalar()) return node_.Scalar();
  sink.error(where(), what + " must be a string, got " + describe(node_));
  return std::nullopt;
}

std::optional<std::vector<double>> YamlValue::as_vector(DiagnosticSink& sink,
                                                        const std::string& what,
                                                        std::size_t n) const {
  if (!node_.IsSequence() || node_.size() != n) {
    sink.error(where(), what + " must be a list of " + std::to_string(n) + " numbers, got " +
                            describe(node_) +
                            (node_.IsSequence() ? " of " + std::to_string(node_.size()) : ""));
    return std::nullopt;
  }
  std::vector<double> out;
  bool good = true;
  for (std::size_t i = 0; i < n; ++i) {
    auto v = YamlValue(node_[i], path_).as_double(sink, what + "[" + std::to_string(i) + "]");
    if (v) {
      out.push_back(*v);
    } else {
      good = false;
    }
  }
  if (!good) return std::nullopt;
  return out;
}

std::vector<YamlValue> YamlValue::elements(DiagnosticSink& sink, const std::string& what) const {
  std::vector<YamlValue> out;
  if (!node_.IsSequence()) {
    sink.error(where(), what + " must be a list, got " + describe(node_));
    return out;
  }
  for (std::size_t i = 0; i < node_.size(); ++i) out.emplace_back(node_[i], path_);
  return out;
}

YamlValue load_yaml_text(const std::string& text, const std::string& path_for_messages) {
  auto path = std::make_shared<const std::string>(path_for_messages);
  try {
    YAML::Node root = YAML::Load(text);
    return YamlValue(root, path);
  } catch (const YAML::Exception& e) {
    SourceLocation loc{path_for_messages, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                       e.mark.column >= 0 ? e.mark.column + 1 : 0};
    throw LoadError(loc, "invalid YAML: " + e.msg);
  }
}

YamlValue load_yaml_file(const std::string& path) {
  auto text = read_file(path);
  if (!text) throw LoadError(SourceLocation{path, 0, 0}, "cannot read file");
  return load_yaml_text(*text, path);
}

MapReader::MapReader(const YamlValue& value, DiagnosticSink& sink, std::string what)
    : value_(value), sink_(sink), what_(std::move(what)) {
  ok_ = value_.is_map();
  if (!ok_) {
    sink_.error(value_.where(),
                what_ + " must be a mapping (key: value), got " + describe(value_.node()));
  }
}

bool MapReader::has(const std::string& key) {
  known_.push_back(key);
  return ok_ && value_.node()[key].IsDefined();
}

YamlValue MapReader::get(const std::string& key) {
  known_.push_back(key);
  if (!ok_) return {};
  const YAML::Node n = value_.node()[key];
  if (!n.IsDefined()) return {};
  return YamlValue(n, std::make_shared<const std::string>(value_.path()));
}

YamlValue MapReader::required(const std::string& key) {
  YamlValue v = get(key);
  if (ok_ && !v.defined()) sink_.error(value_.where(), what_ + " is missing the key '" + key + "'");
  return v;
}

std::optional<double> MapReader::required_double(const std::string& key) {
  YamlValue v = required(key);
  if (!v.defined()) return std::nullopt;
  return v.as_double(sink_, what_ + "." + key);
}

double MapReader::optional_double(const std::string& key, double fallback) {
  YamlValue v = get(key);
  if (!v.defined()) return fallback;
  return v.as_double(sink_, what_ + "." + key).value_or(fallback);
}

std::optional<long long> MapReader::required_int(const std::string& key) {
  YamlValue v = required(key);
  if (!v.defined()) return std::nullopt;
  return v.as_int(sink_, what_ + "." + key);
}

long long MapReader::optional_int(const std::string& key, long long fallback) {
  YamlValue v = get(key);
  if (!v.defined()) return fallback;
  return v.as_int(sink_, what_ + "." + key).value_or(fallback);
}

bool MapReader::optional_bool(const std::string& key, bool fallback) {
  YamlValue v = get(key);
  if (!v.defined()) return fallback;
  return v.as_bool(sink_, what_ + "." + key).value_or(fallback);
}

std::optional<std::string> MapReader::required_string(const std::string& key) {
  YamlValue v = required(key);
  if (!v.defined()) return std::nullopt;
  return v.as_string(sink_, what_ + "." + key);
}

std::string MapReader::optional_string(const std::string& key, const std::string& fallback) {
  YamlValue v = get(key);
  if (!v.defined()) return fallback;
  return v.as_string(sink_, what_ + "." + key).value_or(fallback);
}

double MapReader::optional_double(const std::string& key, const Bounds& bounds, double fallback) {
  YamlValue v = get(key);
  if (!v.defined()) return fallback;
  return v.as_double(sink_, what_ + "." + key, bounds).value_or(fallback);
}

long long MapReader::optional_int(const std::string& key, const Bounds& bounds,
                                  long long fallback) {
  YamlValue v = get(key);
  if (!v.defined()) return fallback;
  return v.as_int(sink_, what_ + "." + key, bounds).value_or(fallback);
}

void MapReader::allow(const std::vector<std::string>& keys) {
  known_.insert(known_.end(), keys.begin(), keys.end());
}

void MapReader::finish() {
  if (!ok_) return;
  for (auto it = value_.node().begin(); it != value_.node().end(); ++it) {
    const YAML::Node key = it->first;
    const std::string name = key.IsScalar() ? key.Scalar() : std::string("<complex key>");
    if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
    YamlValue kv(key, std::make_shared<const std::string>(value_.path()));
    std::vector<std::string> allowed = known_;
    std::sort(allowed.begin(), allowed.end());
    allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
    sink_.error(kv.where(), "unknown key '" + name + "' in " + what_,
                did_you_mean(name, allowed, "allowed keys"));
  }
}

}  // namespace flotilla
