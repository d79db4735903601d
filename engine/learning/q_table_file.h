// Q-table files (JSON): the tables together with the observation schema they index (name, fields
// and their sizes, actions) and the configuration they were trained under (key/value pairs and
// their hash). Loading checks both against what the caller expects and refuses a mismatch with a
// message naming what differs, so a table is never read under another encoding or model.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/learning/q_table.h"

namespace flotilla::learning {

struct ObservationSchema {
  std::string name;                                 // "balking/oq"
  std::vector<std::pair<std::string, int>> fields;  // ("type", 3), ("tasks_left", 6), ...
  std::vector<std::string> actions;                 // "join", "balk"
  bool operator==(const ObservationSchema&) const = default;
};

// The training configuration, in a fixed order (e.g. "arrival_rate_per_s" -> "0.25").
using ConfigPairs = std::vector<std::pair<std::string, std::string>>;
std::uint64_t config_hash(const ConfigPairs& config);

struct QTableFile {
  ObservationSchema schema;
  ConfigPairs config;
  std::vector<QTable> tables;  // one per learner (IQL: one per boat)
};

// Throws std::runtime_error when the file cannot be written.
void save_q_tables(const std::string& path, const QTableFile& file);
// Reads and checks a file: a syntax error, a wrong format, another schema or another
// configuration throws LoadError ("path: error: ..."; the configuration message lists the keys
// that differ). `expected_tables` > 0 also checks the number of tables.
QTableFile load_q_tables(const std::string& path, const ObservationSchema& expected_schema,
                         const ConfigPairs& expected_config, std::size_t expected_tables = 0);

}  // namespace flotilla::learning
