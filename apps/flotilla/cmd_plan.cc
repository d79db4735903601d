// `flotilla plan validate PLAN...` and `flotilla plan dot PLAN [-o FILE] [--marking PLACE=TOKENS]`:
// check plan files (errors and warnings with file:line:col) and draw them with Graphviz; `plan
// verify`, `plan export --pnml` and `plan replay` (cmd_plan_verify.cc) verify them.
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "apps/flotilla/cmd_plan_verify.h"
#include "apps/flotilla/command_registry.h"
#include "engine/spn/dot_export.h"
#include "engine/spn/plan_loader.h"

namespace flotilla::cli {
namespace {

std::shared_ptr<const spn::EventCatalogue> catalogue() {
  static auto c = std::make_shared<const spn::EventCatalogue>(spn::EventCatalogue::standard());
  return c;
}

void print_diagnostics(const DiagnosticSink& sink) {
  for (const Diagnostic& d : sink.diagnostics()) std::cerr << d.format() << "\n";
}

int validate(const std::vector<std::string>& plans) {
  int failed = 0;
  for (const std::string& path : plans) {
    DiagnosticSink sink;
    auto lib = spn::load_plan(path, catalogue(), sink);
    print_diagnostics(sink);
    std::size_t warnings = 0;
    for (const Diagnostic& d : sink.diagnostics()) warnings += d.severity == Severity::kWarning;
    if (!lib) {
      ++failed;
      continue;
    }
    std::cout << path << ": ok (" << lib->root().places.size() << " places, "
              << lib->root().transitions.size() << " transitions, " << lib->plans.size() - 1
              << " sub-mission plans, " << warnings << " warnings)\n";
  }
  return failed;
}

// "start=G,boat0,boat1" -> tokens of place "start"; G*3 is three generic tokens.
bool parse_marking(const std::vector<std::string>& specs, const spn::PlanModel& plan,
                   spn::DotMarking& marking) {
  std::map<std::string, int> colours;
  for (const std::string& spec : specs) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos) {
      report_error("--marking '" + spec +
                   "' must look like PLACE=TOKEN,TOKEN (e.g. start=G,boat0)");
      return false;
    }
    const int place = plan.find_place(spec.substr(0, eq));
    if (place < 0) {
      report_error("--marking: plan '" + plan.name + "' has no place '" + spec.substr(0, eq) + "'");
      return false;
    }
    std::stringstream in(spec.substr(eq + 1));
    std::string item;
    while (std::getline(in, item, ',')) {
      if (item.empty()) continue;
      int count = 1;
      const auto star = item.find('*');
      if (star != std::string::npos) {
        try {
          count = std::stoi(item.substr(star + 1));
        } catch (const std::exception&) {
          count = -1;
        }
        if (count < 1 || count > 1000) {
          report_error("--marking: bad count in '" + item + "'");
          return false;
        }
        item = item.substr(0, star);
      }
      spn::DotToken t;
      t.label = item;
      if (item != "G") {
        auto [it, fresh] = colours.emplace(item, static_cast<int>(colours.size()));
        t.colour = it->second;
      }
      for (int i = 0; i < count; ++i) marking[place].push_back(t);
    }
  }
  return true;
}

int dot(const std::string& path, const std::string& output, const std::vector<std::string>& marks) {
  DiagnosticSink sink;
  auto lib = spn::load_plan(path, catalogue(), sink);
  if (!lib) {
    print_diagnostics(sink);
    return 1;
  }
  spn::DotMarking marking;
  if (!parse_marking(marks, lib->root(), marking)) return 2;
  const std::string text = spn::to_dot(*lib, 0, marks.empty() ? nullptr : &marking);
  if (output.empty() || output == "-") {
    std::cout << text;
    return 0;
  }
  std::ofstream out(output, std::ios::binary);
  out << text;
  if (!out) {
    report_error("cannot write '" + output + "'");
    return 1;
  }
  return 0;
}

