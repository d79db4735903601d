// CSV rows with full double precision (round-trips exactly).
#include "engine/sim/csv_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace flotilla::sim {

CsvWriter::CsvWriter(const std::string& path, const Simulation& sim) : path_(path) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write CSV file '" + path + "'");
  record_divisor_ = sim.record_divisor();
  out_ << "time_s,boat,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,speed_mps,battery,thrust_n,mode\n";
  write_rows(sim);
}

void CsvWriter::write_rows(const Simulation& sim) {
  char buf[512];
  for (int i = 0; i < sim.boat_count(); ++i) {
    const physics::BoatKinematics k = sim.kinematics(i);
    const physics::ActuatorState& a = sim.actuators(i);
    std::snprintf(buf, sizeof buf,
                  "%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s\n",
                  sim.time_s(), sim.boat_name(i).c_str(), k.position_m.x(), k.position_m.y(),
                  k.position_m.z(), k.roll_rad, k.pitch_rad, k.yaw_rad, k.ground_speed_mps(),
                  sim.battery(i).fraction(), a.thrust_n[0] + a.thrust_n[1],
                  to_string(sim.controller(i).mode()));
    out_ << buf;
  }
  out_.flush();
  last_tick_ = sim.tick();
  if (!out_) throw std::runtime_error("writing CSV file '" + path_ + "' failed");
}

void CsvWriter::on_step(const Simulation& sim, const std::vector<SimEvent>& /*events*/) {
  if (sim.tick() % record_divisor_ == 0) write_rows(sim);
}

void CsvWriter::finish(const Simulation& sim) {
  if (sim.tick() != last_tick_) write_rows(sim);
}

}  // namespace flotilla::sim
