// Tokens of a SAMI Petri Net: Generic (counters), Proxy (one per boat) and Task (one per plan
// task), plus the id types shared by the whole runtime.
#pragma once

#include <compare>
#include <cstdint>

namespace flotilla::spn {

using ProxyId = std::int32_t;      // index of a joined proxy (boat) in the runtime, -1 = none
using TaskId = std::int32_t;       // runtime-wide task id, -1 = none
using InstanceId = std::uint32_t;  // plan instance (mission or sub-mission), 0 = none
using OutputId = std::uint64_t;    // output-event instance, unique per runtime, 0 = none
using ClassId = std::int32_t;      // event class in the catalogue, -1 = unknown

inline constexpr ProxyId kNoProxy = -1;
inline constexpr TaskId kNoTask = -1;

enum class TokenKind : std::uint8_t { kGeneric, kProxy, kTask };

// A token's colour. Generic tokens are all alike; a Proxy token names its boat; a Task token names
// its task (the task's allocated proxy lives in the runtime's task table, so every copy sees it).
struct Token {
  TokenKind kind = TokenKind::kGeneric;
  ProxyId proxy = kNoProxy;  // for kProxy
  TaskId task = kNoTask;     // for kTask

  static Token generic() { return {}; }
  static Token of_proxy(ProxyId p) { return {TokenKind::kProxy, p, kNoTask}; }
  static Token of_task(TaskId t) { return {TokenKind::kTask, kNoProxy, t}; }

  friend bool operator==(const Token&, const Token&) = default;
  friend auto operator<=>(const Token&, const Token&) = default;
};

}  // namespace flotilla::spn
