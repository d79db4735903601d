// Trace parsing with file:line errors.
#include "engine/sim/trace_reader.h"

#include "engine/core/diagnostics.h"
#include "engine/core/file_io.h"
#include "engine/sim/trace_json.h"

namespace flotilla::sim {

using nlohmann::json;

Trace parse_trace(const std::string& text, const std::string& path) {
  Trace trace;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_header = false;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const bool complete = nl != std::string::npos;
    const std::string line = text.substr(pos, complete ? nl - pos : std::string::npos);
    pos = complete ? nl + 1 : text.size();
    ++line_no;
    if (line.empty()) continue;
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {
      if (!complete) {  // the run was killed mid-line: keep what came before
        trace.truncated = true;
        break;
      }
      throw LoadError(SourceLocation{path, line_no, 1}, std::string("invalid JSON: ") + e.what());
    }
    try {
      const std::string type = j.at("type").get<std::string>();
      if (!have_header) {
        if (type != "header" || j.value("format", std::string()) != kTraceFormatName) {
          throw LoadError(SourceLocation{path, line_no, 1},
                          "not a flotilla trace (no header line)");
        }
        const int version = j.at("version").get<int>();
        if (version != kTraceFormatVersion) {
          throw LoadError(SourceLocation{path, line_no, 1},
                          "trace format version " + std::to_string(version) +
                              " is not supported (this build reads version " +
                              std::to_string(kTraceFormatVersion) + ")");
        }
        trace.header = header_from_json(j);
        have_header = true;
      } else if (type == "sample") {
        TraceSample s;
        s.tick = j.at("tick").get<std::int64_t>();
        s.time_s = j.at("t").get<double>();
        for (const auto& b : j.at("boats")) s.boats.push_back(boat_state_from_json(b));
        if (s.boats.size() != trace.header.boats.size()) {
          throw LoadError(SourceLocation{path, line_no, 1},
                          "sample has " + std::to_string(s.boats.size()) + " boats, header has " +
                              std::to_string(trace.header.boats.size()));
        }
        trace.samples.push_back(std::move(s));
      } else if (type == "event") {
        if (auto e = sim_event_from_json(j, trace.header.boats)) trace.events.push_back(*e);
      } else if (type == "mission") {
        if (auto m = mission_record_from_json(j)) trace.mission.push_back(std::move(*m));
      } else if (type == "end") {
        trace.end = TraceEnd{j.at("tick").get<std::int64_t>(), j.at("t").get<double>(),
                             j.at("reason").get<std::string>()};
      } else {
        throw LoadError(SourceLocation{path, line_no, 1}, "unknown record type '" + type + "'");
      }
    } catch (const json::exception& e) {
      if (!complete) {
        trace.truncated = true;
        break;
      }
      throw LoadError(SourceLocation{path, line_no, 1},
                      std::string("malformed record: ") + e.what());
    }
  }
  if (!have_header) throw LoadError(SourceLocation{path, 0, 0}, "empty trace file");
  return trace;
}

Trace read_trace(const std::string& path) {
  auto text = read_file(path);
  if (!text) throw LoadError(SourceLocation{path, 0, 0}, "cannot read file");
  return parse_trace(*text, path);
}

}  // namespace flotilla::sim
