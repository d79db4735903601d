// In-memory files for tests: text registered as `builtin:` files (as the CLI embeds worlds/,
// models/ and plans/), kept alive for the whole test binary.
#pragma once

#include <string>

namespace flotilla::test_support {

// Registers `text` as "builtin:test/<name>" and returns that path.
std::string add_builtin_file(const std::string& name, const std::string& text);

// Registers the source tree's file `rel` (e.g. "models/airboat/airboat.urdf") as "builtin:<rel>",
// as the CLI does; an unreadable file is registered empty.
void register_source_file(const std::string& rel);

}  // namespace flotilla::test_support
