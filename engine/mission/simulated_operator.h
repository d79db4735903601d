// The simulated operator of the thesis' execution model (5.4.1): always takes the correct action
// the plan offers. It selects boats, enters the locations still to visit, triggers the right
// interrupt for an incident with the right boats and ends it when the incident is over (interrupt
// models), or aborts the plan, runs the plan that resolves the incident and starts the plan again
// (standard models). Every action is recorded with its time and counted in clicks by the click
// model of docs/mission-format.md; a reaction delay separates noticing from acting.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/mission/help_queue.h"
#include "engine/mission/mission_control.h"
#include "engine/mission/mission_spec.h"
#include "engine/spn/event.h"

namespace flotilla::mission {

// Interrupt names the operator triggers (the plans' ProxyInterrupt / OperatorInterruptReceived).
inline constexpr const char* kAlarmInterrupt = "manned_boat";
inline constexpr const char* kRechargeInterrupt = "recharge";
inline constexpr const char* kDangerInterrupt = "dangerous_area";
inline constexpr const char* kStationInterrupt = "move_station";

struct AlarmWindow {
  double start_s = 0.0;
  double end_s = 0.0;
};

// Alarm times from the scenario's seed: `count` starts uniform in the window, sorted, then pushed
// apart so each starts at least gap_s after the previous one ended. With `at_progress` the window
// is of progress instead (fractions of the locations visited): the thresholds, drawn the same way
// (start_s holds the threshold, end_s is unused), and the times follow during the run.
std::vector<AlarmWindow> schedule_alarms(const GeneralAlarmSpec& spec, std::uint64_t seed);

// A scheduled pull-out (battery_pullout.count): its time (or progress threshold) and the number
// in [0, 1) that picks the boat among those executing their paths then.
struct ScheduledPullout {
  double at = 0.0;
  double pick = 0.0;
};
// `count` pull-outs uniform in the window (stream `mission/pullouts`), sorted.
std::vector<ScheduledPullout> schedule_pullouts(const PulloutSpec& spec, std::uint64_t seed);

class SimulatedOperator {
 public:
  SimulatedOperator(const MissionSpec& spec, MissionControl& control,
                    std::vector<AlarmWindow> alarms,
                    std::vector<ScheduledPullout> scheduled_pullouts = {});

  // --- What it is shown (called from the runtimes' handlers: it only remembers).
  void on_offer(RunIndex run, const spn::OutputEvent& event);
  // --- What it notices.
  void on_battery_critical(BoatIndex boat);
  void on_recharged(BoatIndex boat);
  void on_area(BoatIndex boat, bool inside);
  void on_run_finished(RunIndex run);
  // --- The help queue (mission.help_queue): the operator acts on a joined request only once the
  // desk has served it; the service time replaces the reaction delay. Battery requests become
  // pull-outs, dangerous-area requests the boat's traversal interrupt (losing connection needs
  // no action: the boat goes on once served).
  void set_help_desk(const HelpDesk* desk) { help_desk_ = desk; }
  void on_help_joined(BoatIndex boat, HelpType type, int request);
  // The boat has a pull-out waiting or under way (a new battery request is not raised then).
  bool pullout_pending(BoatIndex boat) const;

  // Acts on everything due now. Returns true when it did something (the caller then lets the plan
  // runtimes process what it posted and calls again).
  bool update();

  int clicks() const { return clicks_; }
  const std::map<std::string, int>& clicks_by_action() const { return by_action_; }
  int alarms_raised() const { return alarms_raised_; }
  const std::vector<AlarmWindow>& alarms() const { return alarms_; }
  int pullouts_begun() const { return pullouts_begun_; }
  int danger_incidents() const { return danger_count_; }
  int max_inside() const { return max_inside_; }
  const std::vector<int>& inside_at_intervention() const { return inside_at_intervention_; }

 private:
  struct Offer {
    RunIndex run;
    spn::OutputId cause = 0;
    sim::OperatorActionKind answer = sim::OperatorActionKind::kSelectBoats;  // or create_locations
    double seen_s = 0.0;
  };
  struct Alarm {
    AlarmWindow window;
    bool begun = false, triggered = false, ended = false;
    std::optional<RunIndex> assemble_run;  // standard models
  };
  struct Pullout {
    BoatIndex boat;
    double seen_s = 0.0;
    bool handled = false;                  // pulled out (its incident began)
    int number = 0;                        // its incident's number (from 1) once pulled out
    bool over = false;                     // the battery is full again
    std::optional<RunIndex> recharge_run;  // standard models
    std::optional<int> help_request;       // with the help queue: acted on once served
  };
  struct DangerRequest {
    BoatIndex boat;
    int request = 0;
    bool acted = false;
  };

  bool due(double seen_s) const;
  bool ready(const Pullout& p) const;  // due, or served by the help desk
  void act(sim::OperatorActionKind action, int clicks, std::optional<BoatIndex> boat = {},
           const std::string& argument = "");
  void incident(bool begins, sim::IncidentKind kind, std::optional<BoatIndex> boat, int number);
  bool answer_offers();
  bool handle_alarms();
  bool handle_pullouts();
  bool pull_out(Pullout& p);  // the boat goes to recharge now, if the plan lets it
  void begin_pullout(Pullout& p);
  bool progress_reached(double fraction) const;
  void schedule_due_pullouts();
  bool handle_danger();
  bool handle_danger_requests();  // with the help queue: one boat at a time, once served
  bool danger_over();             // ends the incident when every boat sent through is back
  // The dangerous_area interrupt for `proxies` (the boats `sent`), opening the incident if none
  // is on; the action costs one button and the per-boat clicks.
  void send_through_danger(const std::vector<BoatIndex>& sent, std::vector<spn::ProxyId> proxies,
                           spn::OutputId cause);
  bool handle_station();
  bool maybe_restart();
  std::vector<BoatIndex> available_boats() const;
  bool main_blocked() const;  // standard models: something keeps the plan from restarting
  bool alarm_active() const;

  const MissionSpec& spec_;
  MissionControl& control_;
  std::vector<Alarm> alarms_state_;
  std::vector<AlarmWindow> alarms_;
  std::vector<Offer> offers_;
  std::map<std::pair<RunIndex, std::string>, spn::OutputId> proxy_offers_;  // (run, name) -> cause
  std::vector<Pullout> pullouts_;
  std::vector<ScheduledPullout> scheduled_;  // battery_pullout.count: not yet due
  std::size_t next_scheduled_ = 0;
  std::set<BoatIndex> away_;        // boats out of the team (standard models: recharging)
  std::set<BoatIndex> inside_;      // boats inside the dangerous area
  std::set<BoatIndex> traversing_;  // boats sent to the traverse sub-mission (interrupt models)
  bool danger_active_ = false;
  int danger_count_ = 0;
  std::optional<RunIndex> traverse_run_;  // standard models
  bool started_ = false;
  bool station_moved_ = false;
  int clicks_ = 0;
  int alarms_raised_ = 0;
  int pullouts_begun_ = 0;
  int max_inside_ = 0;
  std::vector<int> inside_at_intervention_;
  double alarm_free_from_s_ = 0.0;  // progress-relative alarms: the next starts no earlier
  std::map<std::string, int> by_action_;
  const HelpDesk* help_desk_ = nullptr;
  std::vector<DangerRequest> danger_requests_;
};

}  // namespace flotilla::mission
