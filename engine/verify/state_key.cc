// Canonical state keys (state_key.h): ids of instances, entries and output events are renamed to
// their rank among the ids the state still uses. Renaming by rank keeps their order, and the
// runtime only ever compares these ids for equality and order (R9: instance order is priority), so
// a renamed state behaves exactly like the original.
#include "engine/verify/state_key.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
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

class KeyWriter {
 public:
  void num(std::uint64_t v) {
    out_ += std::to_string(v);
    out_ += ',';
  }
  void snum(std::int64_t v) {
    out_ += std::to_string(v);
    out_ += ',';
  }
  void text(const std::string& s) {
    num(s.size());
    out_ += s;
  }
  void real(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g,", v);
    out_ += buf;
  }
  void mark(char c) { out_ += c; }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

bool live(const InstanceState& s) {
  return s.status != InstanceStatus::kRetired;
}

}  // namespace

std::string canonical_key(const RuntimeState& state) {
  Ranks instances, entries, outputs;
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

  KeyWriter w;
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
  for (const InstanceState& s : state.instances) {
    if (!live(s)) continue;
    w.mark('I');
    w.num(instances(s.id));
    w.snum(s.plan);
    w.num(instances(s.parent));
    w.snum(s.parent_place);
    w.snum(s.parent_submission);
    w.num(static_cast<std::uint64_t>(s.mode));
    w.num(static_cast<std::uint64_t>(s.status));
    w.num(s.complete ? 1 : 0);
    for (const spn::PlaceState& p : s.places) {
      w.mark('p');
      for (const spn::PlacedToken& t : p.tokens) {
        token(t.token);
        w.num(entries(t.entry));
      }
      w.mark('e');
      for (const spn::PlaceEntry& e : p.entries) {
        w.num(entries(e.id));
        w.snum(e.count);
        for (spn::OutputId o : e.outputs) w.num(outputs(o));
        w.mark('/');
        for (spn::ProxyId q : e.proxies) w.snum(q);
        w.mark(';');
      }
    }
    w.mark('s');
    for (const auto& slots : s.slots) {
      for (const spn::SlotState& st : slots) {
        w.num(st.received ? 1 : 0);
        for (spn::ProxyId q : st.proxies) w.snum(q);
        w.mark('/');
        for (spn::TaskId t : st.tasks) w.snum(t);
        w.mark(';');
      }
    }
    w.mark('a');
    for (char a : s.armed) w.num(a ? 1 : 0);
    w.mark('c');
    for (const spn::ChildRef& c : s.children) {
      w.snum(c.place);
      w.snum(c.submission);
      w.num(instances(c.child));
      w.num(entries(c.entry));
    }
    w.mark('r');
    for (const spn::Token& t : s.returned) token(t);
    w.num(outputs(s.return_cause));
  }
  // Live output events, in id order (the map is only looked up; sort for a fixed order).
  std::vector<std::pair<std::uint64_t, spn::OutputInfo>> live_outputs(state.outputs.begin(),
                                                                      state.outputs.end());
  std::sort(live_outputs.begin(), live_outputs.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  w.mark('O');
  for (const auto& [id, info] : live_outputs) {
    w.num(outputs(id));
    w.num(instances(info.instance));
    w.snum(info.place);
    w.num(entries(info.entry));
  }
  w.mark('T');
  for (const spn::Timer& t : state.timers) {
    w.real(t.due_s - state.now_s);  // time to go: absolute time is not part of the state
    w.num(outputs(t.cause));
    w.num(instances(t.instance));
    w.text(t.name);
  }
  w.mark('Q');
  w.num(state.queue.size());
  return w.take();
}

}  // namespace flotilla::verify
