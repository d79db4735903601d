// libFuzzer target for the PNML importer: any input gives diagnostics or a net, never a crash; nets
// that import are explored with a small state limit.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/spn/pt_net.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  flotilla::DiagnosticSink sink;
  auto net = flotilla::spn::import_pnml(text, "fuzz.pnml", sink);
  for (const flotilla::Diagnostic& d : sink.diagnostics()) (void)d.format();
  if (net) (void)flotilla::spn::analyse(*net, 2000);
  return 0;
}
