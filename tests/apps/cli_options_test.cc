// The CLI's shared option parsers and its top-level guard (apps/flotilla/cli_options.h): seeds are
// whole numbers in [0, 2^64), and any exception that escapes a command is exit 1 "a bug".
#include "apps/flotilla/cli_options.h"

#include <gtest/gtest.h>

#include <new>
#include <sstream>
#include <stdexcept>

namespace flotilla::cli {
namespace {

TEST(CliOptions, SeedsAreWholeNumbersUpToTwoToTheSixtyFour) {
  std::string error;
  EXPECT_EQ(parse_seed("0", &error), 0u);
  EXPECT_EQ(parse_seed("18446744073709551615", &error), 18446744073709551615u);
  for (const char* bad : {"-5", "abc", "", "+5", "5.0", " 5", "18446744073709551616", "1e3"}) {
    error.clear();
    EXPECT_EQ(parse_seed(bad, &error), std::nullopt) << bad;
    EXPECT_EQ(error, std::string("--seed must be a whole number from 0 to 18446744073709551615, "
                                 "got '") +
                         bad + "'");
  }
}

TEST(CliOptions, AnEscapedExceptionIsReportedAsABugWithExitOne) {
  std::ostringstream err;
  EXPECT_EQ(run_guarded([]() -> int { throw std::bad_alloc(); }, err), 1);
  EXPECT_EQ(err.str(),
            "flotilla: internal error (a bug, please report it with the command line and its "
            "input files): out of memory (std::bad_alloc)\n");
  err.str("");
  EXPECT_EQ(run_guarded([]() -> int { throw std::logic_error("busy"); }, err), 1);
  EXPECT_EQ(err.str(),
            "flotilla: internal error (a bug, please report it with the command line and its "
            "input files): busy\n");
  err.str("");
  EXPECT_EQ(run_guarded([]() -> int { throw 42; }, err), 1);
  EXPECT_NE(err.str().find("an exception that is not a std::exception"), std::string::npos);
  err.str("");
  EXPECT_EQ(run_guarded([] { return 3; }, err), 3);
  EXPECT_EQ(err.str(), "");
}

TEST(CliOptions, ParseErrorsAreOneLineAndExitTwo) {
  CLI::App app;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  add_seed_option(app, seed, "seed");
  add_duration_option(app, duration, "duration");
  const char* argv[] = {"flotilla", "--duration", "0"};
  try {
    app.parse(3, const_cast<char**>(argv));
    FAIL() << "--duration 0 was accepted";
  } catch (const CLI::ParseError& e) {
    EXPECT_STREQ(e.what(), "--duration must be positive, got 0");
    testing::internal::CaptureStderr();
    EXPECT_EQ(report_parse_error(app, e), 2);
    EXPECT_EQ(testing::internal::GetCapturedStderr(),
              "flotilla: error: --duration must be positive, got 0 (see --help)\n");
  }
  const char* good[] = {"flotilla", "--duration", "1e7", "--seed", "7"};
  app.parse(5, const_cast<char**>(good));
  EXPECT_EQ(duration, 1e7);
  EXPECT_EQ(seed, 7u);
}

}  // namespace
}  // namespace flotilla::cli
