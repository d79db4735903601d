// The `sim:` section: fidelity, fixed step, seed, duration and the controller/recorder rates.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "engine/world/read_helpers.h"
#include "engine/world/scenario_sections.h"
#include "engine/world/sim_limits.h"

namespace flotilla::world {
namespace {

// Default physics steps: full 6-DOF needs ~240 Hz for heave/roll/pitch (omega dt ~ 0.07); the
// planar model's fastest mode is surge (time constant ~2 s), so 40 Hz is ample.
constexpr double kFullDt_s = 1.0 / 240.0;
constexpr double kPlanarDt_s = 1.0 / 40.0;
// Above this step the full model's heave and roll are poorly resolved.
constexpr double kFullMaxDt_s = 1.0 / 100.0;

// "1/240" written as a plain scalar; nullopt when the text is not such a fraction.
std::optional<double> parse_fraction(const std::string& s) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double num = std::strtod(a.c_str(), &end_a);
  const double den = std::strtod(b.c_str(), &end_b);
  if (a.empty() || b.empty() || *end_a != '\0' || *end_b != '\0' || den == 0.0) return std::nullopt;
  return num / den;
}

std::optional<double> read_dt(LayeredMap& m) {
  LayeredValue v = m.get("dt_s");
  if (!v.defined()) return std::nullopt;
  std::optional<double> dt;
  if (v.top().is_scalar() && v.top().node().Tag() != "!")
    dt = parse_fraction(v.top().node().Scalar());
  if (!dt) dt = v.top().as_double(m.sink(), m.child("dt_s"));
  if (!dt) return std::nullopt;
  const Bounds bounds = dt_bounds();
  if (!std::isfinite(*dt) || !bounds.contains(*dt)) {
    m.sink().error(v.where(), bounds.violation(m.child("dt_s"), *dt), bounds.hint(*dt));
    return std::nullopt;
  }
  return dt;
}

// Warns when a rate is faster than the physics or does not divide it evenly.
// `dt_where` locates the step when the rate itself was left at its default.
void check_rate(LayeredMap& m, const std::string& key, double rate_hz, double dt_s,
                const SourceLocation& dt_where) {
  const LayeredValue given = m.get(key);
  if (!given.defined() && dt_where.line == 0) return;  // both defaults: 240 / 20 divide evenly
  const double ticks = 1.0 / (rate_hz * dt_s);
  const double physics_hz = 1.0 / dt_s;
  const SourceLocation where = given.defined() ? given.where() : dt_where;
  if (ticks < 1.0 - 1e-9) {
    m.sink().warning(where, m.child(key) + " " + format_number(rate_hz) +
                                " Hz is faster than the physics (" + format_number(physics_hz) +
                                " Hz); it runs every tick");
  } else if (std::abs(ticks - std::round(ticks)) > 1e-6) {
    const double every = std::max(1.0, std::round(ticks));
    m.sink().warning(where, m.child(key) + " " + format_number(rate_hz) +
                                " Hz does not divide the physics rate (" +
                                format_number(physics_hz) + " Hz); it runs every " +
                                format_number(every) + " ticks (" +
                                format_number(physics_hz / every) + " Hz)");
  }
}

}  // namespace

SimSettings read_sim(const LayeredValue& value, DiagnosticSink& sink) {
  SimSettings s;
  if (!value.defined()) return s;
  LayeredMap m(value, sink, "sim");
  if (!m.ok()) return s;
  s.fidelity = m.choice<Fidelity>("fidelity", "fidelity",
                                  {{"full", Fidelity::kFull}, {"planar", Fidelity::kPlanar}})
                   .value_or(s.fidelity);
  s.dt_s = s.fidelity == Fidelity::kFull ? kFullDt_s : kPlanarDt_s;
  const auto dt = read_dt(m);
  if (dt) s.dt_s = *dt;
  if (dt && s.fidelity == Fidelity::kFull && *dt > kFullMaxDt_s) {
    sink.warning(m.get("dt_s").where(),
                 "sim.dt_s " + format_number(*dt) + " s is coarse for full fidelity",
                 "the 6-DOF hull wants about 1/240 s; use fidelity: planar for large steps");
  }
  s.seed = static_cast<std::uint64_t>(
      m.integer("seed", Bounds::non_negative(), static_cast<long long>(s.seed)));
  s.duration_s = m.number("duration_s", period_bounds(), s.duration_s);
  s.control_rate_hz = m.number("control_rate_hz", rate_bounds(), s.control_rate_hz);
  s.record_rate_hz = m.number("record_rate_hz", rate_bounds(), s.record_rate_hz);
  s.stop_when_idle = m.optional_bool("stop_when_idle", s.stop_when_idle);
  s.avoidance = m.optional_bool("avoidance", s.avoidance);
  s.guidance = m.choice<PathGuidance>("guidance", "guidance",
                                      {{"velocity_vector", PathGuidance::kVelocityVector},
                                       {"pivot_turns", PathGuidance::kPivotTurns}});
  const SourceLocation dt_where = dt ? m.get("dt_s").where() : SourceLocation{};
  check_rate(m, "control_rate_hz", s.control_rate_hz, s.dt_s, dt_where);
  check_rate(m, "record_rate_hz", s.record_rate_hz, s.dt_s, dt_where);
  m.finish();
  return s;
}

}  // namespace flotilla::world
