// The mission summary as JSON and as text.
#include "engine/mission/mission_summary.h"

#include <cstdio>

namespace flotilla::mission {

nlohmann::ordered_json mission_summary_to_json(const MissionStats& s) {
  nlohmann::ordered_json boats = nlohmann::ordered_json::array();
  for (const BoatMissionStats& b : s.boats) {
    boats.push_back({{"name", b.name},
                     {"locations_visited", b.locations_visited},
                     {"idle_s", b.idle_s},
                     {"recharges", b.recharges},
                     {"stranded", b.stranded},
                     {"lost", b.lost}});
  }
  nlohmann::ordered_json marking = nlohmann::ordered_json::object();
  for (const auto& [place, tokens] : s.final_marking) marking[place] = tokens;
  nlohmann::ordered_json clicks = nlohmann::ordered_json::object();
  for (const auto& [action, n] : s.clicks_by_action) clicks[action] = n;
  // A run that did not complete has no completion time (null), never 0 s.
  const nlohmann::ordered_json completion =
      s.completion_time_s ? nlohmann::ordered_json(*s.completion_time_s) : nullptr;
  nlohmann::ordered_json out = {{"plan", s.plan},
                                {"execution", s.execution},
                                {"plan_completed", s.plan_completed},
                                {"completion_time_s", completion},
                                {"locations", s.locations},
                                {"locations_visited", s.locations_visited},
                                {"operator_clicks", s.operator_clicks},
                                {"clicks_by_action", clicks},
                                {"recharges", s.recharges},
                                {"pullouts_begun", s.pullouts_begun},
                                {"alarms", s.alarms},
                                {"plan_starts", s.plan_starts},
                                {"danger_incidents", s.danger_incidents},
                                {"max_inside", s.max_inside},
                                {"inside_at_intervention", s.inside_at_intervention},
                                {"stranded", static_cast<int>(s.stranded_boats.size())},
                                {"stranded_boats", s.stranded_boats},
                                {"lost", static_cast<int>(s.lost_boats.size())},
                                {"lost_boats", s.lost_boats},
                                {"boats", boats},
                                {"final_marking", marking}};
  if (s.help_queue) {  // only with mission.help_queue: other summaries are unchanged
    const HelpQueueStats& h = *s.help_queue;
    out["help_queue"] = {{"requests", h.requests},
                         {"joins", h.joins},
                         {"balks", h.balks},
                         {"failures", h.failures},
                         {"served", h.served},
                         {"total_wait_s", h.total_wait_s},
                         {"total_sojourn_s", h.total_sojourn_s},
                         {"max_queue", h.max_queue},
                         {"requests_by_type", h.requests_by_type},
                         {"balks_by_type", h.balks_by_type},
                         {"failures_by_type", h.failures_by_type}};
  }
  return out;
}

std::string mission_summary_text(const MissionStats& s) {
  std::string out;
  char buf[256];
  std::string status = "not completed";
  if (s.completion_time_s) {
    std::snprintf(buf, sizeof buf, "completed at %.1f s", *s.completion_time_s);
    status = buf;
  }
  std::snprintf(buf, sizeof buf,
                "  mission %s (%s): %s, %d/%d locations, %d clicks, %d recharges, %d alarms\n",
                s.plan.c_str(), s.execution.c_str(), status.c_str(), s.locations_visited,
                s.locations, s.operator_clicks, s.recharges, s.alarms);
  out += buf;
  out += "    clicks:";
  for (const auto& [action, n] : s.clicks_by_action) out += " " + action + "=" + std::to_string(n);
  out += "\n";
  for (const BoatMissionStats& b : s.boats) {
    std::snprintf(buf, sizeof buf,
                  "    %-12s %3d locations visited, idle %7.1f s, %d recharges%s%s%s\n",
                  b.name.c_str(), b.locations_visited, b.idle_s, b.recharges,
                  b.stranded ? ", stranded" : "", b.lost.empty() ? "" : ", ", b.lost.c_str());
    out += buf;
  }
  if (s.help_queue) {
    const HelpQueueStats& h = *s.help_queue;
    std::snprintf(buf, sizeof buf,
                  "    help queue: %d requests, %d joined, %d balked, %d failed, %d served, "
                  "wait %.1f s, sojourn %.1f s, longest queue %d\n",
                  h.requests, h.joins, h.balks, h.failures, h.served, h.total_wait_s,
                  h.total_sojourn_s, h.max_queue);
    out += buf;
  }
  if (!s.final_marking.empty()) {
    out += "    final marking:";
    for (const auto& [place, tokens] : s.final_marking) out += " " + place + "[" + tokens + "]";
    out += "\n";
  }
  return out;
}

}  // namespace flotilla::mission
