// Model loading for a scenario.
#include "engine/sim/scenario_setup.h"

#include <map>

#include "engine/core/diagnostics.h"

namespace flotilla::sim {

std::vector<std::shared_ptr<const model::BoatModel>> load_boat_models(
    const world::ScenarioSpec& scenario) {
  std::map<std::string, std::shared_ptr<const model::BoatModel>> by_path;
  std::vector<Diagnostic> problems;
  std::vector<std::shared_ptr<const model::BoatModel>> out;
  for (const world::BoatSpec& b : scenario.boats) {
    auto it = by_path.find(b.model_path);
    if (it == by_path.end()) {
      std::shared_ptr<const model::BoatModel> m;
      try {
        m = std::make_shared<const model::BoatModel>(model::load_boat_model(b.model_path));
      } catch (const LoadError& e) {
        problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
        problems.push_back(
            Diagnostic{Severity::kNote, b.where, "in the model of boat '" + b.name + "'", ""});
      }
      it = by_path.emplace(b.model_path, m).first;
    }
    out.push_back(it->second);
  }
  if (!problems.empty()) throw LoadError(problems);
  return out;
}

double default_dt_s(world::Fidelity fidelity) {
  return fidelity == world::Fidelity::kFull ? 1.0 / 240.0 : 1.0 / 40.0;
}

}  // namespace flotilla::sim
