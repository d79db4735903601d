// Edge requirements: incoming guards (`absent P`, `>= 1 G`, `< 2 T`, `all RT`) and outgoing token
// moves (`take all RT`, `consume 1 G`, `add 2 G`), with their compact text form.
#pragma once

#include <optional>
#include <string>

namespace flotilla::spn {

// Which tokens a requirement is about.
enum class Criterion : unsigned char {
  kGeneric,          // G
  kAnyProxy,         // P
  kAnyTask,          // T
  kAnyToken,         // any
  kRelevantToken,    // RT: proxies/tasks named by the transition's received input events
  kSubMissionToken,  // SMT: tokens returned by completed sub-missions of the input place
  kSpecificTask,     // task:NAME
};

enum class InOp : unsigned char {
  kNone,      // no requirement (the edge only makes the place an input place)
  kAbsent,    // zero matching tokens (inhibitor)
  kAtLeast,   // >= n
  kLessThan,  // < n
  kAll,       // every relevant proxy/task is present (RT only), and there is at least one
};

enum class OutAction : unsigned char { kTake, kConsume, kAdd };

struct InRequirement {
  InOp op = InOp::kNone;
  int count = 0;  // n of >= n / < n
  Criterion criterion = Criterion::kAnyToken;
  std::string task;     // for kSpecificTask: the plan's task name
  int task_index = -1;  // resolved by the loader
};

struct OutRequirement {
  OutAction action = OutAction::kTake;
  bool all = false;  // quantity `all`, else `count`
  int count = 1;
  Criterion criterion = Criterion::kAnyToken;
  std::string task;
  int task_index = -1;
};

// Parse results carry an error text (without location) instead of throwing.
struct InParse {
  std::optional<InRequirement> req;
  std::string error;
  std::string hint;
};
struct OutParse {
  std::optional<OutRequirement> req;
  std::string error;
  std::string hint;
};

// Accepts the short criterion names (G, P, T, any, RT, SMT, task:NAME) and the long ones
// (Generic, AnyProxy, AnyTask, AnyToken, RelevantToken, SubMissionToken), case-sensitive keywords
// `absent`, `all`, `take`, `consume`, `add`, `none`.
InParse parse_in_requirement(const std::string& text);
OutParse parse_out_requirement(const std::string& text);

// Canonical compact text (`>= 1 G`, `take all RT`).
std::string to_string(const InRequirement& r);
std::string to_string(const OutRequirement& r);
std::string criterion_text(Criterion c, const std::string& task);

}  // namespace flotilla::spn
