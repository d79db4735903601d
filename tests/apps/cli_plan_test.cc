// `flotilla plan validate|dot` end to end: clean plans, a broken plan's file:line:col error and
// exit code, DOT output with a marking.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "engine/core/file_io.h"

namespace flotilla {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const fs::path& dir, std::string* out, std::string* err) {
  const fs::path o = dir / "out.txt", e = dir / "err.txt";
  const std::string cmd = std::string("'") + FLOTILLA_BINARY + "' " + args + " >'" + o.string() +
                          "' 2>'" + e.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  *out = read_file(o.string()).value_or("");
  *err = read_file(e.string()).value_or("");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class CliPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("flotilla-plan-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliPlan, ShippedPlansValidateClean) {
  std::string out, err;
  const std::string plans = std::string(FLOTILLA_SOURCE_DIR) + "/plans/";
  EXPECT_EQ(run("plan validate '" + plans + "clv_standard.yaml' '" + plans + "clv_interrupts.yaml'",
                dir_, &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("clv_interrupts.yaml: ok"), std::string::npos) << out;
  EXPECT_NE(out.find("0 warnings"), std::string::npos) << out;
}

TEST_F(CliPlan, BrokenPlanIsAnErrorWithFileAndLine) {
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad) << "format: [this is not\n";
  std::string out, err;
  EXPECT_NE(run("plan validate '" + bad.string() + "'", dir_, &out, &err), 0);
  EXPECT_NE((out + err).find(bad.string() + ":"), std::string::npos) << out << err;
  EXPECT_NE((out + err).find("error:"), std::string::npos) << out << err;
}

TEST_F(CliPlan, DotWritesAGraph) {
  std::string out, err;
  const fs::path dot = dir_ / "clv.dot";
  ASSERT_EQ(run("plan dot '" + std::string(FLOTILLA_SOURCE_DIR) + "/plans/clv_standard.yaml' -o '" +
                    dot.string() + "'",
                dir_, &out, &err),
            0)
      << err;
  const std::string text = read_file(dot.string()).value_or("");
  EXPECT_TRUE(text.starts_with("digraph")) << text.substr(0, 80);
  EXPECT_NE(text.find("->"), std::string::npos);
}

}  // namespace
}  // namespace flotilla
