// CSV export of boat states at the record rate, one row per boat per sample, for pandas or R:
// time_s,boat,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,speed_mps,battery,thrust_n,mode
#pragma once

#include <fstream>
#include <string>

#include "engine/sim/simulation.h"

namespace flotilla::sim {

class CsvWriter : public StepObserver {
 public:
  CsvWriter(const std::string& path, const Simulation& sim);  // throws when it cannot write
  void on_step(const Simulation& sim, const std::vector<SimEvent>& events) override;
  void finish(const Simulation& sim);

 private:
  void write_rows(const Simulation& sim);
  std::ofstream out_;
  std::string path_;
  int record_divisor_ = 1;
  std::int64_t last_tick_ = -1;
};

}  // namespace flotilla::sim
