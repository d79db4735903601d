// `flotilla net analyse` and `flotilla net philosophers` end to end: the 11 reference answers of
// ../shared/data/pnml/expected.csv exact through the CLI, all 21 nets read, located errors for
// PNML it cannot read, incomplete searches (exit 4), Ctrl-C printing what was found (exit 130).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/core/file_io.h"
#include "tests/support/cli.h"
#include "tests/support/source_paths.h"

namespace flotilla {
namespace {

// ../shared/data/pnml (FLOTILLA_SHARED_DIR in the environment overrides ../shared).
const std::string kDir = test_support::shared_path("data/pnml");

class CliNet : public ::testing::Test {
 protected:
  test_support::CliResult run(const std::string& args) const {
    return test_support::run_flotilla(args, dir_);
  }
  test_support::TempDir dir_{"flotilla-net"};
};

TEST_F(CliNet, ReferenceAnswersOfTheContestAreExact) {
  const auto csv = read_file(kDir + "/expected.csv");
  if (!csv) GTEST_SKIP() << kDir << "/expected.csv is missing (no ../shared next to the source)";
  std::stringstream in(*csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = test_support::split_csv_line(line);
  const std::vector<std::string> answers = {
      "STATES",   "RG_EDGES", "MAX_TOKEN_IN_PLACE", "MAX_TOKEN_PER_MARKING", "ReachabilityDeadlock",
      "Liveness", "OneSafe",  "QuasiLiveness",      "StableMarking"};
  int checked = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto row = test_support::split_csv_line(line);
    SCOPED_TRACE(row.at(0));
    const auto r = run("net analyse --json '" + kDir + "/" + row.at(0) + "/model.pnml'");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j.at("complete").get<bool>());
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (std::find(answers.begin(), answers.end(), header[c]) == answers.end()) continue;
      const nlohmann::json& v = j.at(header[c]);
      EXPECT_EQ(v.is_string() ? v.get<std::string>() : v.dump(), row.at(c)) << header[c];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 11);
}

TEST_F(CliNet, EveryShippedNetReads) {
  if (!std::filesystem::is_directory(kDir)) GTEST_SKIP() << kDir << " is missing (no ../shared)";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (!entry.is_directory()) continue;
    SCOPED_TRACE(entry.path().filename().string());
    const auto r = run("net analyse --max-states 500 '" + entry.path().string() + "/model.pnml'");
    EXPECT_TRUE(r.code == 0 || r.code == 4) << r.code << r.err;  // 4: more than 500 markings
    EXPECT_NE(r.out.find("STATES "), std::string::npos) << r.out;
    ++n;
  }
  EXPECT_EQ(n, 21);
}

TEST_F(CliNet, TextReportUsesTheContestsNames) {
  const std::string net = dir_.file("p3.pnml");
  ASSERT_EQ(run("net philosophers 3 -o '" + net + "'").code, 0);
  const auto r = run("net analyse '" + net + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Philosophers-PT-000003 (" + net + "): 15 places, 15 transitions\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\nSTATES 27\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nReachabilityDeadlock TRUE\nLiveness FALSE\nOneSafe TRUE\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" bytes/state)"), std::string::npos) << r.out;
}

