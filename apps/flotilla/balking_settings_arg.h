// The `--config FILE` of the balking commands (learn balking, experiment balking): the built-in
// settings, or the file's, with its located errors printed and the command named on failure.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include "apps/flotilla/command_registry.h"
#include "engine/core/diagnostics.h"
#include "engine/queueing/learners/balking_config.h"

namespace flotilla::cli {

// The settings of `path` (the built-in ones when it is empty); nullopt after reporting the
// file's errors as `<command>: the config cannot be used`.
inline std::optional<queueing::BalkingSettings> balking_settings_or_report(
    const std::string& path, const std::string& command) {
  try {
    return path.empty() ? queueing::default_balking_settings()
                        : queueing::load_balking_settings(path);
  } catch (const LoadError& e) {
    for (const Diagnostic& d : e.diagnostics()) std::cerr << d.format() << "\n";
    report_error(command + ": the config cannot be used: fix the errors above");
    return std::nullopt;
  }
}

}  // namespace flotilla::cli
