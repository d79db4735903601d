// `flotilla plan verify`, `plan export --pnml` and `plan replay`: the plan verifier's command line
// (engine/verify). Verdicts go to stdout (text or --json), counterexamples to --out DIR.
#include "apps/flotilla/cmd_plan_verify.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/flotilla/command_registry.h"
#include "engine/core/file_io.h"
#include "engine/spn/plan_loader.h"
#include "engine/verify/counterexample.h"
#include "engine/verify/pnml_export.h"
#include "engine/verify/properties.h"
#include "engine/verify/trace_file.h"

namespace flotilla::cli {
namespace {

std::shared_ptr<const spn::EventCatalogue> catalogue() {
  static auto c = std::make_shared<const spn::EventCatalogue>(spn::EventCatalogue::standard());
  return c;
}

std::shared_ptr<const spn::PlanLibrary> load(const std::string& path) {
  DiagnosticSink sink;
  auto lib = spn::load_plan(path, catalogue(), sink);
  for (const Diagnostic& d : sink.diagnostics()) {
    if (!lib || d.severity == Severity::kError) std::cerr << d.format() << "\n";
  }
  return lib;
}

bool write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) {
    report_error("cannot write '" + path + "'");
    return false;
  }
  return true;
}

}  // namespace

int plan_verify(const PlanVerifyArgs& args) {
  auto lib = load(args.plan);
  if (!lib) return 2;
  for (const std::string& name : args.options.without_events) {
    const spn::ClassId c = lib->catalogue->find(name);
    if (c < 0 || lib->catalogue->at(c).direction != spn::EventDirection::kInput) {
      report_error("--without-event: '" + name + "' is not an input event class");
      return 2;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();  // tool timing only, not simulation time
  const verify::StateSpace space = verify::explore(lib, args.options);
  const verify::VerifyReport report = verify::check_properties(space);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<verify::Counterexample> cxs;
  for (const verify::PropertyResult& p : report.properties) {
    cxs.push_back(verify::counterexample_of(space, p));
  }
  if (!args.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.out_dir, ec);
    for (std::size_t i = 0; i < report.properties.size(); ++i) {
      const verify::PropertyResult& p = report.properties[i];
      if (p.verdict != verify::Verdict::kFails) continue;
      const std::string base = args.out_dir + "/" + p.name;
      if (!write_text(base + ".dot", verify::counterexample_dot(space, p))) return 2;
      if (!verify::has_counterexample(p)) continue;
      verify::TraceFile tf;
      tf.boats = args.options.boats;
      tf.plan = args.plan;
      tf.property = p.name;
      tf.summary = p.summary;
      tf.steps = cxs[i].steps;
      tf.marking = cxs[i].marking;
      if (!write_text(base + ".json", verify::write_trace(*lib, tf))) return 2;
    }
  }

  if (args.json) {
    nlohmann::ordered_json j;
    j["plan"] = args.plan;
    j["boats"] = args.options.boats;
    j["without_events"] = args.options.without_events;
    j["states"] = space.nodes.size();
    j["edges"] = space.edge_count;
    j["complete"] = space.complete;
    j["seconds"] = seconds;
    j["states_per_s"] = seconds > 0 ? static_cast<double>(space.nodes.size()) / seconds : 0.0;
    j["stored_bytes_per_state"] =
        static_cast<double>(space.stored_bytes()) / static_cast<double>(space.nodes.size());
    j["properties"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < report.properties.size(); ++i) {
      const verify::PropertyResult& p = report.properties[i];
      nlohmann::ordered_json q;
      q["name"] = p.name;
      q["verdict"] = p.verdict == verify::Verdict::kHolds   ? "holds"
                     : p.verdict == verify::Verdict::kFails ? "fails"
                                                            : "unknown";
      q["summary"] = p.summary;
      q["details"] = p.details;
      if (verify::has_counterexample(p)) {
        q["counterexample"] = {{"steps", cxs[i].step_text}, {"marking", cxs[i].marking}};
      }
      j["properties"].push_back(std::move(q));
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << args.plan << ": " << args.options.boats << " boats, " << space.nodes.size()
              << " states, " << space.edge_count << " edges"
              << (space.complete ? "" : " (INCOMPLETE: --max-states or --token-bound reached)")
              << "\n";
    if (!args.options.without_events.empty()) {
      std::cout << "  assuming the environment never sends:";
      for (const std::string& e : args.options.without_events) std::cout << " " << e;
      std::cout << "\n";
    }
    for (std::size_t i = 0; i < report.properties.size(); ++i) {
      const verify::PropertyResult& p = report.properties[i];
      std::cout << "  " << p.name << ": " << verify::to_string(p.verdict) << ": " << p.summary
                << "\n";
      const bool show_details = p.verdict != verify::Verdict::kHolds || p.name == "bounded" ||
                                p.name == "interrupts_resumable";
      if (show_details) {
        for (const std::string& d : p.details) std::cout << "    " << d << "\n";
      }
      if (verify::has_counterexample(p)) std::cout << verify::counterexample_text(cxs[i]);
    }
    std::cout << "explored in " << spn::format_double(std::round(seconds * 1000) / 1000) << " s, "
              << space.stored_bytes() / space.nodes.size() << " bytes stored per state\n";
  }
  return report.all_hold() ? 0 : 1;
}

int plan_export_pnml(const std::string& plan, const std::string& output) {
  auto lib = load(plan);
  if (!lib) return 2;
  DiagnosticSink sink;
  auto net = verify::plan_as_pt_net(*lib, sink);
  for (const Diagnostic& d : sink.diagnostics()) std::cerr << d.format() << "\n";
  if (!net) return 2;
  const std::string text = verify::to_pnml(*net);
  if (output.empty() || output == "-") {
    std::cout << text;
    return 0;
  }
  return write_text(output, text) ? 0 : 2;
}

int plan_replay(const std::string& plan, const std::string& trace, const std::string& records) {
  auto lib = load(plan);
  if (!lib) return 2;
  const auto text = read_file(trace);
  if (!text) {
    report_error("cannot read '" + trace + "'");
    return 2;
  }
  DiagnosticSink sink;
  auto tf = verify::read_trace(*text, trace, *lib, sink);
  for (const Diagnostic& d : sink.diagnostics()) std::cerr << d.format() << "\n";
  if (!tf) return 2;
  const verify::ReplayResult r = verify::replay_trace(lib, *tf);
  std::cout << trace << ": " << tf->steps.size() << " steps on " << plan << " with " << tf->boats
            << " boats" << (tf->property.empty() ? "" : " (counterexample of " + tf->property + ")")
            << "\n";
  for (std::size_t i = 0; i < r.step_text.size(); ++i) {
    std::cout << "  " << i + 1 << ". " << r.step_text[i] << "\n";
  }
  std::cout << "marking reached:\n";
  for (const std::string& m : r.marking) std::cout << "  " << m << "\n";
  if (!records.empty() && !write_text(records, r.records_jsonl)) return 2;
  if (tf->marking.empty()) return 0;
  if (!r.matches) {
    std::string msg = "the replay does not reach the marking in " + trace + "; expected:";
    for (const std::string& m : tf->marking) msg += "\n  " + m;
    report_error(msg);
    return 1;
  }
  std::cout << "reached the marking the trace reports\n";
  return 0;
}

}  // namespace flotilla::cli