CommandRegistration reg(30, [](CLI::App& app) {
  auto* plan = app.add_subcommand("plan", "Check and draw SPN plan files");
  plan->require_subcommand(1);

  auto* val = plan->add_subcommand("validate", "Load plans and report errors and warnings");
  auto plans = std::make_shared<std::vector<std::string>>();
  val->add_option("PLAN", *plans, "plan files (YAML)")->required();
  val->callback([plans] {
    if (validate(*plans) != 0) set_exit_code(1);
  });

  auto* d = plan->add_subcommand("dot", "Write a plan as Graphviz DOT");
  auto path = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto marks = std::make_shared<std::vector<std::string>>();
  d->add_option("PLAN", *path, "plan file (YAML)")->required();
  d->add_option("-o,--output", *output, "output file (default: standard output)");
  d->add_option("--marking", *marks,
                "tokens to draw: PLACE=TOKEN,... (G = generic, G*3 = three, other names = boats)");
  d->callback([path, output, marks] {
    const int rc = dot(*path, *output, *marks);
    if (rc != 0) set_exit_code(rc);
  });

  auto* ver = plan->add_subcommand(
      "verify", "Explore the plan's state space and check minimal, effective, bounded, ...");
  auto va = std::make_shared<PlanVerifyArgs>();
  ver->add_option("PLAN", va->plan, "plan file (YAML)")->required();
  ver->add_option("--boats", va->options.boats, "team size K (boats boat0..)")
      ->check(CLI::Range(1, 6))
      ->capture_default_str();
  ver->add_option("--locations", va->options.locations,
                  "locations the operator creates (a variable value: abstracted)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  ver->add_option("--max-states", va->options.max_states, "stop exploring after N states")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100'000'000}))
      ->capture_default_str();
  ver->add_option("--token-bound", va->options.token_bound,
                  "more tokens than this in one place counts as unbounded")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  ver->add_option("--without-event", va->options.without_events,
                  "an input class the environment never sends (an assumption; repeatable)");
  ver->add_flag("--json", va->json, "verdicts as JSON");
  ver->add_option("--out", va->out_dir,
                  "write PROPERTY.json (replayable) and PROPERTY.dot per failed property here");
  ver->callback([va] {
    const int rc = plan_verify(*va);
    if (rc != 0) set_exit_code(rc);
  });

  auto* ex = plan->add_subcommand("export", "Write a plan in another format");
  auto ex_path = std::make_shared<std::string>();
  auto ex_out = std::make_shared<std::string>();
  auto ex_pnml = std::make_shared<bool>(false);
  ex->add_option("PLAN", *ex_path, "plan file (YAML)")->required();
  ex->add_flag("--pnml", *ex_pnml, "PNML P/T net (ISO/IEC 15909-2), for plans that fit one")
      ->required();
  ex->add_option("-o,--output", *ex_out, "output file (default: standard output)");
  // The flag's storage is captured so it outlives this function (CLI11 writes it while parsing).
  ex->callback([ex_path, ex_out, ex_pnml] {
    if (!*ex_pnml) return;  // --pnml is required: CLI11 refused the command line already
    const int rc = plan_export_pnml(*ex_path, *ex_out);
    if (rc != 0) set_exit_code(rc);
  });

  auto* rp = plan->add_subcommand(
      "replay", "Replay a counterexample (plan verify --out) on the runtime and check its marking");
  auto rp_plan = std::make_shared<std::string>();
  auto rp_trace = std::make_shared<std::string>();
  auto rp_records = std::make_shared<std::string>();
  rp->add_option("PLAN", *rp_plan, "plan file (YAML)")->required();
  rp->add_option("TRACE", *rp_trace, "counterexample file (JSON)")->required();
  rp->add_option("--records", *rp_records, "write the runtime's records (JSON lines) here");
  rp->callback([rp_plan, rp_trace, rp_records] {
    const int rc = plan_replay(*rp_plan, *rp_trace, *rp_records);
    if (rc != 0) set_exit_code(rc);
  });
});

}  // namespace
}  // namespace flotilla::cli
