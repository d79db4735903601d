// The figure experiments (Figs. 6.1-6.16): the block means of a curve, figure shapes, results
// independent of the thread count, Q-tables loaded from files (and refused on a schema mismatch),
// and Fig. 6.8's ordering at the spec's run lengths (LocalState-OQ ahead of FIFO on idle time).
#include "engine/queueing/learners/balking_figures.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/diagnostics.h"
#include "engine/learning/q_table_file.h"
#include "engine/stats/descriptive.h"
#include "engine/stats/t_test.h"
#include "tests/support/temp_dir.h"

namespace flotilla::queueing {
namespace {

using ::testing::HasSubstr;

TEST(BalkingFigures, BlockCurveIsTheMeanAndSemOverSeedsOfBlockMeans) {
  // Two seeds, five episodes, blocks of two: the last block has one episode.
  const CurveSeries s{"x", {{1, 3, 5, 7, 9}, {3, 5, 7, 9, 11}}};
  const std::vector<CurveBlock> b = block_curve(s, 2);
  ASSERT_EQ(b.size(), 3U);
  EXPECT_EQ(b[0].first_episode, 0);
  EXPECT_EQ(b[0].episodes, 2);
  EXPECT_DOUBLE_EQ(b[0].mean, 3.0);  // seed means 2 and 4
  EXPECT_DOUBLE_EQ(b[0].sem, 1.0);   // sd sqrt(2), over sqrt(2)
  EXPECT_EQ(b[2].first_episode, 4);
  EXPECT_EQ(b[2].episodes, 1);
  EXPECT_DOUBLE_EQ(b[2].mean, 10.0);
  EXPECT_DOUBLE_EQ(window_mean(s, 3, 5), 9.0);
  EXPECT_THROW(block_curve(s, 0), std::invalid_argument);
}

FigureOptions small(int jobs) {
  FigureOptions o;
  o.training_seeds = 3;
  o.test_runs = 7;
  o.episodes = 300;
  o.switch_at = 150;
  o.jobs = jobs;
  o.noise_levels = {0.0, 0.5};
  return o;
}

TEST(BalkingFigures, CurveFiguresHaveOneSeriesPerModelOrMix) {
  FigureLab lab(default_balking_settings(), small(1));
  const CurveFigure f2 = lab.curve("6.2");
  ASSERT_EQ(f2.series.size(), 3U);
  EXPECT_EQ(f2.series[2].label, "LocalState-OQ");
  ASSERT_EQ(f2.series[0].reward.size(), 3U);
  EXPECT_EQ(f2.series[0].reward[0].size(), 300U);
  EXPECT_EQ(f2.switch_at, -1);
  const CurveFigure f5 = lab.curve("6.5");
  EXPECT_EQ(f5.series.size(), 5U);
  EXPECT_EQ(f5.switch_at, 150);
  // Before the switch every mix trains in the same environment on the same seeds.
  EXPECT_EQ(f5.series[0].reward[1][149], f5.series[4].reward[1][149]);
  EXPECT_NE(f5.series[0].reward[1], f5.series[4].reward[1]);
  EXPECT_THROW(lab.curve("6.6"), std::invalid_argument);
  EXPECT_THROW(lab.bars("6.5"), std::invalid_argument);
}

TEST(BalkingFigures, BarsAreTheSameForAnyJobs) {
  FigureLab one(default_balking_settings(), small(1));
  FigureLab two(default_balking_settings(), small(2));
  for (const char* id : {"6.8", "6.9", "6.16"}) {
    const BarFigure a = one.bars(id);
    const BarFigure b = two.bars(id);
    ASSERT_EQ(a.bars.size(), b.bars.size()) << id;
    for (std::size_t i = 0; i < a.bars.size(); ++i) {
      EXPECT_EQ(a.bars[i].label, b.bars[i].label);
      EXPECT_EQ(a.bars[i].runs, b.bars[i].runs) << id << " " << a.bars[i].label;
    }
  }
  const BarFigure f8 = one.bars("6.8");
  ASSERT_EQ(f8.bars.size(), 5U);
  EXPECT_EQ(f8.metric, "idle_s");
  EXPECT_EQ(f8.bars[0].label, "FIFO");
  EXPECT_EQ(f8.bars[0].runs.size(), 7U);
  const BarFigure f16 = one.bars("6.16");
  ASSERT_EQ(f16.bars.size(), 4U);
  // 35 events get 35 tasks: the run is not cut at the 30 tasks of the training team.
  EXPECT_NE(f16.bars[2].runs, f16.bars[3].runs);
}

TEST(BalkingFigures, NoiseChangesTheEnvironmentOnlyAboveLevelZero) {
  FigureLab lab(default_balking_settings(), small(1));
  const BarFigure mu = lab.bars("6.12");         // noise on mu, idle time
  const BarFigure lam = lab.bars("6.14");        // noise on lambda, idle time
  EXPECT_EQ(mu.bars[0].runs, lam.bars[0].runs);  // both "main": the nominal environment
  EXPECT_NE(mu.bars[1].runs, mu.bars[0].runs);
  EXPECT_NE(mu.bars[1].runs, lam.bars[1].runs);
}

TEST(BalkingFigures, LearnersLoadFromFilesAndASchemaMismatchIsRefused) {
  test_support::TempDir dir("flotilla-figures");
  FigureLab trained(default_balking_settings(), small(1));
  // Write OQ tables as `flotilla learn balking` does, then load them into a second lab.
  const BalkingSettings settings = default_balking_settings();
  const LearnerConfig oq = learner_config(settings, LearnMethod::kOq);
  const TeamConfig team = trained.training_team(LearnMethod::kOq);
  for (int k = 0; k < 3; ++k) {
    const TrainingResult r = train_learner(oq, team, TrainingSchedule{300, -1, 0.0, {}},
                                           derive_seed(1, "learn/seed" + std::to_string(k)));
    learning::save_q_tables(dir.file("q_oq_seed" + std::to_string(k) + ".json"),
                            {learner_schema(oq, team), learner_config_pairs(oq, team), r.tables});
  }
  FigureOptions from_files = small(1);
  from_files.q_table_dir = dir.path();
  FigureLab loaded(settings, from_files);
  // The same seeds and episodes: the loaded tables test exactly as the trained ones.
  EXPECT_EQ(loaded.bars("6.9").bars[1].runs, trained.bars("6.9").bars[1].runs);

  // A UQ table under an OQ name: refused, naming the file and both schemas.
  const LearnerConfig uq = learner_config(settings, LearnMethod::kUq);
  const TrainingResult r = train_learner(uq, team, TrainingSchedule{50, -1, 0.0, {}}, 5);
  learning::save_q_tables(dir.file("q_oq_seed1.json"),
                          {learner_schema(uq, team), learner_config_pairs(uq, team), r.tables});
  FigureLab mismatched(settings, from_files);
  try {
    mismatched.bars("6.9");
    FAIL() << "a UQ table was read as OQ";
  } catch (const LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("q_oq_seed1.json"));
    EXPECT_THAT(e.what(), HasSubstr("observation schema"));
    EXPECT_THAT(e.what(), HasSubstr("is not the"));
  }
}

// Fig. 6.8 at the spec's lengths (10 training seeds x 5000 episodes) with 200 test runs, so the
// SEM of each bar is a few percent of the FIFO mean: LocalState-OQ must be ahead of FIFO.
TEST(BalkingFigures, Fig68LocalStateOqIdlesLessThanFifo) {
  FigureOptions o;
  o.test_runs = 200;
  o.jobs = 2;
  FigureLab lab(default_balking_settings(), o);
  const BarFigure f = lab.bars("6.8");
  ASSERT_EQ(f.bars[0].label, "FIFO");
  ASSERT_EQ(f.bars[4].label, "LocalState-OQ");
  const auto t = stats::welch_t_test(f.bars[4].runs, f.bars[0].runs);
  ASSERT_TRUE(t.has_value());
  EXPECT_LT(stats::mean(f.bars[4].runs), stats::mean(f.bars[0].runs));
  EXPECT_LT(t->p, 0.001) << "t = " << t->t;
}

}  // namespace
}  // namespace flotilla::queueing
