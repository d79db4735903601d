// The plan runtime: runs missions (root plan instances) of a PlanLibrary on simulated time. Output
// events go to handlers registered by class; input events are posted into an unbounded queue and
// processed in order, each followed by the deterministic firing cascade of docs/spn-semantics.md.
//
// Hook for the simulation loop: call advance_to(sim_time_s) once per control tick. It processes
// queued events, expires timers in simulated time, and returns; nothing reads the wall clock.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/core/state_hasher.h"
#include "engine/spn/event.h"
#include "engine/spn/net.h"
#include "engine/spn/recorder.h"
#include "engine/spn/runtime_state.h"

namespace flotilla::spn {

struct RuntimeOptions {
  bool record = true;  // keep Records (every event, output, firing and marking change)
  // Safety net against plans that fire forever without waiting for an event (e.g. an `add` loop):
  // after this many firings in one cascade the mission is aborted and a kError record written.
  int max_firings_per_cascade = 100000;
};

class Runtime {
 public:
  using OutputHandler = std::function<void(const OutputEvent&)>;

  explicit Runtime(std::shared_ptr<const PlanLibrary> library, RuntimeOptions options = {});

  // Handlers for output events, by class (several per class run in registration order). Handlers
  // may call post() and the const queries; other calls from inside a handler throw
  // std::logic_error. Throws std::invalid_argument for a class that is not an output class.
  void on_output(const std::string& class_name, OutputHandler handler);

  // A boat's proxy joins (at any time). Running missions whose plan has a join_place get its token
  // there. Throws std::invalid_argument for a duplicate name.
  ProxyId add_proxy(const std::string& name);

  // Starts a mission of the root plan: initial marking = 1 generic token, one proxy token per
  // joined proxy and one task token per plan task, all in the start place.
  InstanceId start();

  // Queues an input event (processed by advance_to / run_pending). Throws std::invalid_argument
  // for an unknown class, a field the class does not declare, a field of the wrong type, or an
  // unknown proxy/task id.
  void post(InputEvent event);
  // Processes every queued event (and what they cause) at the current time.
  void run_pending();
  // Processes queued events and timers up to `sim_time_s` (>= now_s(), else std::invalid_argument).
  void advance_to(double sim_time_s);
  double now_s() const { return state_.now_s; }

  // Mission control (root instances; std::invalid_argument for other ids).
  void abort(InstanceId mission);
  void complete(InstanceId mission);
  // Soft restart: back to the initial marking; variables, task allocations kept.
  void soft_restart(InstanceId mission);
  // Hard restart: back to the initial marking with variables at their initial values and task
  // allocations cleared (global variables are shared and kept).
  void hard_restart(InstanceId mission);

  // Queries.
  const PlanLibrary& library() const { return *library_; }
  InstanceStatus status(InstanceId instance) const;
  const InstanceState& instance(InstanceId id) const;
  std::vector<InstanceId> children(InstanceId id) const;  // live sub-mission instances
  // Tokens in a place of an instance, oldest first (std::invalid_argument for an unknown place).
  std::vector<Token> tokens(InstanceId instance, const std::string& place) const;
  // Compact text of a place's tokens: "G P:boat0 P:boat1" (proxy tokens by name, tasks as T:name).
  std::string marking_text(InstanceId instance, const std::string& place) const;
  const Value& variable(InstanceId instance, const std::string& name) const;
  const Value& global(const std::string& name) const;
  const std::string& proxy_name(ProxyId id) const;
  ProxyId find_proxy(const std::string& name) const;  // -1 when unknown
  std::size_t proxy_count() const { return state_.proxies.size(); }
  TaskId task(InstanceId instance, const std::string& name) const;  // -1 when unknown
  const TaskState& task_state(TaskId id) const;
  std::size_t live_outputs() const { return state_.outputs.size(); }  // matchable output events
  std::size_t queued_events() const { return state_.queue.size(); }

  // Sets a variable of an instance (or a global) from C++, e.g. a station position the mission
  // layer knows. std::invalid_argument for an unknown name or a value of another type.
  void set_variable(InstanceId instance, const std::string& name, Value value);
  void set_global(const std::string& name, Value value);

  // The armed transitions that would hear an observation of `class_name` now (for a simulated
  // operator: which named interrupts are offered), in matching order.
  struct Listener {
    InstanceId instance = 0;
    std::string plan;
    std::string transition;
    std::vector<std::pair<std::string, Value>> where;  // the transition's field filters
  };
  std::vector<Listener> listeners(const std::string& class_name) const;

  // For a plan verifier (docs/spn-semantics.md, "Using the rules"): whether a transition of a
  // running instance is enabled now (R10), by the same code the cascade uses; and the output
  // events and sub-mission return channels that can be answered now (R8, R15), in id order.
  bool is_enabled(InstanceId instance, int transition) const;
  std::vector<OutputId> answerable_outputs() const;

