// `flotilla net analyse NET.pnml` (the state space of a P/T net: the Model Checking Contest's
// examinations, memory per state, optional stubborn-set reduction; Ctrl-C prints what was found)
// and `flotilla net philosophers N` (writes the contest's dining-philosophers net of size N).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/flotilla/command_registry.h"
#include "engine/core/file_io.h"
#include "engine/spn/pt_generators.h"
#include "engine/spn/pt_net.h"

namespace flotilla::cli {
namespace {

// Exit status of `net analyse` when --max-states stopped the search (README, "P/T nets").
constexpr int kIncomplete = 4;

struct AnalyseOptions {
  std::string path;
  std::uint64_t max_states = 100'000'000;
  bool json = false;
  bool stubborn = false;
  bool hash_compaction = false;
  bool progress = false;
  bool no_liveness = false;
};

std::string mega(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(v < 10e6 ? 2 : 1) << v / 1e6 << " M";
  return s.str();
}

std::string mib(std::uint64_t bytes) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << static_cast<double>(bytes) / (1024.0 * 1024.0)
    << " MiB";
  return s.str();
}

// A line on stderr every half second: in place on a terminal, one line each otherwise.
class ProgressLine {
 public:
  explicit ProgressLine(bool asked)
      : terminal_(isatty(STDERR_FILENO) != 0), on_(asked || terminal_) {}
  void update(const spn::PtProgress& p) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    std::cerr << (terminal_ ? "\r\033[K" : "") << "states " << mega(static_cast<double>(p.states))
              << " (" << mega(static_cast<double>(p.states - p.explored)) << " queued), "
              << mega(static_cast<double>(p.states) / std::max(s, 1e-9)) << "states/s, "
              << mib(p.store_bytes) << (terminal_ ? "" : "\n") << std::flush;
    drawn_ = true;
  }
  void finish() {
    if (drawn_ && terminal_) std::cerr << "\r\033[K" << std::flush;
    drawn_ = false;
  }

