// JSON-lines text of run records (one object per line, keys in a fixed order, so two identical runs
// give identical bytes).
#include "engine/spn/recorder.h"

#include "engine/spn/runtime.h"

namespace flotilla::spn {

const char* to_string(RecordKind kind) {
  switch (kind) {
    case RecordKind::kProxyJoined:
      return "proxy_joined";
    case RecordKind::kPlanStarted:
      return "plan_started";
    case RecordKind::kReceived:
      return "received";
    case RecordKind::kOutput:
      return "output";
    case RecordKind::kFiring:
      return "firing";
    case RecordKind::kMarking:
      return "marking";
    case RecordKind::kPlanState:
      return "plan_state";
    case RecordKind::kCommand:
      return "command";
    case RecordKind::kError:
      return "error";
  }
  return "?";
}

std::string Runtime::record_json(const Record& r) const {
  auto pname = [this](ProxyId p) { return proxy_name(p); };
  auto tokens = [this](const std::vector<Token>& ts) {
    std::string s = "[";
    for (std::size_t i = 0; i < ts.size(); ++i) {
      if (i) s += ",";
      s += json_quote(token_text(ts[i]));
    }
    return s + "]";
  };
  const PlanModel* plan =
      r.plan >= 0 ? &library_->plans[static_cast<std::size_t>(r.plan)] : nullptr;
  std::string s = "{\"t\":" + format_double(r.time_s) + ",\"kind\":\"" + to_string(r.kind) + "\"";
  if (r.instance) s += ",\"instance\":" + std::to_string(r.instance);
  if (plan) s += ",\"plan\":" + json_quote(plan->name);
  switch (r.kind) {
    case RecordKind::kProxyJoined:
    case RecordKind::kCommand:
    case RecordKind::kError:
      s += ",\"text\":" + json_quote(r.text);
      break;
    case RecordKind::kPlanStarted:
      break;
    case RecordKind::kPlanState:
      s += ",\"status\":" + json_quote(r.text);
      if (r.count) s += ",\"parent\":" + std::to_string(r.count);
      break;
    case RecordKind::kFiring:
      s += ",\"transition\":" +
           json_quote(plan->transitions[static_cast<std::size_t>(r.element)].name) +
           ",\"relevant\":" + tokens(r.added);
      break;
    case RecordKind::kMarking:
      s += ",\"place\":" + json_quote(plan->places[static_cast<std::size_t>(r.element)].name) +
           ",\"added\":" + tokens(r.added) + ",\"removed\":" + tokens(r.removed);
      break;
    case RecordKind::kOutput: {
      const OutputEvent& o = *r.output;
      s += ",\"place\":" + json_quote(o.place) + ",\"id\":" + std::to_string(o.id) +
           ",\"class\":" + json_quote(o.class_name) + ",\"tokens\":" + tokens(o.tokens) +
           ",\"fields\":{";
      for (std::size_t i = 0; i < o.fields.size(); ++i) {
        if (i) s += ",";
        const OutputField& f = o.fields[i];
        s += json_quote(f.name) + ":" +
             (f.operator_supplied ? "{\"operator\":" + json_quote(f.prompt) + "}"
                                  : to_json(*f.value, pname));
      }
      s += "}";
      break;
    }
    case RecordKind::kReceived: {
      const InputEvent& e = *r.event;
      s += ",\"class\":" + json_quote(e.class_name) + ",\"cause\":" + std::to_string(e.cause) +
           ",\"proxies\":" + to_json(Value::proxies(e.relevant_proxies), pname) + ",\"tasks\":[";
      for (std::size_t i = 0; i < e.relevant_tasks.size(); ++i) {
        if (i) s += ",";
        s += json_quote(task_state(e.relevant_tasks[i]).name);
      }
      s += "],\"fields\":{";
      bool first = true;
      for (const auto& [name, value] : e.fields) {
        if (!first) s += ",";
        first = false;
        s += json_quote(name) + ":" + to_json(value, pname);
      }
      s += "}";
      if (!e.allocations.empty()) {
        s += ",\"allocations\":{";
        for (std::size_t i = 0; i < e.allocations.size(); ++i) {
          if (i) s += ",";
          const auto [task, proxy] = e.allocations[i];
          s += json_quote(task_state(task).name) + ":" +
               (proxy == kNoProxy ? std::string("null") : json_quote(proxy_name(proxy)));
        }
        s += "}";
      }
      s += ",\"matched\":" + std::to_string(r.count);
      break;
    }
  }
  return s + "}";
}

std::string Runtime::records_jsonl() const {
  std::string out;
  for (const Record& r : records_) out += record_json(r) + "\n";
  return out;
}

}  // namespace flotilla::spn