TEST_F(CliNet, MaxStatesIsIncompleteNeverAnAnswer) {
  const std::string net = dir_.file("p8.pnml");
  ASSERT_EQ(run("net philosophers 8 -o '" + net + "'").code, 0);
  const auto text = run("net analyse --max-states 50 '" + net + "'");
  EXPECT_EQ(text.code, 4) << text.err;
  EXPECT_NE(text.out.find("INCOMPLETE: max_states (50) reached"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nSTATES >= 50\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nOneSafe UNKNOWN\n"), std::string::npos) << text.out;
  const auto json = run("net analyse --json --max-states 50 '" + net + "'");
  EXPECT_EQ(json.code, 4);
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_FALSE(j.at("complete").get<bool>());
  EXPECT_EQ(j.at("incomplete_reason"), "max_states");
  EXPECT_EQ(j.at("STATES"), "UNKNOWN");
  EXPECT_EQ(j.at("explored").at("states"), 50);
}

TEST_F(CliNet, StubbornSearchAnswersOnlyDeadlock) {
  const std::string net = dir_.file("p6.pnml");
  ASSERT_EQ(run("net philosophers 6 -o '" + net + "'").code, 0);
  const auto r = run("net analyse --stubborn --json '" + net + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("reduced").get<bool>());
  EXPECT_EQ(j.at("ReachabilityDeadlock"), "TRUE");
  EXPECT_FALSE(j.contains("Liveness"));
  EXPECT_LT(j.at("STATES").get<int>(), 729);
}

TEST_F(CliNet, HashCompactionIsLabelledAndAnswersOnlyWitnesses) {
  const std::string net = dir_.file("p6.pnml");
  ASSERT_EQ(run("net philosophers 6 -o '" + net + "'").code, 0);
  const auto text = run("net analyse --hash-compaction '" + net + "'");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("HASH COMPACTION: states with equal 63-bit hashes count as one"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("\nSTATES >= 729\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nReachabilityDeadlock TRUE\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\nOneSafe UNKNOWN\n"), std::string::npos) << text.out;
  const auto json = run("net analyse --hash-compaction --json '" + net + "'");
  ASSERT_EQ(json.code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_GT(j.at("hash_compaction").at("omission_bound").get<double>(), 0.0);
  EXPECT_EQ(j.at("STATES"), "UNKNOWN");
  EXPECT_EQ(j.at("explored").at("states"), 729);
  EXPECT_EQ(j.at("Liveness"), "FALSE");  // the deadlock found decides it
}

TEST_F(CliNet, UnreadablePnmlIsALocatedError) {
  const std::string coloured = dir_.write(
      "c.pnml",
      "<?xml version=\"1.0\"?>\n<pnml>\n  <net id=\"n\" "
      "type=\"http://www.pnml.org/version-2009/grammar/symmetricnet\">\n  </net>\n</pnml>\n");
  auto r = run("net analyse '" + coloured + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, coloured +
                       ":3:3: error: net type "
                       "'http://www.pnml.org/version-2009/grammar/symmetricnet' is not a P/T net: "
                       "only P/T nets (type ...ptnet) can be imported (coloured nets cannot)\n");
  const std::string sorts =
      dir_.write("s.pnml",
                 "<pnml><net id=\"n\" "
                 "type=\"http://www.pnml.org/version-2009/grammar/ptnet\"><page id=\"g\">\n"
                 "<place id=\"p\">\n  <type><text>Dot</text></type></place>\n"
                 "<transition id=\"t\"/><inhibitor id=\"x\"/>\n</page></net></pnml>\n");
  r = run("net analyse '" + sorts + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, sorts +
                       ":3:3: error: <type> belongs to a coloured (high-level) net: only P/T nets "
                       "can be imported\n" +
                       sorts + ":4:21: error: unknown PNML element <inhibitor> in <page>\n");
  r = run("net analyse '" + dir_.file("missing.pnml") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "flotilla: error: cannot read '" + dir_.file("missing.pnml") + "'\n");
}

TEST_F(CliNet, PhilosophersSizeIsChecked) {
  const auto r = run("net philosophers 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("flotilla: error:"), std::string::npos) << r.err;
}

TEST_F(CliNet, CtrlCPrintsWhatWasFoundSoFar) {
  // 3^15 = 14 million markings: far more than the search reaches before the signal.
  const std::string net = dir_.file("p15.pnml");
  ASSERT_EQ(run("net philosophers 15 -o '" + net + "'").code, 0);
  const std::string out = dir_.file("out.txt"), err = dir_.file("err.txt");
  std::vector<std::string> words = {test_support::flotilla_binary(), "net", "analyse", "--progress",
                                    net};
  std::vector<char*> argv;
  argv.reserve(words.size() + 1);
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(out_fd, STDOUT_FILENO);
    dup2(err_fd, STDERR_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  ::close(out_fd);
  ::close(err_fd);
  // Wait for the first progress line (the search is under way), at most 60 s.
  for (int i = 0; i < 2400 && read_file(err).value_or("").find("states ") == std::string::npos;
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string text = read_file(out).value_or("");
  EXPECT_NE(text.find("INCOMPLETE: interrupted"), std::string::npos) << text;
  EXPECT_NE(text.find("\nSTATES >= "), std::string::npos) << text;
  EXPECT_NE(text.find("\nOneSafe UNKNOWN\n"), std::string::npos) << text;  // 1-safe so far only
}

}  // namespace
}  // namespace flotilla
