// libFuzzer target for the experiment-file loader (engine/experiment/experiment_loader): any input
// gives an experiment or LoadError's diagnostics, never a crash, a hang or another exception. The
// repository's experiments/ and tests/experiment/data/ are builtin: files (the scenarios and thesis
// values an experiment names resolve among them); real files are out of reach.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "engine/core/file_io.h"
#include "engine/experiment/experiment_loader.h"
#include "tests/fuzz/builtin_folders.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static std::deque<std::string> texts;  // register_builtin_file keeps views: strings stay put
  flotilla::fuzz::register_builtin_folder("experiments", texts);
  flotilla::fuzz::register_builtin_folder("tests/experiment/data", texts);
  flotilla::set_builtin_files_only(true);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto spec =
        flotilla::experiment::load_experiment_text(text, "builtin:fuzz/experiments/input.yaml");
    (void)spec.fingerprint;
  } catch (const flotilla::LoadError& e) {
    for (const flotilla::Diagnostic& d : e.diagnostics()) (void)d.format();
  }
  return 0;
}
