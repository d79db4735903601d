// A one-line progress bar on stderr for long runs (only on a terminal): done/total, rate, ETA; and
// TerminalJob, what `flotilla run` and `flotilla render` give the job they start.
#pragma once

#include <chrono>
#include <string>

#include "engine/core/run_control.h"

namespace flotilla::cli {

class ProgressBar {
 public:
  // `rate_unit` follows the rate (done units per wall second): "x real time" for simulated
  // seconds, "frames/s" for frames.
  ProgressBar(bool enabled, std::string label, std::string rate_unit = "x real time");
  // `done` of `total` units (e.g. simulated seconds); redraws at most every 100 ms.
  void update(double done, double total);
  // Clears the bar (before a message, and at the end); a later update draws it again.
  void finish();

 private:
  bool enabled_;
  std::string label_;
  std::string rate_unit_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

// While it lives: Ctrl-C requests the job to stop, progress goes to a bar (with `show_progress`
// and stderr a terminal), messages go to stderr (errors as report_error, after clearing the bar).
class TerminalJob {
 public:
  TerminalJob(bool show_progress, std::string label, std::string rate_unit);
  ~TerminalJob() { bar_.finish(); }
  const JobControl& control() const { return control_; }

 private:
  StopFlag stop_;
  ScopedSigintStop sigint_;
  ProgressBar bar_;
  JobControl control_;
};

}  // namespace flotilla::cli
