// Manifest, progress stream and runs.csv of an experiment's output folder.
#include "engine/experiment/output_dir.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/core/file_io.h"

namespace flotilla::experiment {
namespace {

std::string job_key(const std::string& config, const std::string& condition, long long seed) {
  return config + "/" + condition + "/" + std::to_string(seed);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

Manifest manifest_of(const ExperimentSpec& e) {
  return {e.path, e.fingerprint, e.repetitions,
          e.configurations.size() * e.conditions.size() *
              (static_cast<std::size_t>(e.repetitions) + static_cast<std::size_t>(e.spare_seeds))};
}

void write_manifest(const std::string& dir, const Manifest& m) {
  nlohmann::ordered_json j{{"format", "flotilla-experiment-output/1"},
                           {"experiment", m.experiment},
                           {"fingerprint", m.fingerprint},
                           {"repetitions", m.repetitions},
                           {"jobs", m.jobs}};
  write_text(dir + "/manifest.json", j.dump(2) + "\n");
}

Manifest read_manifest(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  const auto text = read_file(path);
  if (!text) throw std::runtime_error("cannot read '" + path + "' (not an experiment output?)");
  try {
    const auto j = nlohmann::json::parse(*text);
    return {j.at("experiment").get<std::string>(), j.at("fingerprint").get<std::string>(),
            j.at("repetitions").get<int>(), j.at("jobs").get<std::size_t>()};
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("'" + path + "' is not an experiment manifest: " + e.what());
  }
}

RunsByJob read_progress(const std::string& dir, const std::vector<Job>& jobs) {
  RunsByJob out;
  std::ifstream in(dir + "/progress.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("job") || !j.contains("row")) continue;
    const auto index = j["job"].get<std::size_t>();
    if (index >= jobs.size() || j.value("id", "") != jobs[index].id) continue;
    auto row = parse_csv_line(j["row"].get<std::string>());
    if (row) out[index] = std::move(*row);
  }
  return out;
}

ProgressLog::ProgressLog(const std::string& dir, bool append) : path_(dir + "/progress.jsonl") {
  std::ofstream out(path_, append ? std::ios::app : std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write '" + path_ + "'");
}

void ProgressLog::add(const Job& job, const JobResult& r) {
  nlohmann::ordered_json j{{"job", job.index},
                           {"id", job.id},
                           {"completed", r.row.completed()},
                           {"end_reason", r.row.figure("end_reason")},
                           {"wall_s", r.wall_s},
                           {"row", csv_line(r.row)}};
  std::ofstream out(path_, std::ios::app);
  out << j.dump() << "\n" << std::flush;
  ok_ = ok_ && static_cast<bool>(out);
}

void write_runs_csv(const std::string& dir, const RunsByJob& runs) {
  std::string text = csv_header() + "\n";
  for (const auto& [index, row] : runs) text += csv_line(row) + "\n";
  write_text(dir + "/runs.csv", text);
}

RunsByJob read_runs_csv(const std::string& dir, const std::vector<Job>& jobs,
                        const ExperimentSpec& e) {
  const std::string path = dir + "/runs.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::map<std::string, std::size_t> by_key;
  for (const Job& j : jobs) {
    by_key[job_key(e.configurations[j.configuration].id, e.conditions[j.condition].name, j.seed)] =
        j.index;
  }
  RunsByJob out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != csv_header()) {
        throw std::runtime_error(path + ":1: error: the header is not this version's runs.csv");
      }
      continue;
    }
    if (line.empty()) continue;
    auto row = parse_csv_line(line);
    if (!row) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": error: not a runs.csv row");
    }
    auto it = by_key.find(job_key(row->config, row->condition, row->seed));
    if (it == by_key.end()) {
      throw std::runtime_error(path + ":" + std::to_string(n) +
                               ": error: the row belongs to no job of the experiment");
    }
    out[it->second] = std::move(*row);
  }
  return out;
}

}  // namespace flotilla::experiment
