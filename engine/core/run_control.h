// What a front end shares with a long job it starts (a simulated run, a trace played back into
// frames): a stop request that a SIGINT handler can set, progress reports, messages for the user,
// and the exit statuses the command line documents.
#pragma once

#include <atomic>
#include <csignal>
#include <functional>
#include <string>

namespace flotilla {

// The process exit statuses of `flotilla run` and `flotilla render` (README, "exit codes").
namespace exit_status {
inline constexpr int kOk = 0;
inline constexpr int kBadInput = 2;
inline constexpr int kPhysicsDiverged = 3;
inline constexpr int kInterrupted = 130;
}  // namespace exit_status

// A request to stop, checked by the job between steps. Setting it is async-signal-safe.
class StopFlag {
 public:
  void request() { requested_.store(true, std::memory_order_relaxed); }
  bool requested() const { return requested_.load(std::memory_order_relaxed); }
  void clear() { requested_.store(false, std::memory_order_relaxed); }

 private:
  static_assert(std::atomic<bool>::is_always_lock_free);
  std::atomic<bool> requested_{false};
};

// While it lives, SIGINT (Ctrl-C) requests `flag` to stop instead of killing the process; the
// previous handler comes back when it goes. One at a time (they do not nest).
class ScopedSigintStop {
 public:
  explicit ScopedSigintStop(StopFlag& flag);
  ~ScopedSigintStop();
  ScopedSigintStop(const ScopedSigintStop&) = delete;
  ScopedSigintStop& operator=(const ScopedSigintStop&) = delete;

 private:
  using Handler = void (*)(int);
  Handler previous_;
};

// `done` of `total` units: simulated seconds of a run, or frames of a video.
struct Progress {
  double done = 0.0;
  double total = 0.0;
};
using ProgressFn = std::function<void(const Progress&)>;

// A message for the user: located diagnostics (`path:line:col: error|warning: ...`, printed as
// they are) and one-line errors (the command line prefixes "flotilla: error: ").
enum class MessageKind { kDiagnostic, kError };
using ReportFn = std::function<void(MessageKind kind, const std::string& text)>;

// What a job gets from its front end. Every member may be left empty.
struct JobControl {
  const StopFlag* stop = nullptr;
  ProgressFn progress;  // called now and then, not at every step
  ReportFn report;      // called in the order things happen

  bool stop_requested() const { return stop && stop->requested(); }
  void progress_to(double done, double total) const {
    if (progress) progress({done, total});
  }
  void error(const std::string& text) const {
    if (report) report(MessageKind::kError, text);
  }
  void diagnostic(const std::string& text) const {
    if (report) report(MessageKind::kDiagnostic, text);
  }
};

}  // namespace flotilla
