// Runtime::append_state: every field of RuntimeState (markings, received events, variables,
// instances, tasks, live outputs, queued events, timers, id counters) fed to a StateHasher in a
// fixed order, so a run's state hash covers its plans. Handlers and records are not state.
#include <algorithm>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "engine/spn/runtime.h"

namespace flotilla::spn {
namespace {

void add_value(StateHasher& out, const Value& v) {
  out.add_word(static_cast<std::uint64_t>(v.type()));
  out.add_word(v.data().index());
  std::visit(
      [&out](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          out.add_bool(x);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          out.add_int(x);
        } else if constexpr (std::is_same_v<T, double>) {
          out.add_double(x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          out.add_text(x);
        } else if constexpr (std::is_same_v<T, Point>) {
          out.add_double(x.x);
          out.add_double(x.y);
        } else if constexpr (std::is_same_v<T, std::vector<Point>>) {
          out.add_word(x.size());
          for (const Point& p : x) {
            out.add_double(p.x);
            out.add_double(p.y);
          }
        } else if constexpr (std::is_same_v<T, std::vector<ProxyId>>) {
          out.add_word(x.size());
          for (ProxyId p : x) out.add_int(p);
        } else {
          static_assert(std::is_same_v<T, ProxyPaths>);
          out.add_word(x.size());
          for (const auto& [proxy, points] : x) {
            out.add_int(proxy);
            out.add_word(points.size());
            for (const Point& p : points) {
              out.add_double(p.x);
              out.add_double(p.y);
            }
          }
        }
      },
      v.data());
}

void add_token(StateHasher& out, const Token& t) {
  out.add_word(static_cast<std::uint64_t>(t.kind));
  out.add_int(t.proxy);
  out.add_int(t.task);
}

template <typename T>
void add_ints(StateHasher& out, const std::vector<T>& v) {
  out.add_word(v.size());
  for (const T& x : v) out.add_int(static_cast<std::int64_t>(x));
}

void add_instance(StateHasher& out, const InstanceState& s) {
  out.add_word(s.id);
  out.add_int(s.plan);
  out.add_word(s.parent);
  out.add_word(s.root);
  out.add_int(s.parent_place);
  out.add_int(s.parent_submission);
  out.add_word(static_cast<std::uint64_t>(s.mode));
  out.add_word(static_cast<std::uint64_t>(s.status));
  out.add_bool(s.complete);
  out.add_word(s.places.size());
  for (const PlaceState& p : s.places) {
    out.add_word(p.tokens.size());
    for (const PlacedToken& t : p.tokens) {
      add_token(out, t.token);
      out.add_word(t.entry);
    }
    out.add_word(p.entries.size());
    for (const PlaceEntry& e : p.entries) {
      out.add_word(e.id);
      out.add_int(e.count);
      add_ints(out, e.outputs);
    }
  }
  out.add_word(s.slots.size());
  for (const auto& slots : s.slots) {
    out.add_word(slots.size());
    for (const SlotState& slot : slots) {
      out.add_bool(slot.received);
      add_ints(out, slot.proxies);
      add_ints(out, slot.tasks);
    }
  }
  add_ints(out, s.armed);
  out.add_word(s.locals.size());
  for (const Value& v : s.locals) add_value(out, v);
  out.add_word(s.vars.size());
  for (const VarRef& r : s.vars) {
    out.add_bool(r.global);
    out.add_word(r.owner);
    out.add_int(r.index);
  }
  add_ints(out, s.tasks);
  out.add_word(s.children.size());
  for (const ChildRef& c : s.children) {
    out.add_int(c.place);
    out.add_int(c.submission);
    out.add_word(c.child);
  }
  out.add_word(s.returned.size());
  for (const Token& t : s.returned) add_token(out, t);
}

void add_input_event(StateHasher& out, const InputEvent& ev) {
  out.add_text(ev.class_name);
  out.add_word(ev.plan_instance);
  out.add_word(ev.cause);
  add_ints(out, ev.relevant_proxies);
  add_ints(out, ev.relevant_tasks);
  out.add_word(ev.fields.size());
  for (const auto& [name, value] : ev.fields) {  // a std::map: in name order
    out.add_text(name);
    add_value(out, value);
  }
  out.add_word(ev.allocations.size());
  for (const auto& [task, proxy] : ev.allocations) {
    out.add_int(task);
    out.add_int(proxy);
  }
}

}  // namespace

void Runtime::append_state(StateHasher& out) const {
  const RuntimeState& s = state_;
  out.add_double(s.now_s);
  out.add_word(s.proxies.size());
  for (const std::string& p : s.proxies) out.add_text(p);
  out.add_word(s.tasks.size());
  for (const TaskState& t : s.tasks) {
    out.add_text(t.name);
    out.add_word(t.instance);
    out.add_int(t.proxy);
  }
  out.add_word(s.instances.size());
  for (const InstanceState& i : s.instances) add_instance(out, i);
  out.add_word(s.globals.size());
  for (const Value& v : s.globals) add_value(out, v);
  // An unordered_map: in id order, so the hash does not depend on its bucket layout.
  std::vector<std::pair<OutputId, OutputInfo>> outputs(s.outputs.begin(), s.outputs.end());
  std::sort(outputs.begin(), outputs.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  out.add_word(outputs.size());
  for (const auto& [id, info] : outputs) {
    out.add_word(id);
    out.add_word(info.instance);
    out.add_int(info.place);
    out.add_word(info.entry);
  }
  out.add_word(s.armed_by_class.size());
  for (const std::set<SlotKey>& keys : s.armed_by_class) {
    out.add_word(keys.size());
    for (const SlotKey& k : keys) {
      out.add_word(k.instance);
      out.add_int(k.transition);
      out.add_int(k.slot);
    }
  }
  out.add_word(s.queue.size());
  for (const QueuedEvent& q : s.queue) {
    out.add_int(q.class_id);
    add_input_event(out, *q.event);
  }
  out.add_word(s.timers.size());
  for (const Timer& t : s.timers) {
    out.add_double(t.due_s);
    out.add_word(t.seq);
    out.add_word(t.cause);
    out.add_word(t.instance);
    out.add_text(t.name);
  }
  out.add_word(s.next_output);
  out.add_word(s.next_entry);
  out.add_word(s.next_timer);
}

}  // namespace flotilla::spn
