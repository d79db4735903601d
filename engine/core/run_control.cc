// The SIGINT handler behind ScopedSigintStop: it only sets the flag of the innermost scope.
#include "engine/core/run_control.h"

namespace flotilla {
namespace {

std::atomic<StopFlag*> g_sigint_flag{nullptr};
static_assert(std::atomic<StopFlag*>::is_always_lock_free);

extern "C" void request_stop_on_sigint(int /*signal*/) {
  if (StopFlag* flag = g_sigint_flag.load()) flag->request();
}

}  // namespace

ScopedSigintStop::ScopedSigintStop(StopFlag& flag) {
  g_sigint_flag.store(&flag);
  previous_ = std::signal(SIGINT, request_stop_on_sigint);
}

ScopedSigintStop::~ScopedSigintStop() {
  std::signal(SIGINT, previous_);
  g_sigint_flag.store(nullptr);
}

}  // namespace flotilla
