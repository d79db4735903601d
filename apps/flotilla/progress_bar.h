// A one-line progress bar on stderr for long runs (only on a terminal): done/total, rate, ETA.
#pragma once

#include <chrono>
#include <string>

namespace flotilla::cli {

class ProgressBar {
 public:
  // `rate_unit` follows the rate (done units per wall second): "x real time" for simulated
  // seconds, "frames/s" for frames.
  ProgressBar(bool enabled, std::string label, std::string rate_unit = "x real time");
  // `done` of `total` units (e.g. simulated seconds); redraws at most every 100 ms.
  void update(double done, double total);
  void finish();

 private:
  bool enabled_;
  std::string label_;
  std::string rate_unit_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

}  // namespace flotilla::cli
