// Errors of `mission.help_queue`: each reported as `path:line:col: error: ...` at the offending
// value, one test per message; a learned policy's Q-table is loaded and a mismatching one refused.
#include <gtest/gtest.h>

#include "engine/core/diagnostics.h"
#include "engine/learning/q_table_file.h"
#include "engine/mission/mission_loader.h"
#include "engine/queueing/learners/balking_config.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

const std::string kRoot = test_support::source_dir();

class HelpQueueLoaderError : public ::testing::Test {
 protected:
  // Lines 1-8: a lake with a dock and two boats; `mission:` on line 9, its plan on line 10,
  // `help_queue: <help_queue>` on line 11.
  std::string errors(const std::string& help_queue, const std::string& execution = "") const {
    const std::string model = kRoot + "/models/airboat/airboat.urdf";
    std::string text =
        "format: flotilla-scenario/1\n"
        "world:\n"
        "  water: [[0, 0], [200, 0], [200, 200], [0, 200]]\n"
        "  recharge_stations: [{name: dock, position: [10, 10]}]\n"
        "  locations: [[30, 30], [150, 150]]\n"
        "boats: [{name: a, model: ";
    text += model;
    text += ", position: [20, 20]},\n        {name: b, model: ";
    text += model;
    text += ", position: [40, 20]}]\nsim: {fidelity: planar}\nmission:\n  plan: ";
    text += kRoot;
    text += "/plans/clv_interrupts.yaml\n  help_queue: ";
    text += help_queue;
    text += "\n";
    text += execution;
    dir_.write("s.yaml", text);
    try {
      const MissionScenario s = load_mission_scenario(path_);
      loaded_ = s.mission->help_queue;
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  }
  std::string at(int line, int col) const {
    return path_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
  }
  // A UQ table file as `flotilla learn balking --method uq` writes it (5 boats, defaults), or
  // with the team of `boats` boats.
  std::string uq_table(int boats = 5) const {
    queueing::BalkingSettings settings = queueing::default_balking_settings();
    settings.team.boats = boats;
    queueing::TeamConfig team = settings.team;
    team.events_per_episode = 20;
    const queueing::LearnerConfig lc =
        queueing::learner_config(settings, queueing::LearnMethod::kUq);
    learning::QTableFile f;
    f.schema = queueing::learner_schema(lc, team);
    f.config = queueing::learner_config_pairs(lc, team);
    for (int b = 0; b < boats; ++b) f.tables.emplace_back(2, 18);
    const std::string path = dir_.file("q_uq_seed0.json");
    learning::save_q_tables(path, f);
    if (boats != 5)
      dir_.write("team.yaml", "balking: {team: {boats: " + std::to_string(boats) + "}}\n");
    return path;
  }

  test_support::TempDir dir_{"flotilla-help-err"};
  std::string path_ = dir_.file("s.yaml");
  mutable std::optional<HelpQueueSpec> loaded_;
};

TEST_F(HelpQueueLoaderError, DefaultsAreTable61) {
  ASSERT_EQ(errors("{}"), "");
  ASSERT_TRUE(loaded_.has_value());
  EXPECT_EQ(loaded_->discipline, queueing::Discipline::kFifo);
  EXPECT_EQ(loaded_->policy.kind, HelpPolicyKind::kAlwaysJoin);
  EXPECT_DOUBLE_EQ(loaded_->types[0].p_fail, 0.9);
  EXPECT_DOUBLE_EQ(loaded_->types[1].p_fail, 0.4);
  EXPECT_DOUBLE_EQ(loaded_->types[2].p_fail, 0.2);
  EXPECT_DOUBLE_EQ(loaded_->types[0].service.rate_per_s, 0.27);
}

TEST_F(HelpQueueLoaderError, EveryKeyIsRead) {
  ASSERT_EQ(errors("{discipline: sjf, types: {dangerous_area: {p_fail: 0.5, service: "
                   "{distribution: fixed, time_s: 12}}}, policy: {dynamic_threshold: {alpha: 4, "
                   "beta: 2, cost: beta_times_k}}}"),
            "");
  EXPECT_EQ(loaded_->discipline, queueing::Discipline::kSjf);
  EXPECT_DOUBLE_EQ(loaded_->types[1].p_fail, 0.5);
  EXPECT_EQ(loaded_->types[1].service.distribution, ServiceDistribution::kFixed);
  EXPECT_DOUBLE_EQ(loaded_->types[1].service.fixed_s, 12.0);
  EXPECT_EQ(loaded_->policy.kind, HelpPolicyKind::kDynamicThreshold);
  EXPECT_EQ(loaded_->policy.dt_cost, queueing::ThresholdCost::kBetaTimesK);
}

TEST_F(HelpQueueLoaderError, UnknownDiscipline) {
  const std::string e = errors("{discipline: lifo}");
  EXPECT_NE(e.find(at(11, 28) + "mission.help_queue.discipline: unknown queue discipline 'lifo'"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, UnknownKey) {
  const std::string e = errors("{disciplin: fifo}");
  EXPECT_NE(e.find(at(11, 16) + "unknown key 'disciplin' in mission.help_queue"), std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, UnknownRequestType) {
  const std::string e = errors("{types: {battery: {p_fail: 0.5}}}");
  EXPECT_NE(e.find("unknown key 'battery' in mission.help_queue.types"), std::string::npos) << e;
  EXPECT_NE(e.find(at(11, 24)), std::string::npos) << e;
}

TEST_F(HelpQueueLoaderError, FailureProbabilityIsAProbability) {
  const std::string e = errors("{types: {losing_connection: {p_fail: 1.5}}}");
  EXPECT_NE(e.find(at(11, 52) +
                   "mission.help_queue.types.losing_connection.p_fail must be in [0, 1], got 1.5"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, ServiceRateIsBounded) {
  const std::string e = errors("{types: {battery_recharge: {service: {rate_per_s: 0}}}}");
  EXPECT_NE(e.find(at(11, 65) +
                   "mission.help_queue.types.battery_recharge.service.rate_per_s must be > 0"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, UnknownDistribution) {
  const std::string e = errors("{types: {battery_recharge: {service: {distribution: gamma}}}}");
  EXPECT_NE(e.find("unknown service-time distribution 'gamma'"), std::string::npos) << e;
}

TEST_F(HelpQueueLoaderError, FixedServiceNeedsItsTime) {
  const std::string e = errors("{types: {battery_recharge: {service: {distribution: fixed}}}}");
  EXPECT_NE(e.find("mission.help_queue.types.battery_recharge.service is missing the key "
                   "'time_s'"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, UniformServiceNeedsAnInterval) {
  const std::string e =
      errors("{types: {battery_recharge: {service: {distribution: uniform, min_s: 9, max_s: 3}}}}");
  EXPECT_NE(e.find("mission.help_queue.types.battery_recharge.service.max_s must exceed min_s"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, UnknownPolicyWord) {
  const std::string e = errors("{policy: never}");
  EXPECT_NE(e.find(at(11, 24) + "mission.help_queue.policy: unknown policy 'never'"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, PolicyNeedsExactlyOne) {
  const std::string e = errors("{policy: {naor: {reward: 1}, dynamic_threshold: {}}}");
  EXPECT_NE(e.find("mission.help_queue.policy needs exactly one of naor, dynamic_threshold, "
                   "q_table"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, NaorRewardIsPositive) {
  const std::string e = errors("{policy: {naor: {reward: -1}}}");
  EXPECT_NE(e.find("mission.help_queue.policy.naor.reward"), std::string::npos) << e;
}

TEST_F(HelpQueueLoaderError, NeedsAnInterruptModel) {
  const std::string e = errors("{}", "  execution: standard\n");
  EXPECT_NE(e.find(at(11, 15) + "mission.help_queue needs an interrupt execution model"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, QTableLoads) {
  const std::string table = uq_table();
  ASSERT_EQ(errors("{policy: {q_table: {file: " + table + ", method: uq}}}"), "");
  ASSERT_TRUE(loaded_->policy.q_tables);
  EXPECT_EQ(loaded_->policy.kind, HelpPolicyKind::kQTable);
  EXPECT_EQ(loaded_->policy.q_tables->tables.size(), 5u);
}

TEST_F(HelpQueueLoaderError, QTableNeedsItsMethod) {
  const std::string e = errors("{policy: {q_table: {file: " + uq_table() + "}}}");
  EXPECT_NE(e.find("mission.help_queue.policy.q_table needs method (single, uq or oq)"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, QTableOfAnotherSchemaIsRefused) {
  const std::string e = errors("{policy: {q_table: {file: " + uq_table() + ", method: oq}}}");
  EXPECT_NE(e.find(at(11, 41) + "mission.help_queue.policy.q_table.file: "), std::string::npos)
      << e;
  EXPECT_NE(e.find("observation schema balking/uq"), std::string::npos) << e;
}

TEST_F(HelpQueueLoaderError, MissingQTableFile) {
  const std::string e = errors("{policy: {q_table: {file: nowhere.json, method: oq}}}");
  EXPECT_NE(
      e.find(at(11, 41) + "mission.help_queue.policy.q_table.file: cannot read the Q-table file"),
      std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, FullStateTableIsRefused) {
  const std::string e =
      errors("{policy: {q_table: {file: " + uq_table() + ", method: fullstate}}}");
  EXPECT_NE(e.find("mission.help_queue.policy.q_table: a fullstate table cannot drive a mission"),
            std::string::npos)
      << e;
}

TEST_F(HelpQueueLoaderError, QTableForFewerBoatsIsRefused) {
  const std::string table = uq_table(1);
  const std::string e =
      errors("{policy: {q_table: {file: " + table + ", method: uq, config: team.yaml}}}");
  EXPECT_NE(e.find("mission.help_queue.policy.q_table: the table was trained for 1 boats, the "
                   "mission has 2"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace flotilla::mission
