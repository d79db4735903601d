// `flotilla plan validate PLAN...` and `flotilla plan dot PLAN [-o FILE] [--marking PLACE=TOKENS]`:
// check plan files (errors and warnings with file:line:col) and draw them with Graphviz.
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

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
});

}  // namespace
}  // namespace flotilla::cli
