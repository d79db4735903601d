// libFuzzer target for the experiment-file loader (engine/experiment/experiment_loader): any input
// gives an experiment or LoadError's diagnostics, never a crash, a hang or another exception. The
// repository's experiments/ and tests/experiment/data/ are builtin: files (the scenarios and thesis
// values an experiment names resolve among them); real files are out of reach.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>

#include "engine/core/file_io.h"
#include "engine/experiment/experiment_loader.h"

namespace {

// Registers every file under `folder` of the repository as builtin:fuzz/<folder>/<name>.
void register_folder(const std::string& folder, std::deque<std::string>& texts) {
  const std::filesystem::path root = std::filesystem::path(FLOTILLA_SOURCE_DIR);
  std::error_code ec;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root / folder, ec)) {
    if (!entry.is_regular_file() || entry.file_size() > (1 << 20)) continue;
    auto text = flotilla::read_file(entry.path().string());
    if (!text) continue;
    texts.push_back(std::move(*text));
    const std::string rel = std::filesystem::relative(entry.path(), root).generic_string();
    flotilla::register_builtin_file("fuzz/" + rel, texts.back());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static std::deque<std::string> texts;  // register_builtin_file keeps views: strings stay put
  register_folder("experiments", texts);
  register_folder("tests/experiment/data", texts);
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
