// File access shared by every loader: real files, and built-in files embedded in the binary
// (paths starting with "builtin:"), so the default scenario and boat models work from any folder.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace flotilla {

inline constexpr std::string_view kBuiltinPrefix = "builtin:";

// Registers an embedded file under "builtin:<relative_path>". Called by generated code.
void register_builtin_file(std::string relative_path, std::string_view bytes);

// With `on`, read_file and file_exists see only builtin: files (a real path reads as missing), so
// a fuzzed scenario's `include: /dev/zero` never touches the file system (tests/fuzz).
void set_builtin_files_only(bool on);

// The whole file, or nullopt when it does not exist or cannot be read.
std::optional<std::string> read_file(const std::string& path);
bool file_exists(const std::string& path);

// `relative` resolved against the folder of `base_file` (works for builtin: paths too).
// An absolute `relative` is returned as is.
std::string resolve_relative(const std::string& base_file, const std::string& relative);

// Extension of a path, lower case, without the dot ("OBJ" -> "obj").
std::string file_extension(const std::string& path);

}  // namespace flotilla
