// The paper's Figure 2 and the fusion pipeline, checked against a plain re-computation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "damn_arbiter/fusion.h"

using namespace damn_arbiter;

namespace {
const CommandSpace kTurn = CommandSpace::line(-0.2, 0.2, 81);  // step 0.005 1/m

std::vector<float> gaussianVotes(const CommandSpace& s, double peak, double width) {
  std::vector<float> v(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d = s.value(i, 0) - peak;
    v[i] = static_cast<float>(2.0 * std::exp(-d * d / (2 * width * width)) - 1.0);
  }
  return v;
}

// Independent, deliberately naive version of the Figure 2 pipeline.
struct Naive {
  std::vector<double> combined, smoothed;
  int peak = 0;
  double command = 0;
};
Naive naiveFuse(const std::vector<std::vector<float>>& votes, const std::vector<double>& w, double sigma) {
  const int n = static_cast<int>(votes[0].size());
  const double step = 0.4 / (n - 1);
  Naive r;
  r.combined.assign(n, 0.0);
  double wsum = 0;
  for (std::size_t b = 0; b < votes.size(); ++b) {
    wsum += w[b];
    for (int i = 0; i < n; ++i) r.combined[i] += w[b] * votes[b][i];
  }
  for (double& c : r.combined) c /= wsum;
  r.smoothed.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double num = 0, den = 0;
    for (int j = 0; j < n; ++j) {
      const double d = (j - i) * step;
      if (std::abs(j - i) > std::ceil(3 * sigma / step)) continue;
      const double k = std::exp(-d * d / (2 * sigma * sigma));
      num += k * r.combined[j];
      den += k;
    }
    r.smoothed[i] = num / den;
  }
  for (int i = 1; i < n; ++i)
    if (r.smoothed[i] > r.smoothed[r.peak]) r.peak = i;
  const double a = r.smoothed[r.peak - 1], b = r.smoothed[r.peak], c = r.smoothed[r.peak + 1];
  r.command = -0.2 + r.peak * step + step * 0.5 * (a - c) / (a - 2 * b + c);
  return r;
}
}  // namespace

TEST(Figure2, WeightedSumSmoothedAndInterpolated) {
  const auto v1 = gaussianVotes(kTurn, 0.04, 0.05);  // behavior 1, weight 0.8
  const auto v2 = gaussianVotes(kTurn, 0.00, 0.05);  // behavior 2, weight 0.2
  Fusion fusion(kTurn, {0.01});
  FusionResult r;
  fusion.fuse({{&v1, 0.8, false}, {&v2, 0.2, false}}, ArbitrationMode::kDamn, {0.0}, &r);
  ASSERT_TRUE(r.valid) << r.reason;

  const Naive expect = naiveFuse({v1, v2}, {0.8, 0.2}, 0.01);
  for (std::size_t i = 0; i < kTurn.size(); ++i) {
    EXPECT_NEAR(r.combined[i], expect.combined[i], 1e-9) << i;
    EXPECT_NEAR(r.smoothed[i], expect.smoothed[i], 1e-9) << i;
  }
  EXPECT_EQ(r.peak_index, expect.peak);
  EXPECT_NEAR(r.command[0], expect.command, 1e-9);

  // The paper's numbers: weighted-sum maximum at 0.035, smoothed and interpolated 0.033.
  int combined_peak = 0;
  for (int i = 1; i < 81; ++i)
    if (r.combined[i] > r.combined[combined_peak]) combined_peak = i;
  const double combined_peak_value = kTurn.value(combined_peak, 0);
  EXPECT_NEAR(combined_peak_value, 0.035, 1e-9);
  EXPECT_GT(combined_peak_value, 0.02);  // between the two behaviors, nearer 0.04
  EXPECT_LT(combined_peak_value, 0.04);
  EXPECT_NEAR(r.command[0], 0.033, 0.0005);
  EXPECT_LT(r.command[0], combined_peak_value);
  const double frac = (r.command[0] + 0.2) / 0.005;
  EXPECT_GT(std::abs(frac - std::round(frac)), 0.01) << "command should lie strictly between grid points";
}

TEST(Fusion, NoInputsIsInvalid) {
  Fusion fusion(kTurn, {0.01});
  FusionResult r;
  fusion.fuse({}, ArbitrationMode::kDamn, {0.0}, &r);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.reason, "no fresh votes");
  EXPECT_EQ(r.peak_index, -1);
}

