// Progress bar drawing; the terminal side of a job.
#include "apps/flotilla/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "apps/flotilla/command_registry.h"

namespace flotilla::cli {

ProgressBar::ProgressBar(bool enabled, std::string label, std::string rate_unit)
    : enabled_(enabled),
      label_(std::move(label)),
      rate_unit_(std::move(rate_unit)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressBar::update(double done, double total) {
  if (!enabled_ || total <= 0.0) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  drawn_ = true;
  const double f = std::clamp(done / total, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = rate > 0.0 ? (total - done) / rate : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(f * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  %.0f%s  ETA %.0f s   ", label_.c_str(), bar.c_str(),
               100.0 * f, rate, rate_unit_.c_str(), eta);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) {
    std::fprintf(stderr, "\r%*s\r", 90, "");
    std::fflush(stderr);
  }
  drawn_ = false;
}

TerminalJob::TerminalJob(bool show_progress, std::string label, std::string rate_unit)
    : sigint_(stop_),
      bar_(show_progress && isatty(STDERR_FILENO), std::move(label), std::move(rate_unit)) {
  control_.stop = &stop_;
  control_.progress = [this](const Progress& p) { bar_.update(p.done, p.total); };
  control_.report = [this](MessageKind kind, const std::string& text) {
    bar_.finish();
    if (kind == MessageKind::kDiagnostic) {
      std::cerr << text << "\n";
    } else {
      report_error(text);
    }
  };
}

}  // namespace flotilla::cli
