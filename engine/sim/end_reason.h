// How a run ended, as the trace's `end` record, the summary's `end_reason` and the exit status
// say it: "duration", "idle", "plan_completed", "interrupted", "stranded: <which boat, where>" (a
// mission boat ran flat away from a station, so the plan cannot complete), "boat_lost: <which boat,
// how, where>" (a mission boat capsized or ran aground) or "error: <what went wrong>".
#pragma once

#include <string>

namespace flotilla::sim {

enum class EndKind { kDuration, kIdle, kPlanCompleted, kInterrupted, kStranded, kBoatLost, kError };

struct EndReason {
  EndReason() = default;
  EndReason(EndKind k) : kind(k) {}  // NOLINT(google-explicit-constructor): {EndKind::kIdle}
  static EndReason failed(std::string what) {
    EndReason r(EndKind::kError);
    r.error = std::move(what);
    return r;
  }
  static EndReason stranded(std::string what) {
    EndReason r(EndKind::kStranded);
    r.error = std::move(what);
    return r;
  }
  static EndReason boat_lost(std::string what) {
    EndReason r(EndKind::kBoatLost);
    r.error = std::move(what);
    return r;
  }

  EndKind kind = EndKind::kDuration;
  std::string error;  // kError: what went wrong; kStranded, kBoatLost: which boat, how, where

  // The text of the trace's end record and of the summary.
  std::string text() const {
    switch (kind) {
      case EndKind::kDuration:
        return "duration";
      case EndKind::kIdle:
        return "idle";
      case EndKind::kPlanCompleted:
        return "plan_completed";
      case EndKind::kInterrupted:
        return "interrupted";
      case EndKind::kStranded:
        return "stranded: " + error;
      case EndKind::kBoatLost:
        return "boat_lost: " + error;
      case EndKind::kError:
        break;
    }
    return "error: " + error;
  }
  bool operator==(const EndReason&) const = default;
};

}  // namespace flotilla::sim
