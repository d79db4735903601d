// Options shared by the subcommands (--seed, --duration) with one parser each, and the CLI's one
// rule for errors: a bad option is one line on stderr and exit code 2 (README, "Exit codes").
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace flotilla::cli {

// "--seed SEED": a whole number from 0 to 2^64 - 1 (no sign, no fraction).
CLI::Option* add_seed_option(CLI::App& sub, std::optional<std::uint64_t>& seed,
                             const std::string& help);
// "--duration SECONDS": simulated seconds in (0, 1e7] (engine/world/sim_limits.h).
CLI::Option* add_duration_option(CLI::App& sub, std::optional<double>& duration_s,
                                 const std::string& help);

// The seed written in `text`, or nullopt with the message in *error.
std::optional<std::uint64_t> parse_seed(const std::string& text, std::string* error);

// Prints a command-line error as one line ("flotilla: error: ...") and returns its exit code: 2
// (0 after printing --help or --version).
int report_parse_error(CLI::App& app, const CLI::ParseError& e);

// Runs `body` (the whole of main) and turns any exception that escapes it into exit code 1 with
// "flotilla: internal error (a bug, please report it ...): <what>" on `err`: no std::bad_alloc or
// other exception ever reaches the user as an abort.
int run_guarded(const std::function<int()>& body, std::ostream& err);

}  // namespace flotilla::cli
