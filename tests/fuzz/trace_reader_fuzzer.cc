// libFuzzer target for the trace reader (engine/sim/trace_reader): any input gives a trace or a
// LoadError with file and line, never a crash or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/core/diagnostics.h"
#include "engine/sim/trace_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const flotilla::sim::Trace t = flotilla::sim::parse_trace(text, "fuzz.trace");
    (void)t;
  } catch (const flotilla::LoadError& e) {
    (void)e.what();
  }
  return 0;
}
