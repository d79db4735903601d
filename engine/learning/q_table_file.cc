// JSON Q-table files with their schema and configuration.
#include "engine/learning/q_table_file.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/core/diagnostics.h"

namespace flotilla::learning {
namespace {

constexpr const char* kFormat = "flotilla-q-table";
constexpr int kVersion = 1;

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

[[noreturn]] void fail(const std::string& path, const std::string& message,
                       const std::string& hint = {}) {
  throw LoadError(SourceLocation{path, 0, 0}, message, hint);
}

nlohmann::json schema_json(const ObservationSchema& s) {
  nlohmann::json fields = nlohmann::json::array();
  for (const auto& [name, size] : s.fields) fields.push_back({{"name", name}, {"size", size}});
  return {{"name", s.name}, {"fields", fields}, {"actions", s.actions}};
}

std::string describe(const ObservationSchema& s) {
  std::string out = s.name + " <";
  for (std::size_t i = 0; i < s.fields.size(); ++i) {
    if (i > 0) out += ", ";
    out += s.fields[i].first;
    out += ":";
    out += std::to_string(s.fields[i].second);
  }
  out += ">";
  return out;
}

}  // namespace

std::uint64_t config_hash(const ConfigPairs& config) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto& [k, v] : config) {
    std::string line = k;
    line += "=";
    line += v;
    line += "\n";
    for (const char c : line) {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ULL;
    }
  }
  return h;
}

void save_q_tables(const std::string& path, const QTableFile& file) {
  nlohmann::json config = nlohmann::json::array();
  for (const auto& [k, v] : file.config) config.push_back({k, v});
  nlohmann::json tables = nlohmann::json::array();
  for (const QTable& q : file.tables) {
    std::vector<std::uint64_t> keys = q.keys();
    std::sort(keys.begin(), keys.end());
    nlohmann::json rows = nlohmann::json::array();
    for (const std::uint64_t k : keys) {
      const double* r = q.find(k);
      rows.push_back({k, std::vector<double>(r, r + q.actions())});
    }
    tables.push_back({{"dense_states", q.dense_states()},
                      {"initial_value", q.initial_value()},
                      {"hash", hex(q.content_hash())},
                      {"rows", rows}});
  }
  const nlohmann::json j{{"format", kFormat},
                         {"version", kVersion},
                         {"schema", schema_json(file.schema)},
                         {"config", config},
                         {"config_hash", hex(config_hash(file.config))},
                         {"tables", tables}};
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << j.dump(1) << "\n";
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

QTableFile load_q_tables(const std::string& path, const ObservationSchema& expected_schema,
                         const ConfigPairs& expected_config, std::size_t expected_tables) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot read the Q-table file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    fail(path, std::string("not a JSON Q-table file: ") + e.what());
  }
  QTableFile f;
  try {
    if (!j.is_object() || j.value("format", "") != kFormat) {
      fail(path, "not a Q-table file (no \"format\": \"flotilla-q-table\")");
    }
    if (j.at("version").get<int>() != kVersion) {
      fail(path, "Q-table file version " + std::to_string(j.at("version").get<int>()) +
                     " is not supported (this build reads version 1)");
    }
    const nlohmann::json& s = j.at("schema");
    f.schema.name = s.at("name").get<std::string>();
    for (const auto& field : s.at("fields")) {
      f.schema.fields.emplace_back(field.at("name").get<std::string>(),
                                   field.at("size").get<int>());
    }
    f.schema.actions = s.at("actions").get<std::vector<std::string>>();
    if (!(f.schema == expected_schema)) {
      fail(path,
           "the Q-table's observation schema " + describe(f.schema) + " is not the " +
               describe(expected_schema) + " this run needs",
           "train a table for this method (flotilla learn balking --method ...)");
    }
    for (const auto& kv : j.at("config")) {
      f.config.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
    }
    if (f.config != expected_config) {
      std::map<std::string, std::string> have(f.config.begin(), f.config.end());
      std::map<std::string, std::string> want(expected_config.begin(), expected_config.end());
      std::string diff;
      for (const auto& [k, v] : want) {
        const auto it = have.find(k);
        const std::string got = it == have.end() ? "(absent)" : it->second;
        if (got == v) continue;
        diff += diff.empty() ? "" : ", ";
        diff += k;
        diff += " ";
        diff += got;
        diff += " (this run: ";
        diff += v;
        diff += ")";
      }
      for (const auto& [k, v] : have) {
        if (want.contains(k)) continue;
        diff += diff.empty() ? "" : ", ";
        diff += k;
        diff += " ";
        diff += v;
        diff += " (unknown here)";
      }
      fail(path, "the Q-table was trained under another configuration: " + diff);
    }
    if (j.at("config_hash").get<std::string>() != hex(config_hash(f.config))) {
      fail(path, "the Q-table's config_hash does not match its config (the file was edited?)");
    }
    for (const auto& t : j.at("tables")) {
      QTable q(static_cast<int>(f.schema.actions.size()), t.at("dense_states").get<std::uint64_t>(),
               t.at("initial_value").get<double>());
      for (const auto& row : t.at("rows")) {
        const auto key = row.at(0).get<std::uint64_t>();
        const auto values = row.at(1).get<std::vector<double>>();
        if (values.size() != f.schema.actions.size()) {
          fail(path, "a row of the Q-table has " + std::to_string(values.size()) +
                         " values, not one per action");
        }
        if (q.dense() && key >= q.dense_states()) fail(path, "a row's state is beyond the table");
        double* r = q.row(key);
        std::copy(values.begin(), values.end(), r);
      }
      if (t.at("hash").get<std::string>() != hex(q.content_hash())) {
        fail(path, "a table's hash does not match its rows (the file was edited or truncated?)");
      }
      f.tables.push_back(std::move(q));
    }
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("malformed Q-table file: ") + e.what());
  }
  if (expected_tables > 0 && f.tables.size() != expected_tables) {
    fail(path, "the file has " + std::to_string(f.tables.size()) + " Q-tables; this run needs " +
                   std::to_string(expected_tables));
  }
  return f;
}

}  // namespace flotilla::learning
