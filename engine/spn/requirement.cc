// Parsing and printing of the compact edge-requirement syntax.
#include "engine/spn/requirement.h"

#include <sstream>
#include <vector>

namespace flotilla::spn {
namespace {

constexpr const char* kInForms =
    "absent C, >= N C, < N C, all RT or none; C is G, P, T, any, RT, "
    "SMT or task:NAME";
constexpr const char* kOutForms =
    "take|consume|add all|N C; C is G, P, T, any, RT, SMT or "
    "task:NAME";

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

bool parse_criterion(const std::string& w, Criterion& c, std::string& task) {
  if (w == "G" || w == "Generic")
    c = Criterion::kGeneric;
  else if (w == "P" || w == "AnyProxy")
    c = Criterion::kAnyProxy;
  else if (w == "T" || w == "AnyTask")
    c = Criterion::kAnyTask;
  else if (w == "any" || w == "AnyToken")
    c = Criterion::kAnyToken;
  else if (w == "RT" || w == "RelevantToken")
    c = Criterion::kRelevantToken;
  else if (w == "SMT" || w == "SubMissionToken")
    c = Criterion::kSubMissionToken;
  else if (w.rfind("task:", 0) == 0 && w.size() > 5) {
    c = Criterion::kSpecificTask;
    task = w.substr(5);
  } else {
    return false;
  }
  return true;
}

bool parse_count(const std::string& w, int& n) {
  if (w.empty() || w.size() > 6) return false;
  for (char ch : w) {
    if (ch < '0' || ch > '9') return false;
  }
  n = std::stoi(w);
  return true;
}

}  // namespace

InParse parse_in_requirement(const std::string& text) {
  InParse out;
  const auto w = words(text);
  InRequirement r;
  auto fail = [&](std::string msg) {
    out.error = std::move(msg);
    out.hint = std::string("incoming requirements are ") + kInForms;
    return out;
  };
  if (w.size() == 1 && w[0] == "none") {
    out.req = r;
    return out;
  }
  if (!w.empty() && (w[0] == "take" || w[0] == "consume" || w[0] == "add")) {
    return fail("'" + text + "' is an outgoing requirement; incoming edges only guard");
  }
  if (w.size() == 2 && w[0] == "absent") {
    r.op = InOp::kAbsent;
    if (!parse_criterion(w[1], r.criterion, r.task))
      return fail("unknown token criterion '" + w[1] + "'");
  } else if (w.size() == 2 && w[0] == "all") {
    r.op = InOp::kAll;
    if (!parse_criterion(w[1], r.criterion, r.task))
      return fail("unknown token criterion '" + w[1] + "'");
    if (r.criterion != Criterion::kRelevantToken) {
      return fail("'all' as an incoming requirement only applies to RT (relevant tokens)");
    }
  } else if (w.size() == 3 && (w[0] == ">=" || w[0] == "<")) {
    r.op = w[0] == ">=" ? InOp::kAtLeast : InOp::kLessThan;
    if (!parse_count(w[1], r.count)) return fail("'" + w[1] + "' is not a token count");
    if (!parse_criterion(w[2], r.criterion, r.task))
      return fail("unknown token criterion '" + w[2] + "'");
  } else {
    return fail("cannot read incoming requirement '" + text + "'");
  }
  out.req = r;
  return out;
}

OutParse parse_out_requirement(const std::string& text) {
  OutParse out;
  const auto w = words(text);
  OutRequirement r;
  auto fail = [&](std::string msg) {
    out.error = std::move(msg);
    out.hint = std::string("outgoing requirements are ") + kOutForms;
    return out;
  };
  if (!w.empty() && (w[0] == "absent" || w[0] == ">=" || w[0] == "<" || w[0] == "none")) {
    return fail("'" + text + "' is an incoming requirement; outgoing edges move tokens");
  }
  if (w.size() != 3) return fail("cannot read outgoing requirement '" + text + "'");
  if (w[0] == "take")
    r.action = OutAction::kTake;
  else if (w[0] == "consume")
    r.action = OutAction::kConsume;
  else if (w[0] == "add")
    r.action = OutAction::kAdd;
  else
    return fail("unknown action '" + w[0] + "'");
  if (w[1] == "all") {
    r.all = true;
  } else if (!parse_count(w[1], r.count) || r.count == 0) {
    return fail("'" + w[1] + "' is not a token count (all or a number >= 1)");
  }
  if (!parse_criterion(w[2], r.criterion, r.task))
    return fail("unknown token criterion '" + w[2] + "'");
  out.req = r;
  return out;
}

std::string criterion_text(Criterion c, const std::string& task) {
  switch (c) {
    case Criterion::kGeneric:
      return "G";
    case Criterion::kAnyProxy:
      return "P";
    case Criterion::kAnyTask:
      return "T";
    case Criterion::kAnyToken:
      return "any";
    case Criterion::kRelevantToken:
      return "RT";
    case Criterion::kSubMissionToken:
      return "SMT";
    case Criterion::kSpecificTask:
      return "task:" + task;
  }
  return "?";
}

std::string to_string(const InRequirement& r) {
  const std::string c = criterion_text(r.criterion, r.task);
  switch (r.op) {
    case InOp::kNone:
      return "none";
    case InOp::kAbsent:
      return "absent " + c;
    case InOp::kAtLeast:
      return ">= " + std::to_string(r.count) + " " + c;
    case InOp::kLessThan:
      return "< " + std::to_string(r.count) + " " + c;
    case InOp::kAll:
      return "all " + c;
  }
  return "?";
}

std::string to_string(const OutRequirement& r) {
  const char* a = r.action == OutAction::kTake      ? "take"
                  : r.action == OutAction::kConsume ? "consume"
                                                    : "add";
  return std::string(a) + " " + (r.all ? std::string("all") : std::to_string(r.count)) + " " +
         criterion_text(r.criterion, r.task);
}

}  // namespace flotilla::spn
