// libFuzzer target for the scenario loader (engine/world): any input gives diagnostics or a
// scenario, never a crash, a hang or an exception other than LoadError. The repository's worlds,
// models and grid files are builtin: files, and real files are out of reach. The same input is also
// parsed as a gridded current CSV (the one file format of a scenario that is not YAML). Leading
// lines of the form `--set key.path=value` are `flotilla run --set` overrides (world/
// scenario_overrides.h) applied to the scenario that follows them.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>

#include "engine/core/file_io.h"
#include "engine/world/grid_csv.h"
#include "engine/world/scenario_loader.h"
#include "engine/world/scenario_overrides.h"
#include "tests/fuzz/builtin_folders.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The worlds' includes, grid CSVs and boat models resolve against builtin:fuzz/worlds/input.yaml.
  static std::deque<std::string> texts;  // register_builtin_file keeps views: strings stay put
  flotilla::fuzz::register_builtin_folder("worlds", texts);
  flotilla::fuzz::register_builtin_folder("models", texts);
  flotilla::fuzz::register_builtin_folder("plans", texts);
  flotilla::set_builtin_files_only(true);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  flotilla::world::ScenarioOverrides overrides;
  std::size_t start = 0;
  constexpr std::string_view kSetPrefix = "--set ";
  while (input.compare(start, kSetPrefix.size(), kSetPrefix) == 0) {
    const std::size_t end = input.find('\n', start);
    const std::size_t stop = end == std::string::npos ? input.size() : end;
    overrides.add_assignment(
        input.substr(start + kSetPrefix.size(), stop - start - kSetPrefix.size()));
    start = end == std::string::npos ? input.size() : end + 1;
  }
  const std::string text = input.substr(start);
  try {
    const auto s =
        flotilla::world::load_scenario_text(text, "builtin:fuzz/worlds/input.yaml", overrides);
    (void)overrides.describe();
    for (const flotilla::Diagnostic& d : s.warnings) (void)d.format();
  } catch (const flotilla::LoadError& e) {
    for (const flotilla::Diagnostic& d : e.diagnostics()) (void)d.format();
  }
  flotilla::DiagnosticSink sink;
  (void)flotilla::world::parse_grid_csv(text, "fuzz.csv", sink);
  return 0;
}
