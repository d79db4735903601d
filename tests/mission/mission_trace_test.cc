// A mission run's trace read back through the typed records: every event and mission line of the
// file is the encoding of what the reader made of it (nothing lost, nothing reinterpreted), and
// the run writes every mission record kind of the schema.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <sstream>

#include "engine/core/file_io.h"
#include "engine/sim/trace_json.h"
#include "engine/sim/trace_reader.h"
#include "engine/sim/trace_writer.h"
#include "tests/mission/mission_test_util.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

TEST(MissionTrace, EveryRecordReadsBackToItsOwnLine) {
  const test_support::TempDir dir("flotilla-mission-trace");
  const std::string path = dir.file("run.trace");
  {
    ScenarioRun run(testing::data_path("lake_incidents.yaml"));
    auto writer = std::make_unique<sim::TraceWriter>(path, run.simulation());
    run.add_observer(writer.get());
    writer->finish(run.simulation(), run.run_to_end().text());
  }
  const std::string text = read_file(path).value();
  const sim::Trace trace = sim::parse_trace(text, path);
  std::vector<std::string> events, mission;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find(R"("type":"event")") != std::string::npos) events.push_back(line);
    if (line.find(R"("type":"mission")") != std::string::npos) mission.push_back(line);
  }
  ASSERT_EQ(trace.events.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    const sim::SimEvent& e = trace.events[i];
    const std::string boat =
        e.boat >= 0 ? trace.header.boats[static_cast<std::size_t>(e.boat)].name : "";
    EXPECT_EQ(sim::sim_event_to_json(e, boat).dump(), events[i]);
  }
  ASSERT_EQ(trace.mission.size(), mission.size());
  std::set<sim::MissionRecordKind> kinds;
  for (std::size_t i = 0; i < mission.size(); ++i) {
    EXPECT_EQ(sim::mission_record_to_json(trace.mission[i]).dump(), mission[i]);
    kinds.insert(trace.mission[i].kind());
  }
  // Every kind but the five of the help queue (lake_incidents has none; their round trip is
  // tests/mission/help_queue_test.cc).
  EXPECT_EQ(kinds.size(), sim::kMissionRecordKinds - 5) << "lake_incidents writes every kind";
}

}  // namespace
}  // namespace flotilla::mission
