// A YAML value seen through a chain of included scenario files: mappings merge key by key (the
// including file wins), lists and scalars replace. No node is copied, so every value keeps the
// file, line and column it was written at, and errors point there.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/yaml_reader.h"

namespace flotilla::world {

// One value through the include chain. layers()[0] is the winning value; there is more than one
// layer only when every layer is a mapping (their keys merge). Empty when the key is absent or was
// removed with `key: null`.
class LayeredValue {
 public:
  LayeredValue() = default;
  explicit LayeredValue(YamlValue single);
  explicit LayeredValue(std::vector<YamlValue> layers);  // highest priority first

  bool defined() const { return !layers_.empty(); }
  bool is_map() const { return defined() && layers_.front().is_map(); }
  const YamlValue& top() const { return layers_.front(); }  // requires defined()
  const std::vector<YamlValue>& layers() const { return layers_; }
  SourceLocation where() const;  // of the winning value; empty when undefined

 private:
  std::vector<YamlValue> layers_;
};

// MapReader over the layers of a merged mapping. Unknown keys are reported per layer, at the file
// and line they were written in; typed reads use the winning layer's value.
class LayeredMap {
 public:
  LayeredMap(const LayeredValue& value, DiagnosticSink& sink, std::string what);

  bool ok() const { return ok_; }
  // The merged value of `key` (undefined when absent or removed); marks the key known everywhere.
  LayeredValue get(const std::string& key);
  // As get(); reports "<what> is missing the key '<key>'" at the mapping when absent.
  LayeredValue required(const std::string& key);
  bool has(const std::string& key) { return get(key).defined(); }

  std::optional<double> required_double(const std::string& key);
  std::optional<double> optional_double(const std::string& key);
  double optional_double(const std::string& key, double fallback);
  std::optional<std::string> required_string(const std::string& key);
  std::string optional_string(const std::string& key, const std::string& fallback);
  bool optional_bool(const std::string& key, bool fallback);
  // Bounded numbers and integers: the value when present and within `bounds`, else nullopt (or
  // `fallback`) after an error at the value; the required_ forms also report a missing key.
  std::optional<double> number(const std::string& key, const Bounds& bounds);
  std::optional<double> required_number(const std::string& key, const Bounds& bounds);
  double number(const std::string& key, const Bounds& bounds, double fallback);
  std::optional<long long> integer(const std::string& key, const Bounds& bounds);
  std::optional<long long> required_integer(const std::string& key, const Bounds& bounds);
  long long integer(const std::string& key, const Bounds& bounds, long long fallback);
  // An integer setting that must fit `int`, e.g. a count (bounds within int's range).
  int int_value(const std::string& key, const Bounds& bounds, int fallback) {
    return static_cast<int>(integer(key, bounds, static_cast<long long>(fallback)));
  }
  // The enum named by `key` (nullopt when absent, or unknown after an error; see read_choice).
  template <typename T>
  std::optional<T> choice(const std::string& key, const std::string& noun,
                          const Choices<T>& choices) {
    LayeredValue v = get(key);
    if (!v.defined()) return std::nullopt;
    return read_choice(v.top(), sink_, child(key), noun, choices);
  }

  void allow(const std::vector<std::string>& keys);
  void finish();  // unknown keys of every layer

  SourceLocation where() const;  // of the winning mapping
  DiagnosticSink& sink() { return sink_; }
  const std::string& what() const { return what_; }
  std::string child(const std::string& key) const { return what_ + "." + key; }

 private:
  DiagnosticSink& sink_;
  std::string what_;
  std::vector<MapReader> readers_;  // highest priority first
  bool ok_ = false;
};

}  // namespace flotilla::world
