// Helpers for the plan verifier's tests: loading the shipped plans and the broken variants of
// tests/verify/data, exploring them and finding a property's result.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "engine/spn/plan_loader.h"
#include "engine/verify/counterexample.h"
#include "engine/verify/properties.h"
#include "engine/verify/state_space.h"
#include "tests/support/source_paths.h"

namespace flotilla::verify::testing {

inline std::shared_ptr<const spn::EventCatalogue> catalogue() {
  static auto c = std::make_shared<const spn::EventCatalogue>(spn::EventCatalogue::standard());
  return c;
}

inline std::string repo_path(const std::string& relative) {
  return test_support::source_dir() + "/" + relative;
}

inline std::shared_ptr<const spn::PlanLibrary> load(const std::string& relative) {
  DiagnosticSink sink;
  auto lib = spn::load_plan(repo_path(relative), catalogue(), sink);
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += d.format() + "\n";
  EXPECT_TRUE(lib) << text;
  return lib;
}

struct Verified {
  StateSpace space;
  VerifyReport report;
  const PropertyResult& get(const std::string& name) const {
    const PropertyResult* p = report.find(name);
    EXPECT_NE(p, nullptr) << name;
    return *p;
  }
};

inline Verified verify_plan(const std::string& relative, int boats, int token_bound = 32) {
  VerifyOptions o;
  o.boats = boats;
  o.token_bound = token_bound;
  Verified v{explore(load(relative), o), {}};
  v.report = check_properties(v.space);
  return v;
}

}  // namespace flotilla::verify::testing
