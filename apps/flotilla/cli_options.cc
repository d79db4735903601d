// The shared --seed and --duration options and the one-line report of command-line errors.
#include "apps/flotilla/cli_options.h"

#include <charconv>
#include <cstdlib>
#include <limits>
#include <new>

#include "apps/flotilla/command_registry.h"
#include "engine/world/sim_limits.h"

namespace flotilla::cli {

std::optional<std::uint64_t> parse_seed(const std::string& text, std::string* error) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (digits && ec == std::errc() && ptr == end) return value;
  *error = "--seed must be a whole number from 0 to " +
           std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'";
  return std::nullopt;
}

CLI::Option* add_seed_option(CLI::App& sub, std::optional<std::uint64_t>& seed,
                             const std::string& help) {
  return sub
      .add_option_function<std::string>(
          "--seed",
          [&seed](const std::string& text) {
            std::string error;
            seed = parse_seed(text, &error);
            if (!seed) throw CLI::ValidationError(error);
          },
          help)
      ->type_name("SEED");
}

CLI::Option* add_duration_option(CLI::App& sub, std::optional<double>& duration_s,
                                 const std::string& help) {
  return sub
      .add_option_function<std::string>(
          "--duration",
          [&duration_s](const std::string& text) {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size()) {
              throw CLI::ValidationError("--duration must be a number of seconds, got '" + text +
                                         "'");
            }
            const std::string problem = world::duration_override_problem(v);
            if (!problem.empty()) throw CLI::ValidationError(problem);
            duration_s = v;
          },
          help)
      ->type_name("SECONDS");
}

int report_parse_error(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    return app.exit(e);  // --help, --version: printed, exit 0
  }
  std::string message = e.what();
  for (char& c : message) {
    if (c == '\n') c = ' ';
  }
  report_error(message + " (see --help)");
  return 2;
}

namespace {

int internal_error(std::ostream& err, const std::string& what) {
  err << "flotilla: internal error (a bug, please report it with the command line and its input "
         "files): "
      << what << "\n";
  return 1;
}

}  // namespace

int run_guarded(const std::function<int()>& body, std::ostream& err) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return internal_error(err, "out of memory (std::bad_alloc)");
  } catch (const std::exception& e) {
    return internal_error(err, e.what());
  } catch (...) {
    return internal_error(err, "an exception that is not a std::exception");
  }
}

}  // namespace flotilla::cli
