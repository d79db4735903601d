// The closed forms against the worked examples of the spec (section 5), computed independently.
#include "engine/queueing/closed_forms.h"

#include <gtest/gtest.h>

namespace flotilla::queueing {
namespace {

TEST(ClosedForms, Mm1AtTheThesisLoad) {
  const QueueMeasures m = mm1(0.25, 0.27);
  EXPECT_NEAR(m.l, 12.5, 1e-9);
  EXPECT_NEAR(m.lq, 11.574074, 1e-6);
  EXPECT_NEAR(m.w, 50.0, 1e-9);
  EXPECT_NEAR(m.wq, 46.296296, 1e-6);
  EXPECT_NEAR(m.p0, 0.0740741, 1e-7);
}

TEST(ClosedForms, Mm1kExamples) {
  const QueueMeasures m = mm1k(0.25, 0.27, 5);
  EXPECT_NEAR(m.p0, 0.200292, 1e-6);
  EXPECT_NEAR(m.p_block, 0.136315, 1e-6);
  EXPECT_NEAR(m.l, 2.276346, 1e-6);
  EXPECT_NEAR(m.lq, 1.476638, 1e-6);
  EXPECT_NEAR(m.lambda_eff, 0.215921, 1e-6);
  EXPECT_NEAR(m.w, 10.542487, 1e-6);
  EXPECT_NEAR(m.wq, 6.838784, 1e-6);
  const QueueMeasures k2 = mm1k(0.25, 0.27, 2);
  EXPECT_NEAR(k2.p_block, 0.308034, 1e-6);
  EXPECT_NEAR(k2.w, 5.484330, 1e-6);
}

TEST(ClosedForms, BalkingInverseNPlusOneIsPoisson) {
  std::vector<double> b;
  b.reserve(100);
  for (int n = 0; n < 100; ++n) b.push_back(1.0 / (n + 1.0));
  const QueueMeasures m = balking_bn(0.25, 0.27, b);
  EXPECT_NEAR(m.p0, 0.396164, 1e-6);
  EXPECT_NEAR(m.l, 0.925926, 1e-6);
  EXPECT_NEAR(m.lq, 0.322090, 1e-6);
  EXPECT_NEAR(m.lambda_eff, 0.163036, 1e-6);
  EXPECT_NEAR(m.p_block, 0.347858, 1e-6);
  EXPECT_NEAR(m.w, 5.679287, 1e-6);
  EXPECT_NEAR(m.wq, 1.975583, 1e-6);
}

TEST(ClosedForms, BalkingByTypeThresholds) {
  const std::vector<double> b{1.0, 2.0 / 3.0, 1.0 / 3.0};
  const QueueMeasures m = balking_bn(0.25, 0.27, b);
  const std::vector<double> p = balking_bn_probabilities(0.25, 0.27, b);
  EXPECT_NEAR(p[0], 0.363287, 1e-6);
  EXPECT_NEAR(p[1], 0.336377, 1e-6);
  EXPECT_NEAR(p[2], 0.207640, 1e-6);
  EXPECT_NEAR(p[3], 0.064086, 1e-6);
  EXPECT_NEAR(m.l, 1.071128, 1e-6);
  EXPECT_NEAR(m.p_block, 0.312350, 1e-6);
  EXPECT_NEAR(m.w, 6.230658, 1e-6);
  EXPECT_NEAR(m.wq, 2.526954, 1e-6);
  EXPECT_NEAR(p[1] * 0.2 / 3.0 + (1.0 - p[0] - p[1]) * 0.6 / 3.0, 0.082492, 1e-6);
}

TEST(ClosedForms, PhippsSjf) {
  EXPECT_NEAR(phipps_sjf_wait(0.25, 0.27), 14.706675, 1e-5);
  EXPECT_NEAR(phipps_sjf_wait(0.135, 0.27), 2.639579, 1e-5);
  EXPECT_NEAR(phipps_sjf_wait(0.2, 0.27), 5.575157, 1e-5);
  EXPECT_NEAR(phipps_sjf_wait_of_size(0.25, 0.27, 1.0), 3.631631, 1e-5);
  EXPECT_NEAR(phipps_sjf_wait_of_size(0.25, 0.27, 10.0), 37.030983, 1e-5);
}

TEST(ClosedForms, NaorThresholdsAgreeThreeWays) {
  EXPECT_EQ(naor_selfish_threshold(20.0, 1.0, 0.27), 5);
  EXPECT_NEAR(naor_nu_o(0.25, 0.27, 20.0, 1.0), 2.901886, 1e-6);
  EXPECT_NEAR(naor_social_gain(0.25, 0.27, 20.0, 1.0, 2), 2.51109, 1e-5);
  EXPECT_NEAR(naor_social_gain(0.25, 0.27, 20.0, 1.0, 5), 2.04208, 1e-5);
  struct Case {
    double lambda, reward;
    int n_o;
  };
  for (const Case c : {Case{0.25, 20.0, 2}, Case{0.25, 40.0, 4}, Case{0.135, 20.0, 3}}) {
    EXPECT_EQ(naor_social_threshold_brute_force(c.lambda, 0.27, c.reward, 1.0), c.n_o);
    EXPECT_EQ(naor_social_threshold_value_iteration(c.lambda, 0.27, c.reward, 1.0), c.n_o);
    EXPECT_EQ(static_cast<int>(naor_nu_o(c.lambda, 0.27, c.reward, 1.0)), c.n_o);
  }
  EXPECT_NEAR(naor_nu_o(0.25, 0.27, 40.0, 1.0), 4.370214, 1e-6);
  EXPECT_NEAR(naor_nu_o(0.135, 0.27, 20.0, 1.0), 3.618586, 1e-6);
}

TEST(ClosedForms, TransientFifoTable) {
  EXPECT_NEAR(transient_fifo(0.25, 0.27, 30).queue_wait_s, 306.165, 1e-3);
  EXPECT_NEAR(transient_fifo(0.25, 0.27, 30).sojourn_s, 417.276, 1e-3);
  EXPECT_NEAR(transient_fifo(0.25, 0.27, 20).queue_wait_s, 160.286, 1e-3);
  EXPECT_NEAR(transient_fifo(0.25, 0.27, 35).sojourn_s, 519.125, 1e-3);
  EXPECT_NEAR(transient_fifo(0.25, 0.27, 30, 5).queue_wait_s, 181.652, 1e-3);
  EXPECT_NEAR(transient_fifo(0.25, 0.27, 20, 5).sojourn_s, 187.344, 1e-3);
}

}  // namespace
}  // namespace flotilla::queueing