TEST(Fusion, ZeroWeightsAreInvalid) {
  const auto v = gaussianVotes(kTurn, 0.1, 0.02);
  Fusion fusion(kTurn, {0.0});
  FusionResult r;
  fusion.fuse({{&v, 0.0, false}}, ArbitrationMode::kDamn, {0.0}, &r);
  EXPECT_FALSE(r.valid);
}

TEST(Fusion, NormalizedWeightsDoNotDependOnScale) {
  const auto v1 = gaussianVotes(kTurn, 0.1, 0.03), v2 = gaussianVotes(kTurn, -0.05, 0.03);
  Fusion fusion(kTurn, {0.01});
  FusionResult a, b;
  fusion.fuse({{&v1, 0.75, false}, {&v2, 0.25, false}}, ArbitrationMode::kDamn, {0.0}, &a);
  fusion.fuse({{&v1, 3.0, false}, {&v2, 1.0, false}}, ArbitrationMode::kDamn, {0.0}, &b);
  EXPECT_NEAR(a.command[0], b.command[0], 1e-12);
  for (std::size_t i = 0; i < kTurn.size(); ++i) EXPECT_NEAR(a.combined[i], b.combined[i], 1e-12);
}

TEST(Fusion, VetoedOptionsAreNeverChosen) {
  // Goal straight ahead; a veto behavior rules out curvature in [-0.05, 0.05].
  const auto goal = gaussianVotes(kTurn, 0.0, 0.05);
  std::vector<float> veto(kTurn.size(), 0.0f);
  for (std::size_t i = 0; i < kTurn.size(); ++i)
    if (std::abs(kTurn.value(i, 0)) <= 0.05 + 1e-9) veto[i] = -1.0f;
  Fusion fusion(kTurn, {0.01});
  FusionResult r;
  fusion.fuse({{&goal, 0.9, false}, {&veto, 0.1, true}}, ArbitrationMode::kDamn, {0.0}, &r);
  ASSERT_TRUE(r.valid);
  EXPECT_GT(std::abs(r.command[0]), 0.05);
  EXPECT_TRUE(r.vetoed[40]);
  EXPECT_FALSE(r.vetoed[r.peak_index]);
  // Without the veto flag the same votes merely lower the middle: the goal still wins.
  fusion.fuse({{&goal, 0.9, false}, {&veto, 0.1, false}}, ArbitrationMode::kDamn, {0.0}, &r);
  EXPECT_NEAR(r.command[0], 0.0, 0.005);
}

TEST(Fusion, EverythingVetoedIsInvalid) {
  std::vector<float> veto(kTurn.size(), -1.0f);
  Fusion fusion(kTurn, {0.0});
  FusionResult r;
  fusion.fuse({{&veto, 1.0, true}}, ArbitrationMode::kDamn, {0.0}, &r);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.reason, "every option is vetoed");
}

// Two behaviors that want opposite turns around an obstacle straight ahead: DAMN picks one
// side, average steers into the obstacle, priority ignores the lower-weight behavior.
TEST(Fusion, ModesDiffer) {
  std::vector<float> left = gaussianVotes(kTurn, 0.1, 0.03), right = gaussianVotes(kTurn, -0.1, 0.03);
  Fusion fusion(kTurn, {0.0});
  FusionResult damn, avg, prio;
  const std::vector<Contribution> in = {{&left, 0.6, false}, {&right, 0.4, false}};
  fusion.fuse(in, ArbitrationMode::kDamn, {0.0}, &damn);
  fusion.fuse(in, ArbitrationMode::kAverage, {0.0}, &avg);
  fusion.fuse(in, ArbitrationMode::kPriority, {0.0}, &prio);
  ASSERT_TRUE(damn.valid && avg.valid && prio.valid);
  EXPECT_NEAR(damn.command[0], 0.1, 0.003);
  EXPECT_NEAR(avg.command[0], 0.6 * 0.1 + 0.4 * -0.1, 1e-9);  // 0.02: wanted by nobody
  EXPECT_NEAR(prio.command[0], 0.1, 1e-9);
  for (std::size_t i = 0; i < kTurn.size(); ++i) EXPECT_FLOAT_EQ(prio.combined[i], left[i]);
  // Make the right-turn behavior heavier: priority switches completely.
  fusion.fuse({{&left, 0.4, false}, {&right, 0.6, false}}, ArbitrationMode::kPriority, {0.0}, &prio);
  EXPECT_NEAR(prio.command[0], -0.1, 1e-9);
}

