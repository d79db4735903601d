// Q-table files: a round trip keeps every value bit for bit; another schema, another
// configuration, a wrong table count, an edited file and a non-table file are refused with
// messages that say why.
#include "engine/learning/q_table_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/core/diagnostics.h"
#include "tests/support/temp_dir.h"

namespace flotilla::learning {
namespace {

using ::testing::HasSubstr;

ObservationSchema schema() {
  return {"balking/oq", {{"type", 3}, {"tasks_left", 6}, {"queue_length", 11}}, {"join", "balk"}};
}
ConfigPairs config() {
  return {{"method", "oq"}, {"alpha", "0.1"}, {"service_rate_per_s", "0.27"}};
}

QTableFile sample() {
  QTableFile f{schema(), config(), {}};
  QTable dense(2, 198);
  dense.row(17)[0] = -3.7037037037037037;
  dense.row(197)[1] = 0.1 + 0.2;
  QTable keyed(2, 0);
  keyed.row(1'000'000'007)[1] = -29.5;
  f.tables.push_back(dense);
  f.tables.push_back(keyed);
  return f;
}

std::string load_error(const std::string& path, const ObservationSchema& s, const ConfigPairs& c,
                       std::size_t tables = 0) {
  try {
    load_q_tables(path, s, c, tables);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(QTableFile, RoundTripKeepsEveryValue) {
  test_support::TempDir dir("flotilla-qtable");
  const std::string path = dir.file("q.json");
  save_q_tables(path, sample());
  const QTableFile back = load_q_tables(path, schema(), config(), 2);
  ASSERT_EQ(back.tables.size(), 2u);
  EXPECT_EQ(back.tables[0].content_hash(), sample().tables[0].content_hash());
  EXPECT_EQ(back.tables[1].content_hash(), sample().tables[1].content_hash());
  EXPECT_EQ(back.tables[0].value(197, 1), 0.1 + 0.2);
}

TEST(QTableFile, RefusesAnotherSchema) {
  test_support::TempDir dir("flotilla-qtable");
  const std::string path = dir.file("q.json");
  save_q_tables(path, sample());
  ObservationSchema uq{"balking/uq", {{"type", 3}, {"tasks_left", 6}}, {"join", "balk"}};
  EXPECT_EQ(load_error(path, uq, config()),
            path +
                ": error: the Q-table's observation schema balking/oq <type:3, tasks_left:6, "
                "queue_length:11> is not the balking/uq <type:3, tasks_left:6> this run needs\n"
                "  hint: train a table for this method (flotilla learn balking --method ...)");
}

TEST(QTableFile, RefusesAnotherConfigurationNamingTheKeys) {
  test_support::TempDir dir("flotilla-qtable");
  const std::string path = dir.file("q.json");
  save_q_tables(path, sample());
  ConfigPairs other = config();
  other[2].second = "0.37";
  EXPECT_EQ(load_error(path, schema(), other),
            path +
                ": error: the Q-table was trained under another configuration: "
                "service_rate_per_s 0.27 (this run: 0.37)");
  EXPECT_THAT(load_error(path, schema(), config(), 5),
              HasSubstr("the file has 2 Q-tables; this run needs 5"));
}

TEST(QTableFile, RefusesEditedAndForeignFiles) {
  test_support::TempDir dir("flotilla-qtable");
  const std::string path = dir.file("q.json");
  save_q_tables(path, sample());
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  std::string edited = text.str();
  const auto at = edited.find("-29.5");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 5, "-19.5");
  const std::string edited_path = dir.write("edited.json", edited);
  EXPECT_THAT(load_error(edited_path, schema(), config()),
              HasSubstr("a table's hash does not match its rows"));
  const std::string foreign = dir.write("foreign.json", "{\"a\": 1}\n");
  EXPECT_EQ(load_error(foreign, schema(), config()),
            foreign + ": error: not a Q-table file (no \"format\": \"flotilla-q-table\")");
  const std::string broken = dir.write("broken.json", "{\"format\": ");
  EXPECT_THAT(load_error(broken, schema(), config()), HasSubstr("not a JSON Q-table file"));
  EXPECT_THAT(load_error(dir.file("missing.json"), schema(), config()),
              HasSubstr("cannot read the Q-table file"));
}

}  // namespace
}  // namespace flotilla::learning