  // Snapshot / restore of the full state (handlers and records are not part of it).
  RuntimeState snapshot() const { return state_; }
  const RuntimeState& state() const { return state_; }  // read without a copy (the verifier)
  void restore(const RuntimeState& state);
  // Feeds that full state to `out` (runtime_state_hash.cc), e.g. for Simulation::state_hash().
  void append_state(StateHasher& out) const;

  const std::vector<Record>& records() const { return records_; }
  void clear_records() { records_.clear(); }
  // One JSON object per record and line.
  std::string records_jsonl() const;
  std::string record_json(const Record& r) const;

  // Replay support (see replay.h): deliver a recorded event at its time, bypassing the queue, with
  // timers never expiring on their own (recorded TimerExpired events stand in for them).
  void set_replaying(bool replaying) { replaying_ = replaying; }
  void replay_event(const Record& received);

 private:
  // runtime.cc
  InstanceState& inst(InstanceId id) { return state_.instances[id - 1]; }
  const InstanceState& inst(InstanceId id) const { return state_.instances[id - 1]; }
  const PlanModel& plan_of(const InstanceState& s) const {
    return library_->plans[static_cast<std::size_t>(s.plan)];
  }
  void require_idle(const char* what) const;
  void require_mission(InstanceId id, const char* what) const;
  // Checks and records a mission command (abort, complete, soft/hard restart) before it runs.
  void begin_command(InstanceId mission, const char* name);
  void restart(InstanceId mission, bool hard);
  InstanceId create_instance(int plan, InstanceId parent, int parent_place, int parent_submission,
                             SubMissionMode mode);
  void enter_initial_marking(InstanceId id);
  void stop_instance(InstanceId id, InstanceStatus status);
  void reset_instance(InstanceId id, bool hard);
  void retire(InstanceId id);
  Value& var_slot(InstanceState& s, int variable);
  void deliver(const std::shared_ptr<const InputEvent>& event, ClassId class_id);
  bool where_matches(const InputEventSpec& spec, const InputEvent& ev) const;
  void receive(InstanceId id, int transition, int slot, const InputEvent& ev,
               const std::vector<ProxyId>& proxies);
  bool holds_relevant(const InstanceState& s, const TransitionSpec& ts,
                      const std::vector<ProxyId>& proxies, const std::vector<TaskId>& tasks) const;
  void open_static_channel(InstanceId child);
  void run_commands();
  void drain();
  void record(Record r);
  std::string token_text(const Token& t) const;

  // firing.cc
  void cascade();
  bool enabled(const InstanceState& s, int transition) const;
  bool requirement_holds(const InstanceState& s, const PlaceState& place, int place_index,
                         const InRequirement& r, const std::vector<ProxyId>& proxies,
                         const std::vector<TaskId>& tasks) const;
  bool token_matches(const InstanceState& s, const Token& t, Criterion c, int task_index,
                     const std::vector<ProxyId>& proxies, const std::vector<TaskId>& tasks) const;
  bool tokens_free(const InstanceState& s, const TransitionSpec& ts,
                   const FiringMoves& moves) const;
  FiringMoves firing_moves(const InstanceState& s, const TransitionSpec& ts,
                           const std::vector<ProxyId>& proxies,
                           const std::vector<TaskId>& tasks) const;
  std::vector<ReturnedToken> returned_tokens(const InstanceState& s, int place) const;
  void fire(InstanceId id, int transition);
  void enter_place(InstanceId id, int place, std::vector<Token> tokens);
  void remove_tokens(InstanceId id, int place, const std::vector<char>& remove);
  void settle_place(InstanceId id, int place);
  void forget_returned(InstanceId id, const Token& token);
  void emit(InstanceId id, int place, const OutputEventSpec& spec, const std::vector<Token>& tokens,
            PlaceEntry& entry);
  void finish_instance(InstanceId id, const std::vector<Token>& tokens);
  void arm(InstanceId id, int transition);
  void disarm(InstanceId id, int transition);
  void add_candidate(InstanceId id, int transition);
  void add_candidates(InstanceId id, const std::vector<int>& transitions);

  std::shared_ptr<const PlanLibrary> library_;
  RuntimeOptions options_;
  RuntimeState state_;
  std::vector<std::vector<OutputHandler>> handlers_;  // by ClassId
  std::vector<Record> records_;
  std::vector<TransitionKey> candidates_;  // transitions to check, sorted: the firing order
  std::vector<std::pair<Builtin, InstanceId>> commands_;  // builtin mission commands to run
  bool busy_ = false;                                     // inside a handler or a cascade
  bool replaying_ = false;
};

}  // namespace flotilla::spn