TEST(Fusion, PriorityLetsLighterBehaviorsBreakTies) {
  // The heavier behavior votes +1 everywhere (e.g. obstacle avoidance in the open): the
  // lighter one's preference decides, as a subsumption layer that does not fire.
  std::vector<float> flat(kTurn.size(), 1.0f), right = gaussianVotes(kTurn, -0.1, 0.03);
  Fusion fusion(kTurn, {0.0});
  FusionResult r;
  fusion.fuse({{&flat, 0.9, false}, {&right, 0.1, false}}, ArbitrationMode::kPriority, {0.0}, &r);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.command[0], -0.1, 1e-9);
  // Once the heavier one has a preference, it alone counts again.
  std::vector<float> left = gaussianVotes(kTurn, 0.15, 0.03);
  fusion.fuse({{&left, 0.9, false}, {&right, 0.1, false}}, ArbitrationMode::kPriority, {0.0}, &r);
  EXPECT_NEAR(r.command[0], 0.15, 1e-9);
  // A plateau (obstacle avoidance: every arc clear enough is +1) over the left half: the
  // lighter behavior picks within it, as close to its wish as the plateau allows.
  std::vector<float> plateau(kTurn.size(), -1.0f);
  for (std::size_t i = 0; i < kTurn.size(); ++i)
    if (kTurn.value(i, 0) >= 0.0) plateau[i] = 1.0f;
  fusion.fuse({{&plateau, 0.9, false}, {&right, 0.1, false}}, ArbitrationMode::kPriority, {0.1}, &r);
  EXPECT_EQ(r.peak_index, 40);  // curvature 0: the plateau's edge nearest -0.1
}

TEST(Fusion, AverageRespectsVetoOfEachPreference) {
  std::vector<float> left = gaussianVotes(kTurn, 0.1, 0.03);
  std::vector<float> veto(kTurn.size(), 0.0f);
  for (std::size_t i = 0; i < kTurn.size(); ++i)
    if (kTurn.value(i, 0) > 0.05) veto[i] = -1.0f;
  Fusion fusion(kTurn, {0.0});
  FusionResult r;
  fusion.fuse({{&left, 1.0, false}, {&veto, 0.0, true}}, ArbitrationMode::kAverage, {0.0}, &r);
  ASSERT_TRUE(r.valid);
  EXPECT_LE(r.command[0], 0.05 + 1e-9);
}

TEST(Fusion, SmoothingOffLeavesVotes) {
  const auto v = gaussianVotes(kTurn, 0.033, 0.04);
  Fusion fusion(kTurn, {0.0});
  FusionResult r;
  fusion.fuse({{&v, 1.0, false}}, ArbitrationMode::kDamn, {0.0}, &r);
  for (std::size_t i = 0; i < kTurn.size(); ++i) EXPECT_DOUBLE_EQ(r.smoothed[i], r.combined[i]);
  EXPECT_NEAR(r.command[0], 0.033, 0.001);  // the parabola recovers a peak between options
}

TEST(Fusion, TwoDimensionalGridFindsPeak) {
  // Pan x tilt: the same code path works on a 2-D space (future field-of-regard arbiter).
  const CommandSpace pt({Axis{-1.0, 1.0, 21}, Axis{-0.5, 0.5, 11}});
  std::vector<float> v(pt.size());
  for (std::size_t i = 0; i < pt.size(); ++i) {
    const double dp = pt.value(i, 0) - 0.33, dt = pt.value(i, 1) + 0.12;
    v[i] = static_cast<float>(std::exp(-(dp * dp + dt * dt) / (2 * 0.2 * 0.2)));
  }
  Fusion fusion(pt, {0.1, 0.1});
  FusionResult r;
  fusion.fuse({{&v, 1.0, false}}, ArbitrationMode::kDamn, {0.0, 0.0}, &r);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.command[0], 0.33, 0.02);
  EXPECT_NEAR(r.command[1], -0.12, 0.02);
}
