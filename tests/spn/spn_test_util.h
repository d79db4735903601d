// Helpers for the SPN tests: plans from inline YAML (as builtin: files, so includes work), and a
// mission harness that keeps every output event and answers with input events.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/core/file_io.h"
#include "engine/spn/plan_loader.h"
#include "engine/spn/runtime.h"
#include "tests/support/builtin_files.h"
#include "tests/support/source_paths.h"

namespace flotilla::spn::testing {

inline std::shared_ptr<const EventCatalogue> catalogue() {
  static auto c = std::make_shared<const EventCatalogue>(EventCatalogue::standard());
  return c;
}

// Registers `yaml` as builtin:test/<name> (kept alive for the whole test binary).
using test_support::add_builtin_file;

inline std::string diagnostics_text(const DiagnosticSink& sink) {
  std::string s;
  for (const Diagnostic& d : sink.diagnostics()) s += d.format() + "\n";
  return s;
}

// Loads an inline plan that must be valid.
inline std::shared_ptr<const PlanLibrary> plan(const std::string& name, const std::string& yaml) {
  DiagnosticSink sink;
  auto lib = load_plan(add_builtin_file(name, yaml), catalogue(), sink);
  EXPECT_TRUE(lib) << diagnostics_text(sink);
  return lib;
}

// Loads a plan file of the repository's plans/ folder.
inline std::shared_ptr<const PlanLibrary> repo_plan(const std::string& file) {
  DiagnosticSink sink;
  auto lib = load_plan(test_support::source_dir() + "/plans/" + file, catalogue(), sink);
  EXPECT_TRUE(lib) << diagnostics_text(sink);
  return lib;
}

// Diagnostics of loading an inline plan (which may be invalid).
inline std::string load_messages(const std::string& name, const std::string& yaml) {
  DiagnosticSink sink;
  load_plan(add_builtin_file(name, yaml), catalogue(), sink);
  return diagnostics_text(sink);
}

class Harness {
 public:
  explicit Harness(std::shared_ptr<const PlanLibrary> lib, RuntimeOptions options = {})
      : rt(std::move(lib), options) {
    for (const std::string& c : rt.library().catalogue->names(EventDirection::kOutput)) {
      rt.on_output(c, [this](const OutputEvent& e) { outputs.push_back(e); });
    }
  }

  // The latest output event of a class (fails the test when there is none).
  const OutputEvent& last(const std::string& class_name) const {
    for (auto it = outputs.rbegin(); it != outputs.rend(); ++it) {
      if (it->class_name == class_name) return *it;
    }
    ADD_FAILURE() << "no output event " << class_name;
    static const OutputEvent kNone;
    return kNone;
  }
  int count(const std::string& class_name) const {
    int n = 0;
    for (const OutputEvent& e : outputs) n += e.class_name == class_name;
    return n;
  }

  // Posts a reply to output `cause` and processes it.
  void reply(const std::string& class_name, OutputId cause, std::vector<ProxyId> proxies = {},
             std::map<std::string, Value> fields = {}) {
    InputEvent e;
    e.class_name = class_name;
    e.cause = cause;
    e.relevant_proxies = std::move(proxies);
    e.fields = std::move(fields);
    rt.post(std::move(e));
    rt.run_pending();
  }
  // Posts an observation (no cause) and processes it.
  void observe(const std::string& class_name, std::vector<ProxyId> proxies = {},
               std::map<std::string, Value> fields = {}, InstanceId mission = 0) {
    InputEvent e;
    e.class_name = class_name;
    e.plan_instance = mission;
    e.relevant_proxies = std::move(proxies);
    e.fields = std::move(fields);
    rt.post(std::move(e));
    rt.run_pending();
  }
  // How many input events of the transitions received the latest `class_name` event (R3, R5).
  int matched(const std::string& class_name) const {
    for (auto it = rt.records().rbegin(); it != rt.records().rend(); ++it) {
      if (it->kind == RecordKind::kReceived && it->event && it->event->class_name == class_name) {
        return it->count;
      }
    }
    ADD_FAILURE() << "no received event " << class_name;
    return -1;
  }
  int firings(const std::string& transition) const {
    int n = 0;
    for (const Record& r : rt.records()) {
      if (r.kind == RecordKind::kFiring && rt.library()
                                                   .plans[static_cast<std::size_t>(r.plan)]
                                                   .transitions[static_cast<std::size_t>(r.element)]
                                                   .name == transition) {
        ++n;
      }
    }
    return n;
  }
  std::string marking(InstanceId id, const std::string& place) const {
    return rt.marking_text(id, place);
  }

  Runtime rt;
  std::vector<OutputEvent> outputs;
};

}  // namespace flotilla::spn::testing
