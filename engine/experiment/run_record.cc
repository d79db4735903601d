// The runs.csv row: which summary fields become which column, and CSV quoting.
#include "engine/experiment/run_record.h"

#include <array>
#include <charconv>
#include <cstdlib>

namespace flotilla::experiment {
namespace {

// The click actions of the project's click model (docs/mission-format.md, "Click model").
constexpr std::array<const char*, 6> kClickActions{"start_plan",       "select_boats",
                                                   "create_locations", "trigger_interrupt",
                                                   "end_interrupt",    "abort_plan"};

// Mission summary figures copied as they are (missing in older summaries: empty cells).
constexpr std::array<const char*, 11> kMissionFigures{
    "completion_time_s", "operator_clicks", "recharges", "pullouts_begun", "alarms",
    "danger_incidents",  "max_inside",      "stranded",  "plan_starts",    "locations",
    "locations_visited"};

std::vector<std::string> build_columns() {
  std::vector<std::string> c{"exit_status", "end_reason", "plan_completed"};
  for (const char* f : kMissionFigures) c.emplace_back(f);
  // Boats inside the dangerous area at the operator's first intervention (empty: none), for
  // Table 5.3's "exactly k inside" rule (experiment `keep`, docs/experiments.md).
  c.emplace_back("first_inside");
  for (const char* a : kClickActions) c.push_back(std::string("clicks_") + a);
  c.emplace_back("distance_m");  // summed over the boats
  c.emplace_back("idle_s");      // summed over the boats
  return c;
}

std::string json_cell(const nlohmann::ordered_json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return format_double(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return "";
}

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  out += '"';
  return out;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

const std::vector<std::string>& figure_columns() {
  static const std::vector<std::string> columns = build_columns();
  return columns;
}

std::vector<std::string> numeric_metric_names() {
  std::vector<std::string> out;
  for (const std::string& c : figure_columns()) {
    if (c != "end_reason" && c != "plan_completed") out.push_back(c);
  }
  return out;
}

std::string format_double(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

bool RunRow::completed() const {
  return figure("plan_completed") == "true";
}

const std::string& RunRow::figure(const std::string& column) const {
  static const std::string empty;
  const auto& cols = figure_columns();
  for (std::size_t i = 0; i < cols.size() && i < figures.size(); ++i) {
    if (cols[i] == column) return figures[i];
  }
  return empty;
}

std::optional<double> RunRow::number(const std::string& column) const {
  const std::string& s = figure(column);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

RunRow row_from_summary(const std::string& config, const std::string& condition, long long seed,
                        int exit_status, const nlohmann::ordered_json& summary) {
  RunRow row{config, condition, seed, {}};
  const nlohmann::ordered_json none;
  const auto& mission = summary.contains("mission") ? summary["mission"] : none;
  for (const std::string& c : figure_columns()) {
    std::string cell;
    if (c == "exit_status") {
      cell = std::to_string(exit_status);
    } else if (c == "end_reason") {
      cell = summary.contains("end_reason") ? json_cell(summary["end_reason"]) : "";
    } else if (c == "plan_completed") {
      cell = mission.contains("plan_completed") ? json_cell(mission["plan_completed"]) : "false";
      if (exit_status != 0) cell = "false";  // an interrupted or failed run does not count
    } else if (c == "first_inside") {
      if (mission.contains("inside_at_intervention") &&
          mission["inside_at_intervention"].is_array() &&
          !mission["inside_at_intervention"].empty()) {
        cell = json_cell(mission["inside_at_intervention"].front());
      }
    } else if (c.starts_with("clicks_")) {
      if (mission.contains("clicks_by_action")) {
        const auto& by = mission["clicks_by_action"];
        const std::string action = c.substr(7);
        cell = by.contains(action) ? json_cell(by[action]) : "0";
      }
    } else if (c == "distance_m" || c == "idle_s") {
      const auto& boats = c == "distance_m" ? (summary.contains("boats") ? summary["boats"] : none)
                                            : (mission.contains("boats") ? mission["boats"] : none);
      if (boats.is_array()) {
        double sum = 0.0;
        for (const auto& b : boats) {
          if (b.contains(c) && b[c].is_number()) sum += b[c].get<double>();
        }
        cell = format_double(sum);
      }
    } else if (mission.contains(c)) {
      cell = json_cell(mission[c]);
    }
    row.figures.push_back(cell);
  }
  // A plan that did not complete has no completion time (older summaries wrote 0).
  if (!row.completed()) row.figures[3] = "";
  return row;
}

RunRow row_for_failed_start(const std::string& config, const std::string& condition, long long seed,
                            const std::string& error) {
  RunRow row{config, condition, seed, std::vector<std::string>(figure_columns().size())};
  row.figures[0] = "2";
  row.figures[1] = "setup error: " + error;
  row.figures[2] = "false";
  return row;
}

std::string csv_header() {
  std::string out = "config,condition,seed";
  for (const std::string& c : figure_columns()) {
    out += ',';
    out += c;
  }
  return out;
}

std::string csv_line(const RunRow& row) {
  std::string out = quoted(row.config);
  out += ',';
  out += quoted(row.condition);
  out += ',';
  out += std::to_string(row.seed);
  for (const std::string& f : row.figures) {
    out += ',';
    out += quoted(f);
  }
  return out;
}

std::optional<RunRow> parse_csv_line(const std::string& line) {
  std::vector<std::string> f = split_csv(line);
  if (f.size() != 3 + figure_columns().size()) return std::nullopt;
  RunRow row;
  row.config = f[0];
  row.condition = f[1];
  char* end = nullptr;
  row.seed = std::strtoll(f[2].c_str(), &end, 10);
  if (f[2].empty() || *end != '\0') return std::nullopt;
  row.figures.assign(f.begin() + 3, f.end());
  return row;
}

}  // namespace flotilla::experiment
