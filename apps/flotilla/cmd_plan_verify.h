// The verification subcommands of `flotilla plan` (registered in cmd_plan.cc): `plan verify`,
// `plan export --pnml` and `plan replay` (docs/plan-verification.md).
#pragma once

#include <string>

#include "engine/verify/state_space.h"

namespace flotilla::cli {

struct PlanVerifyArgs {
  std::string plan;
  verify::VerifyOptions options;
  bool json = false;
  std::string out_dir;  // counterexample files (PROPERTY.json, PROPERTY.dot); empty: none
};

// Each returns the exit code: 0 ok (every property holds), 1 a property fails or is undecided,
// 2 bad input.
int plan_verify(const PlanVerifyArgs& args);
int plan_export_pnml(const std::string& plan, const std::string& output);
int plan_replay(const std::string& plan, const std::string& trace, const std::string& records);

}  // namespace flotilla::cli
