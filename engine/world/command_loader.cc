// Scripted boat commands: goto, path, station_keep and stop at given times, sorted by time.
#include <algorithm>
#include <map>

#include "engine/world/read_helpers.h"
#include "engine/world/scenario_sections.h"
#include "engine/world/sim_limits.h"
#include "engine/world/world_validator.h"

namespace flotilla::world {
namespace {

const std::vector<std::string> kActions = {"goto", "path", "station_keep", "stop"};

// Every named point of the world a command may refer to by name.
std::map<std::string, Vec2> named_points(const WorldSpec& w) {
  std::map<std::string, Vec2> out;
  for (const auto* list : {&w.recharge_stations, &w.assembly_points, &w.locations}) {
    for (const NamedPoint& p : *list) out.emplace(p.name, p.position_m);
  }
  if (w.base_station) out.emplace(w.base_station->name, w.base_station->position_m);
  return out;
}

class CommandReader {
 public:
  CommandReader(const WorldSpec& world, const std::vector<BoatSpec>& boats, const SimSettings& sim,
                DiagnosticSink& sink)
      : world_(world), sim_(sim), sink_(sink), points_(named_points(world)) {
    for (const BoatSpec& b : boats) boat_names_.push_back(b.name);
  }

  std::optional<CommandSpec> read(const YamlValue& v, const std::string& what) {
    LayeredMap m(LayeredValue(v), sink_, what);
    if (!m.ok()) return std::nullopt;
    CommandSpec c;
    c.where = v.where();
    bool good = read_time(m, &c);
    good = read_boat(m, &c) && good;
    good = read_action(m, &c) && good;
    c.speed_mps = read_bounded(m, "speed_mps", Bound::kPositive, false);
    if (m.get("speed_mps").defined() && !c.speed_mps) good = false;
    c.radius_m = read_bounded(m, "radius_m", Bound::kPositive, false);
    if (m.get("radius_m").defined() && !c.radius_m) good = false;
    if (good && c.kind == CommandKind::kStop && (c.speed_mps || c.radius_m)) {
      sink_.warning(c.where, what + ": speed_mps and radius_m have no effect on stop");
    }
    good = read_hold(m, &c, good) && good;
    m.finish();
    if (!good) return std::nullopt;
    return c;
  }

 private:
  bool read_time(LayeredMap& m, CommandSpec* c) {
    LayeredValue t = m.get("time_s");
    if (!t.defined()) return true;  // 0: at the start
    auto v = t.top().as_double(sink_, m.child("time_s"), time_bounds());
    if (!v) return false;
    if (*v > sim_.duration_s) {
      sink_.warning(t.where(), "command at " + format_number(*v) +
                                   " s comes after the end of the run (" +
                                   format_number(sim_.duration_s) + " s) and never runs");
    }
    c->time_s = *v;
    return true;
  }

  // `hold: true` on goto and path (read after the action, which it needs: `action_known`).
  bool read_hold(LayeredMap& m, CommandSpec* c, bool action_known) {
    LayeredValue h = m.get("hold");
    if (!h.defined()) return true;
    auto on = h.top().as_bool(sink_, m.child("hold"));
    if (!on) return false;
    if (action_known && c->kind != CommandKind::kGoto && c->kind != CommandKind::kPath) {
      sink_.error(h.where(), m.child("hold") + " is for goto and path",
                  "a boat told to station_keep holds already; one told to stop drifts");
      return false;
    }
    c->hold = *on;
    return true;
  }

  bool read_boat(LayeredMap& m, CommandSpec* c) {
    LayeredValue b = m.required("boat");
    if (!b.defined()) return false;
    auto name = b.top().as_string(sink_, m.child("boat"));
    if (!name) return false;
    if (std::find(boat_names_.begin(), boat_names_.end(), *name) == boat_names_.end()) {
      sink_.error(b.where(), "unknown boat '" + *name + "'", did_you_mean(*name, boat_names_));
      return false;
    }
    c->boat = *name;
    return true;
  }

  bool read_action(LayeredMap& m, CommandSpec* c) {
    std::vector<std::pair<std::string, LayeredValue>> given;
    for (const std::string& key : kActions) {
      LayeredValue v = m.get(key);
      if (v.defined()) given.emplace_back(key, v);
    }
    if (given.size() != 1) {
      sink_.error(given.size() > 1 ? given[1].second.where() : m.where(),
                  m.what() + (given.empty() ? " has no action" : " has more than one action"),
                  "give exactly one of goto, path, station_keep or stop");
      return false;
    }
    const auto& [key, v] = given.front();
    const std::string what = m.child(key);
    if (key == "stop") {
      auto on = v.top().as_bool(sink_, what);
      if (on && !*on) sink_.error(v.where(), what + " must be true (or leave the command out)");
      c->kind = CommandKind::kStop;
      return on && *on;
    }
    c->kind = key == "goto"   ? CommandKind::kGoto
              : key == "path" ? CommandKind::kPath
                              : CommandKind::kStationKeep;
    if (key == "path") return read_path(v.top(), what, c);
    if (is_point_list(v.top())) {
      sink_.error(v.where(),
                  what + " takes one point, got a list of " +
                      std::to_string(v.top().node().size()) + " points",
                  key == "goto" ? "use path: for several waypoints" : "give one [x, y] or name");
      return false;
    }
    auto p = read_point(v.top(), what);
    if (!p) return false;
    c->points_m.push_back(*p);
    return true;
  }

