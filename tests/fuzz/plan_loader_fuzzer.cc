// libFuzzer target for the plan loader: any input must give diagnostics or a plan, never a crash;
// plans that load are also started and run briefly (proxies join, events arrive, time passes).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "engine/core/file_io.h"
#include "engine/spn/plan_loader.h"
#include "engine/spn/runtime.h"

namespace {

std::shared_ptr<const flotilla::spn::EventCatalogue> catalogue() {
  static auto c = std::make_shared<const flotilla::spn::EventCatalogue>(
      flotilla::spn::EventCatalogue::standard());
  return c;
}

// Only builtin: files can be included, so a fuzzed path never reaches the real file system.
std::optional<std::string> builtin_only(const std::string& path) {
  if (path.rfind("builtin:", 0) != 0) return std::nullopt;
  return flotilla::read_file(path);
}

void run_briefly(const std::shared_ptr<const flotilla::spn::PlanLibrary>& lib) {
  using namespace flotilla::spn;
  RuntimeOptions options;
  options.max_firings_per_cascade = 2000;
  Runtime rt(lib, options);
  OutputId last = 0;
  rt.on_output("OperatorSelectBoatList", [&](const OutputEvent& e) { last = e.id; });
  rt.add_proxy("b0");
  const InstanceId m = rt.start();
  rt.add_proxy("b1");
  for (const char* cls : {"OperatorSelectsBoatList", "CheckReturn", "ProxyPathCompleted",
                          "TimerExpired", "EndInterruptReceived"}) {
    InputEvent e;
    e.class_name = cls;
    e.cause = last;
    e.relevant_proxies = {0, 1};
    rt.post(e);
    e.cause = 0;
    rt.post(e);
  }
  rt.advance_to(100.0);
  rt.soft_restart(m);
  rt.advance_to(200.0);
  (void)rt.records_jsonl();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The repository's sub-mission plans, so seeds like clv_interrupts.yaml find their includes.
  static std::vector<std::string> texts;
  const std::filesystem::path plans = std::filesystem::path(FLOTILLA_SOURCE_DIR) / "plans";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(plans, ec)) {
    if (entry.path().extension() != ".yaml") continue;
    if (auto text = flotilla::read_file(entry.path().string())) texts.push_back(*text);
  }
  std::size_t i = 0;
  for (const auto& entry : std::filesystem::directory_iterator(plans, ec)) {
    if (entry.path().extension() != ".yaml" || i >= texts.size()) continue;
    flotilla::register_builtin_file("fuzz/" + entry.path().filename().string(), texts[i++]);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  flotilla::DiagnosticSink sink;
  flotilla::spn::LoadOptions options;
  options.read_file = builtin_only;
  auto lib =
      flotilla::spn::load_plan_text(text, "builtin:fuzz/input.yaml", catalogue(), sink, options);
  for (const flotilla::Diagnostic& d : sink.diagnostics()) (void)d.format();
  if (lib) run_briefly(lib);
  return 0;
}
