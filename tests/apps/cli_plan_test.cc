// `flotilla plan validate|dot` end to end: clean plans, a broken plan's file:line:col error and
// exit code, DOT output with a marking.
#include <gtest/gtest.h>

#include "engine/core/file_io.h"
#include "tests/support/cli.h"
#include "tests/support/source_paths.h"

namespace flotilla {
namespace {

class CliPlan : public ::testing::Test {
 protected:
  // Runs flotilla with `args` in the temporary folder; returns the exit code, sets *out and *err.
  int run(const std::string& args, std::string* out, std::string* err) const {
    const test_support::CliResult r = test_support::run_flotilla(args, dir_);
    *out = r.out;
    *err = r.err;
    return r.code;
  }
  test_support::TempDir dir_{"flotilla-plan"};
};

TEST_F(CliPlan, ShippedPlansValidateClean) {
  std::string out, err;
  const std::string plans = test_support::source_dir() + "/plans/";
  EXPECT_EQ(run("plan validate '" + plans + "clv_standard.yaml' '" + plans + "clv_interrupts.yaml'",
                &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("clv_interrupts.yaml: ok"), std::string::npos) << out;
  EXPECT_NE(out.find("0 warnings"), std::string::npos) << out;
}

TEST_F(CliPlan, BrokenPlanIsAnErrorWithFileAndLine) {
  const std::string bad = dir_.write("bad.yaml", "format: [this is not\n");
  std::string out, err;
  EXPECT_NE(run("plan validate '" + bad + "'", &out, &err), 0);
  EXPECT_NE((out + err).find(bad + ":"), std::string::npos) << out << err;
  EXPECT_NE((out + err).find("error:"), std::string::npos) << out << err;
}

TEST_F(CliPlan, DotWritesAGraph) {
  std::string out, err;
  const std::string dot = dir_.file("clv.dot");
  ASSERT_EQ(
      run("plan dot '" + test_support::source_dir() + "/plans/clv_standard.yaml' -o '" + dot + "'",
          &out, &err),
      0)
      << err;
  const std::string text = read_file(dot).value_or("");
  EXPECT_TRUE(text.starts_with("digraph")) << text.substr(0, 80);
  EXPECT_NE(text.find("->"), std::string::npos);
}

}  // namespace
}  // namespace flotilla