  // A sequence whose first item is itself a point (a list or a name), not a coordinate.
  static bool is_point_list(const YamlValue& v) {
    if (!v.is_sequence() || v.node().size() == 0) return false;
    const YAML::Node first = v.node()[0];
    return first.IsSequence() || (first.IsScalar() && !is_number(first.Scalar()));
  }

  static bool is_number(const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size();
  }

  bool read_path(const YamlValue& v, const std::string& what, CommandSpec* c) {
    if (v.is_sequence() && v.node().size() > 0 && !is_point_list(v)) {
      sink_.error(v.where(), what + " must be a list of points, got a single point",
                  "write path: [[x1, y1], [x2, y2], ...] or use goto: for one point");
      return false;
    }
    const auto items = v.elements(sink_, what);
    if (v.is_sequence() && items.empty()) {
      sink_.error(v.where(), what + " needs at least 1 point, got 0");
      return false;
    }
    bool good = v.is_sequence();
    for (std::size_t i = 0; i < items.size(); ++i) {
      auto p = read_point(items[i], what + "[" + std::to_string(i) + "]");
      if (p) {
        c->points_m.push_back(*p);
      } else {
        good = false;
      }
    }
    return good;
  }

  // [x, y] or the name of a world point; must lie on the water.
  std::optional<Vec2> read_point(const YamlValue& v, const std::string& what) {
    std::optional<Vec2> p;
    if (v.is_scalar() && !is_number(v.node().Scalar())) {
      const std::string& name = v.node().Scalar();
      auto it = points_.find(name);
      if (it == points_.end()) {
        std::vector<std::string> names;
        for (const auto& [n, xy] : points_) names.push_back(n);
        sink_.error(v.where(), "unknown point '" + name + "' in " + what,
                    names.empty() ? "the world has no named points; give [x, y]"
                                  : did_you_mean(name, names));
        return std::nullopt;
      }
      p = it->second;
    } else {
      p = read_vec2(v, sink_, what);
      if (!p) return std::nullopt;
    }
    if (auto why = land_reason(world_, *p)) {
      sink_.error(v.where(), what + " " + format_point(*p) + " is on land: " + *why,
                  "a boat can never reach it; the nearest shore is " +
                      format_number(distance_to_land(world_, *p)) + " m away");
      return std::nullopt;
    }
    return p;
  }

  const WorldSpec& world_;
  const SimSettings& sim_;
  DiagnosticSink& sink_;
  std::map<std::string, Vec2> points_;
  std::vector<std::string> boat_names_;
};

// Warns about path legs that cross an island or obstacle (the boat would run aground there).
void warn_blocked_legs(const CommandSpec& c, const WorldSpec& w, const std::string& what,
                       DiagnosticSink& sink) {
  if (c.kind != CommandKind::kPath) return;
  const auto& pts = c.points_m;
  const auto& shore = w.water.points;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    for (std::size_t j = 0; j < shore.size(); ++j) {
      if (segments_intersect(pts[i], pts[i + 1], shore[j], shore[(j + 1) % shore.size()])) {
        sink.warning(c.where,
                     what + ": the leg from point " + std::to_string(i) + " to " +
                         std::to_string(i + 1) + " crosses the shore",
                     "the boat will run aground there; add a waypoint around it");
        break;
      }
    }
    for (const auto* list : {&w.islands, &w.obstacles}) {
      for (const Obstacle& o : *list) {
        if (segment_hits_polygon(o.polygon, pts[i], pts[i + 1])) {
          sink.warning(c.where,
                       what + ": the leg from point " + std::to_string(i) + " to " +
                           std::to_string(i + 1) + " crosses '" + o.name + "'",
                       "the boat will run aground there; add a waypoint around it");
        }
      }
    }
  }
}

}  // namespace

std::vector<CommandSpec> read_commands(const LayeredValue& value, const WorldSpec& world,
                                       const std::vector<BoatSpec>& boats, const SimSettings& sim,
                                       DiagnosticSink& sink) {
  std::vector<CommandSpec> out;
  if (!value.defined()) return out;
  CommandReader reader(world, boats, sim, sink);
  const auto items = value.top().elements(sink, "commands");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string what = "commands[" + std::to_string(i) + "]";
    auto c = reader.read(items[i], what);
    if (!c) continue;
    warn_blocked_legs(*c, world, what, sink);
    for (const CommandSpec& other : out) {
      if (other.boat == c->boat && other.time_s == c->time_s) {
        sink.warning(c->where, "boat '" + c->boat + "' gets two commands at " +
                                   format_number(c->time_s) + " s; this later one replaces it");
      }
    }
    out.push_back(std::move(*c));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const CommandSpec& a, const CommandSpec& b) { return a.time_s < b.time_s; });
  return out;
}

}  // namespace flotilla::world
