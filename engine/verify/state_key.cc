// Canonical state keys (state_key.h): ids of instances, entries and output events are renamed to
// their rank among the ids the state still uses. Renaming by rank keeps their order, and the
// runtime only ever compares these ids for equality and order (R9: instance order is priority), so
// a renamed state behaves exactly like the original.
#include "engine/verify/state_key.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace flotilla::verify {
namespace {

using spn::InstanceState;
using spn::InstanceStatus;
using spn::RuntimeState;

// Maps the ids in use to 1, 2, 3... in ascending order (0 stays 0: "none").
class Ranks {
 public:
  void clear() { ids_.clear(); }
  void use(std::uint64_t id) {
    if (id != 0) ids_.push_back(id);
  }
  void freeze() {
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
  }
  std::uint64_t operator()(std::uint64_t id) const {
    if (id == 0) return 0;
    auto it = std::lower_bound(ids_.begin(), ids_.end(), id);
    if (it == ids_.end() || *it != id) return 0;  // an id nothing live refers to any more
    return static_cast<std::uint64_t>(it - ids_.begin()) + 1;
  }

 private:
  std::vector<std::uint64_t> ids_;
};

// Canonical bytes: unsigned numbers as LEB128 varints, signed ones zigzag-coded first, reals as
// their 8 bytes, every list preceded by its length, so the encoding is injective without
// separators.
class KeyWriter {
 public:
  explicit KeyWriter(std::string& out) : out_(out) { out_.clear(); }
  void num(std::uint64_t v) {
    while (v >= 0x80) {
      out_ += static_cast<char>((v & 0x7F) | 0x80);
      v >>= 7;
    }
    out_ += static_cast<char>(v);
  }
  void snum(std::int64_t v) {
    num((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
  }
  void text(const std::string& s) {
    num(s.size());
    out_ += s;
  }
  void real(double v) {
    char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    out_.append(bytes, sizeof v);
  }

 private:
  std::string& out_;
};

bool live(const InstanceState& s) {
  return s.status != InstanceStatus::kRetired;
}

}  // namespace

std::string canonical_key(const RuntimeState& state) {
  std::string key;
  canonical_key(state, key);
  return key;
}

void canonical_key(const RuntimeState& state, std::string& out) {
  // Scratch reused from call to call (the verifier computes one key per edge).
  thread_local Ranks instances, entries, outputs;
  thread_local std::vector<std::pair<std::uint64_t, spn::OutputInfo>> live_outputs;
  instances.clear();
  entries.clear();
  outputs.clear();
  for (const InstanceState& s : state.instances) {
    if (!live(s)) continue;
    instances.use(s.id);
    for (const spn::PlaceState& p : s.places) {
      for (const spn::PlaceEntry& e : p.entries) {
        entries.use(e.id);
        for (spn::OutputId o : e.outputs) outputs.use(o);
      }
    }
    for (const spn::ChildRef& c : s.children) entries.use(c.entry);
    outputs.use(s.return_cause);
  }
  for (const auto& [id, info] : state.outputs) outputs.use(id);
  for (const spn::Timer& t : state.timers) outputs.use(t.cause);
  instances.freeze();
  entries.freeze();
  outputs.freeze();

  KeyWriter w(out);
  auto token = [&](const spn::Token& t) {
    w.num(static_cast<std::uint64_t>(t.kind));
    w.snum(t.proxy);
    if (t.kind == spn::TokenKind::kTask) {
      // A task is known by its instance and name; its allocation is part of what it is.
      const spn::TaskState& ts = state.tasks[static_cast<std::size_t>(t.task)];
      w.num(instances(ts.instance));
      w.text(ts.name);
      w.snum(ts.proxy);
    }
  };
  std::uint64_t live_instances = 0;
  for (const InstanceState& s : state.instances) live_instances += live(s) ? 1 : 0;
  w.num(live_instances);
  for (const InstanceState& s : state.instances) {
    if (!live(s)) continue;
    w.num(instances(s.id));
    w.snum(s.plan);
    w.num(instances(s.parent));
    w.snum(s.parent_place);
    w.snum(s.parent_submission);
    w.num(static_cast<std::uint64_t>(s.mode));
    w.num(static_cast<std::uint64_t>(s.status));
    w.num(s.complete ? 1 : 0);
    w.num(s.places.size());
    for (const spn::PlaceState& p : s.places) {
      w.num(p.tokens.size());
      for (const spn::PlacedToken& t : p.tokens) {
        token(t.token);
        w.num(entries(t.entry));
      }
      w.num(p.entries.size());
      for (const spn::PlaceEntry& e : p.entries) {
        w.num(entries(e.id));
        w.snum(e.count);
        w.num(e.outputs.size());
        for (spn::OutputId o : e.outputs) w.num(outputs(o));
        w.num(e.proxies.size());
        for (spn::ProxyId q : e.proxies) w.snum(q);
      }
    }
    w.num(s.slots.size());
    for (const auto& slots : s.slots) {
      w.num(slots.size());
      for (const spn::SlotState& st : slots) {
        w.num(st.received ? 1 : 0);
        w.num(st.proxies.size());
        for (spn::ProxyId q : st.proxies) w.snum(q);
        w.num(st.tasks.size());
        for (spn::TaskId t : st.tasks) w.snum(t);
      }
    }
    w.num(s.armed.size());
    for (char a : s.armed) w.num(a ? 1 : 0);
    w.num(s.children.size());
    for (const spn::ChildRef& c : s.children) {
      w.snum(c.place);
      w.snum(c.submission);
      w.num(instances(c.child));
      w.num(entries(c.entry));
    }
    w.num(s.returned.size());
    for (const spn::Token& t : s.returned) token(t);
    w.num(outputs(s.return_cause));
  }
  // Live output events, in id order (the map is only looked up; sort for a fixed order).
  live_outputs.assign(state.outputs.begin(), state.outputs.end());
  std::sort(live_outputs.begin(), live_outputs.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  w.num(live_outputs.size());
  for (const auto& [id, info] : live_outputs) {
    w.num(outputs(id));
    w.num(instances(info.instance));
    w.snum(info.place);
    w.num(entries(info.entry));
  }
  w.num(state.timers.size());
  for (const spn::Timer& t : state.timers) {
    w.real(t.due_s - state.now_s);  // time to go: absolute time is not part of the state
    w.num(outputs(t.cause));
    w.num(instances(t.instance));
    w.text(t.name);
  }
  w.num(state.queue.size());
}

}  // namespace flotilla::verify
