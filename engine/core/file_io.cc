// Reading real and built-in files.
#include "engine/core/file_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace flotilla {
namespace {

std::map<std::string, std::string_view>& builtin_files() {
  static std::map<std::string, std::string_view> files;
  return files;
}

bool is_builtin(const std::string& path) {
  return path.starts_with(kBuiltinPrefix);
}

bool g_builtin_only = false;

// Lexically normalises "a/b/../c" for builtin paths (no filesystem access).
std::string normalise(const std::string& path) {
  return std::filesystem::path(path).lexically_normal().generic_string();
}

}  // namespace

void register_builtin_file(std::string relative_path, std::string_view bytes) {
  builtin_files()[std::string(kBuiltinPrefix) + normalise(relative_path)] = bytes;
}

void set_builtin_files_only(bool on) {
  g_builtin_only = on;
}

std::optional<std::string> read_file(const std::string& path) {
  if (is_builtin(path)) {
    const std::string key =
        std::string(kBuiltinPrefix) + normalise(path.substr(kBuiltinPrefix.size()));
    auto it = builtin_files().find(key);
    if (it == builtin_files().end()) return std::nullopt;
    return std::string(it->second);
  }
  if (g_builtin_only) return std::nullopt;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ss.str();
}

bool file_exists(const std::string& path) {
  if (is_builtin(path)) return read_file(path).has_value();
  if (g_builtin_only) return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string resolve_relative(const std::string& base_file, const std::string& relative) {
  if (relative.starts_with(kBuiltinPrefix)) return relative;
  if (!relative.empty() && relative.front() == '/') return relative;
  if (is_builtin(base_file)) {
    const std::string rest = base_file.substr(kBuiltinPrefix.size());
    const auto parent = std::filesystem::path(rest).parent_path();
    return std::string(kBuiltinPrefix) + normalise((parent / relative).generic_string());
  }
  const auto parent = std::filesystem::path(base_file).parent_path();
  return (parent / relative).lexically_normal().generic_string();
}

std::string file_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace flotilla
