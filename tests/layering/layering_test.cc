// The layer rules of docs/architecture.md, enforced: every #include of every file of engine/ and
// render/ names a header of a library its own library may use (cmake/layers.txt, the table the
// build links by). The other tests show each kind of error the check reports.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/core/file_io.h"
#include "tests/layering/layer_check.h"
#include "tests/support/source_paths.h"

namespace flotilla::layering {
namespace {

const std::string kRoot = test_support::source_dir();
const std::string kTablePath = "cmake/layers.txt";

std::string all(const std::vector<std::string>& errors) {
  std::string out;
  for (const std::string& e : errors) out += e + "\n";
  return out;
}

LayerTable table_of(const std::string& text) {
  std::vector<std::string> errors;
  LayerTable t = parse_layer_table(text, "t.txt", errors);
  EXPECT_TRUE(errors.empty()) << all(errors);
  return t;
}

const char* kSmallTable =
    "# comment\n"
    "core   engine/core/                 : -\n"
    "spn    engine/spn/                  : core\n"
    "trace  engine/sim/trace_            : core\n"
    "sim    engine/sim/                  : core trace\n"
    "mission engine/mission/             : sim spn\n";

TEST(Layering, EveryIncludeOfTheTreeIsAllowed) {
  std::vector<std::string> errors;
  const LayerTable table =
      parse_layer_table(read_file(kRoot + "/" + kTablePath).value_or(""), kTablePath, errors);
  ASSERT_TRUE(errors.empty()) << all(errors);
  ASSERT_GE(table.layers.size(), 10u);
  std::map<std::string, std::string> files;
  std::vector<std::string> unowned;
  for (const char* top : {"engine", "render", "apps"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kRoot + "/" + top)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
      const std::string rel = std::filesystem::relative(entry.path(), kRoot).string();
      if (table.owner(rel) == nullptr && !rel.starts_with("apps/")) {
        unowned.push_back(rel + ": no layer of cmake/layers.txt");
      }
      files[rel] = read_file(entry.path().string()).value_or("");
    }
  }
  ASSERT_GT(files.size(), 100u);
  EXPECT_TRUE(unowned.empty()) << all(unowned);
  errors = check_includes(table, files, kTablePath);
  EXPECT_TRUE(errors.empty()) << all(errors);
}

// The product (the libraries and the CLI) never builds on benchmark or test code: apps/ used to
// include bench/sim/sim_cases.h.
TEST(Layering, ProductCodeMayNotIncludeBenchOrTests) {
  const LayerTable t = table_of(kSmallTable);
  const std::vector<std::string> errors =
      check_includes(t,
                     {{"apps/flotilla/cmd_bench.cc", "#include \"bench/sim/sim_cases.h\"\n"},
                      {"engine/spn/net.cc", "// x\n#include \"tests/support/temp_dir.h\"\n"},
                      {"tests/spn/net_test.cc", "#include \"tests/support/temp_dir.h\"\n"}},
                     "t.txt");
  EXPECT_EQ(all(errors),
            "apps/flotilla/cmd_bench.cc:1:1: error: product code may not include "
            "\"bench/sim/sim_cases.h\" (bench/ and tests/ are not part of the product: move what "
            "both need into a library)\n"
            "engine/spn/net.cc:2:1: error: product code may not include "
            "\"tests/support/temp_dir.h\" (bench/ and tests/ are not part of the product: move "
            "what both need into a library)\n");
}

TEST(Layering, AWrongIncludeIsReportedAtItsLine) {
  const LayerTable t = table_of(kSmallTable);
  const std::vector<std::string> errors = check_includes(
      t,
      {{"engine/spn/runtime.cc",
        "// x\n#include \"engine/core/rng.h\"\n  #include \"engine/sim/simulation.h\"\n"}},
      "t.txt");
  ASSERT_EQ(errors.size(), 1u) << all(errors);
  EXPECT_EQ(errors[0],
            "engine/spn/runtime.cc:3:3: error: 'spn' may not include \"engine/sim/simulation.h\" "
            "(layer 'sim'); 'spn' reaches only core, spn (t.txt)");
}

TEST(Layering, UsesAreTransitiveAndTheLongestPrefixOwnsAFile) {
  const LayerTable t = table_of(kSmallTable);
  EXPECT_EQ(t.owner("engine/sim/trace_format.h")->name, "trace");
  EXPECT_EQ(t.owner("engine/sim/simulation.h")->name, "sim");
  EXPECT_EQ(t.owner("apps/flotilla/main.cc"), nullptr);
  // mission reaches trace through sim; trace may not include sim (it is above it).
  const std::vector<std::string> errors = check_includes(
      t,
      {{"engine/mission/run.cc", "#include \"engine/sim/trace_format.h\"\n#include <vector>\n"},
       {"engine/sim/trace_format.h", "#include \"engine/sim/simulation.h\"\n"},
       {"engine/core/rng.h", "#include \"third_party/xoshiro.h\"\n"}},  // in no layer: not checked
      "t.txt");
  ASSERT_EQ(errors.size(), 1u) << all(errors);
  EXPECT_EQ(errors[0],
            "engine/sim/trace_format.h:1:1: error: 'trace' may not include "
            "\"engine/sim/simulation.h\" (layer 'sim'); 'trace' reaches only core, trace (t.txt)");
}

TEST(Layering, TableErrorsAreLocated) {
  std::vector<std::string> errors;
  parse_layer_table("core engine/core/ : -\nbroken line\nspn engine/spn/ : core sim\n", "t.txt",
                    errors);
  ASSERT_EQ(errors.size(), 2u) << all(errors);
  EXPECT_EQ(errors[0], "t.txt:2:1: error: expected 'name prefix... : uses...' (uses '-' for none)");
  EXPECT_EQ(errors[1],
            "t.txt:3:1: error: layer 'spn' uses 'sim', which is not a layer of the table");
}

}  // namespace
}  // namespace flotilla::layering