 private:
  bool terminal_;
  bool on_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

std::string why_incomplete(const spn::PtAnalysis& a, std::uint64_t max_states) {
  if (a.complete) return "";
  if (a.interrupted) return "interrupted";
  if (a.states >= max_states) return "max_states";
  return "token_overflow";  // a place went past 2^31 - 1 tokens
}

void print_text(const spn::PtNet& net, const AnalyseOptions& o, const spn::PtAnalysis& a,
                double seconds) {
  const spn::PtContestAnswers c = spn::contest_answers(a);
  std::cout << net.name << " (" << o.path << "): " << net.places.size() << " places, "
            << net.transitions.size() << " transitions\n";
  const std::string why = why_incomplete(a, o.max_states);
  if (!why.empty()) {
    std::cout << "INCOMPLETE: " << why
              << (why == "max_states" ? " (" + std::to_string(o.max_states) + ") reached" : "")
              << "; counts are of the part explored, UNKNOWN is no answer\n";
  }
  if (a.reduced) std::cout << "stubborn-set reduction: the reduced graph's states and edges\n";
  if (a.hash_compaction) {
    std::cout << "HASH COMPACTION: states with equal 63-bit hashes count as one (P(a state was "
                 "missed) <= "
              << std::setprecision(2) << std::scientific << a.omission_bound << std::defaultfloat
              << "); counts are lower bounds, UNKNOWN is no answer\n";
  }
  const std::string at_least = a.complete && !a.hash_compaction ? "" : ">= ";
  std::cout << "STATES " << at_least << a.states << "\n"
            << "RG_EDGES " << at_least << a.edges << "\n";
  if (!a.reduced) {
    std::cout << "MAX_TOKEN_IN_PLACE " << at_least << a.max_tokens_in_place << "\n"
              << "MAX_TOKEN_PER_MARKING " << at_least << a.max_tokens_per_marking << "\n";
  }
  std::cout << "ReachabilityDeadlock " << spn::verdict_name(c.deadlock) << "\n";
  if (!a.reduced) {
    std::cout << "Liveness " << spn::verdict_name(c.liveness) << "\n"
              << "OneSafe " << spn::verdict_name(c.one_safe) << "\n"
              << "QuasiLiveness " << spn::verdict_name(c.quasi_liveness) << "\n"
              << "StableMarking " << spn::verdict_name(c.stable_marking) << "\n";
  }
  const double per_state =
      a.states ? static_cast<double>(a.store_bytes) / static_cast<double>(a.states) : 0.0;
  std::cout << std::fixed << std::setprecision(1) << "store: " << a.state_bytes
            << " bytes per packed marking, " << mib(a.store_bytes) << " held (" << per_state
            << " bytes/state), " << a.repacks << " re-packs";
  if (a.liveness_bytes) std::cout << "; liveness pass " << mib(a.liveness_bytes);
  std::cout << "\n"
            << std::setprecision(3) << "time: " << seconds << " s, "
            << mega(static_cast<double>(a.states) / std::max(seconds, 1e-9)) << "states/s\n";
}

void print_json(const spn::PtNet& net, const AnalyseOptions& o, const spn::PtAnalysis& a,
                double seconds) {
  const spn::PtContestAnswers c = spn::contest_answers(a);
  nlohmann::ordered_json j;
  j["net"] = net.name;
  j["file"] = o.path;
  j["places"] = net.places.size();
  j["transitions"] = net.transitions.size();
  j["complete"] = a.complete;
  const std::string why = why_incomplete(a, o.max_states);
  j["incomplete_reason"] = why.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(why);
  j["reduced"] = a.reduced;
  j["hash_compaction"] = a.hash_compaction
                             ? nlohmann::ordered_json({{"omission_bound", a.omission_bound}})
                             : nlohmann::ordered_json();
  auto count = [&](auto v) {
    return a.complete && !a.hash_compaction ? nlohmann::ordered_json(v)
                                            : nlohmann::ordered_json("UNKNOWN");
  };
  j["STATES"] = count(a.states);
  j["RG_EDGES"] = count(a.edges);
  if (!a.reduced) {
    j["MAX_TOKEN_IN_PLACE"] = count(a.max_tokens_in_place);
    j["MAX_TOKEN_PER_MARKING"] = count(a.max_tokens_per_marking);
  }
  j["ReachabilityDeadlock"] = spn::verdict_name(c.deadlock);
  if (!a.reduced) {
    j["Liveness"] = spn::verdict_name(c.liveness);
    j["OneSafe"] = spn::verdict_name(c.one_safe);
    j["QuasiLiveness"] = spn::verdict_name(c.quasi_liveness);
    j["StableMarking"] = spn::verdict_name(c.stable_marking);
  }
  j["explored"] = {{"states", a.states},
                   {"edges", a.edges},
                   {"max_token_in_place", a.max_tokens_in_place},
                   {"max_token_per_marking", a.max_tokens_per_marking}};
  j["store"] = {
      {"state_bytes", a.state_bytes},
      {"bytes", a.store_bytes},
      {"bytes_per_state",
       a.states ? static_cast<double>(a.store_bytes) / static_cast<double>(a.states) : 0.0},
      {"repacks", a.repacks},
      {"liveness_bytes", a.liveness_bytes}};
  j["wall_time_s"] = seconds;
  std::cout << j.dump(2) << "\n";
}

int analyse(const AnalyseOptions& o) {
  const auto text = read_file(o.path);
  if (!text) {
    report_error("cannot read '" + o.path + "'");
    return exit_status::kBadInput;
  }
  DiagnosticSink sink;
  const auto net = spn::import_pnml(*text, o.path, sink);
  for (const Diagnostic& d : sink.diagnostics()) std::cerr << d.format() << "\n";
  if (!net) return exit_status::kBadInput;
  StopFlag stop;
  ScopedSigintStop ctrl_c(stop);
  ProgressLine line(o.progress);
  spn::PtSearchOptions search;
  search.max_states = o.max_states;
  search.stubborn = o.stubborn;
  search.hash_compaction = o.hash_compaction;
  search.liveness = !o.no_liveness;
  search.stop = &stop;
  search.progress = [&line](const spn::PtProgress& p) { line.update(p); };
  const auto start = std::chrono::steady_clock::now();
  const spn::PtAnalysis a = spn::analyse(*net, search);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  line.finish();
  if (o.json) {
    print_json(*net, o, a, seconds);
  } else {
    print_text(*net, o, a, seconds);
  }
  if (a.interrupted) return exit_status::kInterrupted;
  return a.complete ? exit_status::kOk : kIncomplete;
}

int philosophers(int n, const std::string& output) {
  const std::string pnml = spn::write_pnml(spn::dining_philosophers(n));
  if (output.empty()) {
    std::cout << pnml;
    return exit_status::kOk;
  }
  std::ofstream out(output, std::ios::binary);
  out << pnml;
  out.close();
  if (!out) {
    report_error("cannot write '" + output + "'");
    return exit_status::kBadInput;
  }
  return exit_status::kOk;
}

CommandRegistration reg(35, [](CLI::App& app) {
  auto* net = app.add_subcommand("net", "Analyse Place/Transition nets (PNML) and generate them");
  net->require_subcommand(1);

  auto* an = net->add_subcommand(
      "analyse", "State space of a P/T net: the Model Checking Contest's examinations");
  auto o = std::make_shared<AnalyseOptions>();
  an->add_option("NET", o->path, "the net (PNML, net type ptnet)")->required();
  an->add_option("--max-states", o->max_states,
                 "stop after storing this many markings (reported as incomplete, exit 4)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4'000'000'000}));
  an->add_flag("--json", o->json, "print the results as JSON");
  an->add_flag("--stubborn", o->stubborn,
               "deadlock-preserving stubborn-set reduction: only ReachabilityDeadlock");
  an->add_flag("--hash-compaction", o->hash_compaction,
               "keep 64-bit hashes, not markings: faster, but states may be missed (probability "
               "printed; only what the states found prove is answered)");
  an->add_flag("--progress", o->progress,
               "a progress line on stderr even when it is not a terminal");
  an->add_flag("--no-liveness", o->no_liveness,
               "skip the second pass that decides Liveness (UNKNOWN unless a deadlock decides it)");
  an->callback([o] { set_exit_code(analyse(*o)); });

  auto* ph = net->add_subcommand(
      "philosophers", "Write the contest's dining-philosophers net (3^N markings) as PNML");
  auto n = std::make_shared<int>(0);
  auto output = std::make_shared<std::string>();
  ph->add_option("N", *n, "philosophers (2 to 100000)")->required()->check(CLI::Range(2, 100'000));
  ph->add_option("-o,--output", *output, "output file (default: standard output)");
  ph->callback([n, output] { set_exit_code(philosophers(*n, *output)); });
});

}  // namespace
}  // namespace flotilla::cli
