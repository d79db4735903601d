// Strict YAML reading for world, scenario, model and plan files: every value knows its file, line
// and column; unknown keys, wrong types and missing keys become diagnostics (with "did you mean"
// hints) in a DiagnosticSink instead of exceptions, so one pass reports every problem of a file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/diagnostics.h"

namespace flotilla {

// The accepted values of a bounded read. A value outside is "<what> must be > 0, got -1" (naming
// the end that was crossed; "> 0" for a number <= 0 when the minimum is positive), or "<what> must
// be in [0, 1], got 2" ("between 1 and 64" for an integer) when `interval` is set.
struct Bounds {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double min = -kInf;
  double max = kInf;
  bool min_open = false;  // min itself is out of range
  bool max_open = false;
  bool interval = false;
  std::string min_hint, max_hint;  // the hint printed when that end is crossed

  static Bounds positive(double max = kInf) { return {0.0, max, true, false, false, {}, {}}; }
  static Bounds non_negative(double max = kInf) { return {0.0, max, false, false, false, {}, {}}; }
  static Bounds at_least(double min, double max = kInf) {
    return {min, max, false, false, false, {}, {}};
  }
  static Bounds in(double min, double max) { return {min, max, false, false, true, {}, {}}; }
  Bounds& with_hint(const std::string& h) {  // the same hint at both ends
    min_hint = max_hint = h;
    return *this;
  }
  Bounds& hint_below(std::string h) {
    min_hint = std::move(h);
    return *this;
  }
  Bounds& hint_above(std::string h) {
    max_hint = std::move(h);
    return *this;
  }

  bool contains(double x) const;
  // "" when x is in range; else the message ("<what> must be <= 1e+07, got 1e+300") and the hint.
  std::string violation(const std::string& what, double x, bool integer = false) const;
  const std::string& hint(double x, bool integer = false) const;  // of the end x crossed
};

// A named choice of an enum setting ("full" -> Fidelity::kFull), in the order the hint lists them.
template <typename T>
using Choices = std::vector<std::pair<std::string, T>>;

// A YAML node together with the path of the file it was read from.
class YamlValue {
 public:
  YamlValue() = default;
  YamlValue(YAML::Node node, std::shared_ptr<const std::string> path)
      : node_(std::move(node)), path_(std::move(path)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const;
  SourceLocation where() const;  // 1-based line and column of the node

  bool defined() const { return node_.IsDefined(); }
  bool is_null() const { return node_.IsDefined() && node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  // Typed scalar reads; on a wrong type an error naming `what` goes to the sink and nullopt
  // returns.
  std::optional<double> as_double(DiagnosticSink& sink, const std::string& what) const;
  std::optional<long long> as_int(DiagnosticSink& sink, const std::string& what) const;
  // As as_double / as_int, then checked against `bounds` (an error at the value when outside).
  std::optional<double> as_double(DiagnosticSink& sink, const std::string& what,
                                  const Bounds& bounds) const;
  std::optional<long long> as_int(DiagnosticSink& sink, const std::string& what,
                                  const Bounds& bounds) const;
  std::optional<bool> as_bool(DiagnosticSink& sink, const std::string& what) const;
  std::optional<std::string> as_string(DiagnosticSink& sink, const std::string& what) const;
  // [x, y] (or [x, y, z] with n = 3) as a list of doubles of exactly n entries.
  std::optional<std::vector<double>> as_vector(DiagnosticSink& sink, const std::string& what,
                                               std::size_t n) const;

  // Elements of a sequence (reports an error and returns {} when this is not a sequence).
  std::vector<YamlValue> elements(DiagnosticSink& sink, const std::string& what) const;

 private:
  YAML::Node node_{YAML::NodeType::Undefined};
  std::shared_ptr<const std::string> path_;
};

// The index into `names` of the scalar `v`; otherwise "<what>: unknown <noun> '<word>'" with the
// did_you_mean() hint goes to the sink and nullopt returns. read_choice() is the typed form.
std::optional<std::size_t> choice_index(const YamlValue& v, DiagnosticSink& sink,
                                        const std::string& what, const std::string& noun,
                                        const std::vector<std::string>& names);

template <typename T>
std::optional<T> read_choice(const YamlValue& v, DiagnosticSink& sink, const std::string& what,
                             const std::string& noun, const Choices<T>& choices) {
  std::vector<std::string> names;
  for (const auto& c : choices) names.push_back(c.first);
  const auto i = choice_index(v, sink, what, noun, names);
  if (!i) return std::nullopt;
  return choices[*i].second;
}

// Parses a whole file (or text); a syntax error throws LoadError with the file's line and column.
YamlValue load_yaml_file(const std::string& path);
YamlValue load_yaml_text(const std::string& text, const std::string& path_for_messages);

// Reads the keys of one mapping. Every key that is not asked for is reported by finish() as
// "unknown key" with the closest allowed key as a hint.
class MapReader {
 public:
  // `what` names the mapping in messages ("boat", "world.current").
  MapReader(const YamlValue& value, DiagnosticSink& sink, std::string what);

  bool ok() const { return ok_; }         // false when the value was not a mapping
  bool has(const std::string& key);       // also marks the key as known
  YamlValue get(const std::string& key);  // undefined YamlValue when absent; marks the key as known
  // Reports "missing key" at the mapping when absent.
  YamlValue required(const std::string& key);

  std::optional<double> required_double(const std::string& key);
  double optional_double(const std::string& key, double fallback);
  std::optional<long long> required_int(const std::string& key);
  long long optional_int(const std::string& key, long long fallback);
  bool optional_bool(const std::string& key, bool fallback);
  std::optional<std::string> required_string(const std::string& key);
  std::string optional_string(const std::string& key, const std::string& fallback);
  // Bounded reads: the value when present and in range, else `fallback` (after an error).
  double optional_double(const std::string& key, const Bounds& bounds, double fallback);
  long long optional_int(const std::string& key, const Bounds& bounds, long long fallback);
  // The choice named by `key` (nullopt when absent or unknown; see read_choice).
  template <typename T>
  std::optional<T> optional_choice(const std::string& key, const std::string& noun,
                                   const Choices<T>& choices) {
    const YamlValue v = get(key);
    if (!v.defined()) return std::nullopt;
    return read_choice(v, sink_, what_ + "." + key, noun, choices);
  }

  // Marks keys as known without reading them (e.g. keys a later stage reads).
  void allow(const std::vector<std::string>& keys);
  // Reports every key that was neither read nor allowed.
  void finish();

  const YamlValue& value() const { return value_; }
  DiagnosticSink& sink() { return sink_; }
  const std::string& what() const { return what_; }

 private:
  YamlValue value_;
  DiagnosticSink& sink_;
  std::string what_;
  bool ok_ = false;
  std::vector<std::string> known_;
};

}  // namespace flotilla
