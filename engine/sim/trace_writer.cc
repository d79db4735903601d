// JSON Lines trace writing.
#include "engine/sim/trace_writer.h"

#include <cmath>
#include <stdexcept>

#include "engine/sim/trace_json.h"

namespace flotilla::sim {

using nlohmann::json;

TraceHeader make_trace_header(const Simulation& sim) {
  const world::ScenarioSpec& sc = sim.scenario();
  TraceHeader h;
  h.scenario_name = sc.name;
  h.scenario_path = sc.source_path;
  h.seed = sc.sim.seed;
  h.fidelity = sc.sim.fidelity;
  h.dt_s = sim.dt_s();
  h.record_rate_hz = sc.sim.record_rate_hz;
  h.duration_s = sc.sim.duration_s;
  for (int i = 0; i < sim.boat_count(); ++i) {
    h.boats.push_back({sim.boat_name(i), sim.boat_model(i).name,
                       sc.boats[static_cast<std::size_t>(i)].model_path});
  }
  h.world = sc.world;
  return h;
}

TraceSample make_trace_sample(const Simulation& sim) {
  TraceSample s;
  s.tick = sim.tick();
  s.time_s = sim.time_s();
  s.boats.reserve(static_cast<std::size_t>(sim.boat_count()));
  for (int i = 0; i < sim.boat_count(); ++i) {
    const physics::BoatKinematics k = sim.kinematics(i);
    const physics::ActuatorState& a = sim.actuators(i);
    const Battery& b = sim.battery(i);
    TraceBoatState st;
    st.x_m = k.position_m.x();
    st.y_m = k.position_m.y();
    st.z_m = k.position_m.z();
    st.roll_rad = k.roll_rad;
    st.pitch_rad = k.pitch_rad;
    st.yaw_rad = k.yaw_rad;
    st.vx_mps = k.velocity_world_mps.x();
    st.vy_mps = k.velocity_world_mps.y();
    st.vz_mps = k.velocity_world_mps.z();
    st.p_radps = k.angular_body_radps.x();
    st.q_radps = k.angular_body_radps.y();
    st.r_radps = k.angular_body_radps.z();
    st.speed_mps = k.ground_speed_mps();
    st.thrust0_n = a.thrust_n[0];
    st.thrust1_n = a.thrust_n[1];
    st.fan0_rps = a.fan_speed_rps[0];
    st.fan1_rps = a.fan_speed_rps[1];
    st.vector_angle_rad = a.vector_angle_rad;
    st.battery_level = b.level();
    st.battery_fraction = b.fraction();
    st.mode = static_cast<int>(sim.controller(i).mode());
    s.boats.push_back(st);
  }
  return s;
}

TraceWriter::TraceWriter(const std::string& path, const Simulation& sim) : path_(path) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write trace file '" + path + "'");
  record_divisor_ = sim.record_divisor();
  write_line(header_to_json(make_trace_header(sim)).dump());
  write_sample(sim);
}

TraceWriter::~TraceWriter() = default;

void TraceWriter::write_line(const std::string& line) {
  out_ << line << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing trace file '" + path_ + "' failed");
}

void TraceWriter::write_sample(const Simulation& sim) {
  const TraceSample s = make_trace_sample(sim);
  json boats = json::array();
  for (const auto& b : s.boats) boats.push_back(boat_state_to_json(b));
  write_line(json{{"type", "sample"}, {"tick", s.tick}, {"t", s.time_s}, {"boats", boats}}.dump());
}

void TraceWriter::on_step(const Simulation& sim, const std::vector<SimEvent>& events) {
  if (finished_) return;
  for (const SimEvent& e : events) {
    write_line(sim_event_to_json(e, e.boat >= 0 ? sim.boat_name(e.boat) : std::string()).dump());
  }
  for (const MissionRecord& r : sim.last_mission_records()) {
    write_line(mission_record_to_json(r).dump());
  }
  if (sim.tick() % record_divisor_ == 0) write_sample(sim);
}

void TraceWriter::finish(const Simulation& sim, const std::string& reason) {
  if (finished_) return;
  if (sim.tick() % record_divisor_ != 0) write_sample(sim);  // the final state is always recorded
  write_line(
      json{{"type", "end"}, {"tick", sim.tick()}, {"t", sim.time_s()}, {"reason", reason}}.dump());
  finished_ = true;
}

}  // namespace flotilla::sim
