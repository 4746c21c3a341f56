// The VotesPanel's pure logic (no ROS node, no Qt): slider <-> weight, the set_weights
// request a slider produces, state -> chart data with every bad input refused, the axis.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "damn_rviz/votes_chart_data.h"
#include "damn_rviz/votes_panel_ros.h"

using namespace damn_rviz;

namespace {

damn_msgs::ArbiterState figure2(int n = 81) {
  damn_msgs::ArbiterState s;
  s.space = "turn";
  s.mode = "damn";
  s.weight_set = "";
  s.min = -0.2f;
  s.max = 0.2f;
  damn_msgs::BehaviorState b1, b2;
  b1.name = "behavior_1";
  b1.weight = 0.8f;
  b1.active = true;
  b1.age = 0.05;
  b2.name = "behavior_2";
  b2.weight = 0.2f;
  b2.active = false;
  b2.age = 1.5;
  for (int i = 0; i < n; ++i) {
    const double v = -0.2 + 0.4 * i / (n - 1);
    b1.votes.push_back(static_cast<float>(2 * std::exp(-std::pow((v - 0.04) / 0.05, 2)) - 1));
    b2.votes.push_back(static_cast<float>(2 * std::exp(-std::pow(v / 0.05, 2)) - 1));
    s.combined.push_back(0.8f * b1.votes.back() + 0.2f * b2.votes.back());
  }
  s.smoothed = s.combined;
  s.vetoed.assign(n, 0);
  s.valid = true;
  s.peak_index = 50;
  s.command = 0.0332;
  s.behaviors = {b1, b2};
  return s;
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();

}  // namespace

TEST(WeightSlider, RoundTripsAndClamps) {
  const WeightSliderScale s{1.0, 1000};
  EXPECT_EQ(sliderFromWeight(s, 0.8), 800);
  EXPECT_EQ(sliderFromWeight(s, 0.2), 200);
  EXPECT_EQ(sliderFromWeight(s, 0.0), 0);
  EXPECT_EQ(sliderFromWeight(s, -0.5), 0);
  EXPECT_EQ(sliderFromWeight(s, 7.0), 1000);
  EXPECT_EQ(sliderFromWeight(s, std::nan("")), 0);
  EXPECT_DOUBLE_EQ(weightFromSlider(s, 500), 0.5);
  EXPECT_DOUBLE_EQ(weightFromSlider(s, 1000), 1.0);
  EXPECT_DOUBLE_EQ(weightFromSlider(s, -3), 0.0);
  EXPECT_DOUBLE_EQ(weightFromSlider(s, 5000), 1.0);
  for (int p = 0; p <= 1000; ++p) EXPECT_EQ(sliderFromWeight(s, weightFromSlider(s, p)), p);
  const WeightSliderScale two{2.0, 100};
  EXPECT_EQ(sliderFromWeight(two, 0.5), 25);
  EXPECT_DOUBLE_EQ(weightFromSlider(two, 25), 0.5);
}

TEST(WeightSlider, ScaleFitsTheLargestWeight) {
  EXPECT_DOUBLE_EQ(scaleFor(1.0, {0.8, 0.2}).max_weight, 1.0);
  EXPECT_DOUBLE_EQ(scaleFor(1.0, {0.8, 3.5}).max_weight, 3.5);
  EXPECT_DOUBLE_EQ(scaleFor(-1.0, {0.5}).max_weight, 1.0);
  EXPECT_DOUBLE_EQ(scaleFor(1.0, {std::nan("")}).max_weight, 1.0);
  EXPECT_EQ(scaleFor(1.0, {}, 250).steps, 250);
}

TEST(WeightSlider, MovingOneSliderRequestsThatBehaviorOnly) {
  const WeightsRequest r = makeWeightsRequest("behavior_2", WeightSliderScale{1.0, 1000}, 650, "rviz");
  ASSERT_EQ(r.behaviors.size(), 1u);
  ASSERT_EQ(r.weights.size(), 1u);
  EXPECT_EQ(r.behaviors[0], "behavior_2");
  EXPECT_FLOAT_EQ(r.weights[0], 0.65f);
  EXPECT_EQ(r.name, "rviz");
  const damn_msgs::SetWeights::Request req = toServiceRequest(r);
  EXPECT_EQ(req.behaviors, r.behaviors);
  ASSERT_EQ(req.weights.size(), 1u);
  EXPECT_FLOAT_EQ(req.weights[0], 0.65f);
  EXPECT_EQ(req.name, "rviz");
  // Out of range positions never give a negative or larger weight than the slider's maximum.
  EXPECT_FLOAT_EQ(makeWeightsRequest("b", WeightSliderScale{1.0, 1000}, -10, "").weights[0], 0.f);
  EXPECT_FLOAT_EQ(makeWeightsRequest("b", WeightSliderScale{2.0, 1000}, 2000, "").weights[0], 2.f);
}

TEST(ChartData, Figure2StateConverts) {
  VotesChartData d;
  ASSERT_EQ(chartDataFromState(figure2(), &d), "");
  EXPECT_EQ(d.space, "turn");
  EXPECT_EQ(d.unit, "1/m");
  EXPECT_EQ(d.mode, "damn");
  ASSERT_EQ(d.behaviors.size(), 2u);
  EXPECT_EQ(d.behaviors[0].name, "behavior_1");
  EXPECT_NEAR(d.behaviors[0].weight, 0.8, 1e-6);
  EXPECT_EQ(d.combined.size(), 81u);
  EXPECT_EQ(d.vetoed.size(), 81u);
  EXPECT_NEAR(optionValue(d, argMax(d.behaviors[0].votes)), 0.04, 1e-6);  // behavior 1 wants 0.04
  EXPECT_NEAR(optionValue(d, argMax(d.behaviors[1].votes)), 0.0, 1e-6);
  EXPECT_EQ(behaviorStateText(d.behaviors[0]), "active, 0.05 s");
  EXPECT_EQ(behaviorStateText(d.behaviors[1]), "stale, 1.50 s");
  ChartBehavior never;
  EXPECT_EQ(behaviorStateText(never), "never received");
}

TEST(ChartData, BadInputIsRefused) {
  VotesChartData d;
  auto err = [&](damn_msgs::ArbiterState s) { return chartDataFromState(s, &d); };
  damn_msgs::ArbiterState s = figure2();
  s.combined.clear();
  EXPECT_EQ(err(s), "no votes (combined is empty)");
  s = figure2();
  s.combined.resize(1);
  s.smoothed.resize(1);
  EXPECT_NE(err(s), "");
  s = figure2();
  s.smoothed.pop_back();
  EXPECT_EQ(err(s), "smoothed has 80 values, combined 81");
  s = figure2();
  s.combined[3] = kNaN;
  EXPECT_EQ(err(s), "combined contains NaN or Inf");
  s = figure2();
  s.smoothed[3] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(err(s), "smoothed contains NaN or Inf");
  s = figure2();
  s.behaviors[1].votes.pop_back();
  EXPECT_EQ(err(s), "behavior 'behavior_2' has 80 votes, combined 81");
  s = figure2();
  s.behaviors[0].votes[0] = kNaN;
  EXPECT_EQ(err(s), "votes of behavior 'behavior_1' contain NaN or Inf");
  s = figure2();
  s.behaviors[0].weight = kNaN;
  EXPECT_EQ(err(s), "weight of behavior 'behavior_1' is NaN or Inf");
  s = figure2();
  s.behaviors[0].age = std::nan("");
  EXPECT_EQ(err(s), "age of behavior 'behavior_1' is NaN or Inf");
  s = figure2();
  s.min = 0.3f;
  EXPECT_EQ(err(s), "min must be < max");
  s = figure2();
  s.max = kNaN;
  EXPECT_EQ(err(s), "min or max is NaN or Inf");
  s = figure2();
  s.vetoed.resize(3);
  EXPECT_EQ(err(s), "vetoed has 3 values, combined 81");
  s = figure2();
  s.peak_index = 81;
  EXPECT_EQ(err(s), "peak_index out of range");
  s = figure2();
  s.command = std::nan("");
  EXPECT_EQ(err(s), "command is NaN or Inf");
  s = figure2();
  s.valid = false;
  s.peak_index = -1;
  s.command = 0.0;  // invalid states are drawn
  EXPECT_EQ(err(s), "");
}

TEST(ChartData, CheckGuardsThePlainStruct) {
  // The chart checks again before painting, whoever filled the struct.
  VotesChartData d;
  EXPECT_NE(checkChartData(d), "");
  ASSERT_EQ(chartDataFromState(figure2(), &d), "");
  EXPECT_EQ(checkChartData(d), "");
  d.behaviors[0].votes.push_back(0.0);
  EXPECT_NE(checkChartData(d), "");
}

TEST(ChartAxis, TurnIsReversedLikeThePaper) {
  VotesChartSettings s;
  EXPECT_DOUBLE_EQ(chartX(s, -0.2, 0.2, -0.2, 10, 100), 10);
  EXPECT_DOUBLE_EQ(chartX(s, -0.2, 0.2, 0.2, 10, 100), 110);
  s.reverse_axis = true;  // hard left (max curvature) on the left
  EXPECT_DOUBLE_EQ(chartX(s, -0.2, 0.2, 0.2, 10, 100), 10);
  EXPECT_DOUBLE_EQ(chartX(s, -0.2, 0.2, 0.0, 10, 100), 60);
  EXPECT_EQ(argMax({}), -1);
  EXPECT_EQ(argMax({0.1, 0.5, 0.5}), 1);
}

namespace {

// A coupled state, 81 turn x 61 speed, one peak at (k 0.05, v 2.0) = (i 50, j 30); pair
// (0, 0) vetoed.
damn_msgs::ArbiterState coupled() {
  damn_msgs::ArbiterState s;
  s.space = "drive";
  s.mode = "damn";
  s.min = -0.2f;
  s.max = 0.2f;
  damn_msgs::VoteAxis turn, speed;
  turn.name = "turn";
  turn.min = -0.2f;
  turn.max = 0.2f;
  turn.count = 81;
  speed.name = "speed";
  speed.min = -1.f;
  speed.max = 5.f;
  speed.count = 61;
  s.axes = {turn, speed};
  for (int i = 0; i < 81; ++i)
    for (int j = 0; j < 61; ++j)
      s.combined.push_back(
          static_cast<float>(2 * std::exp(-std::pow((i - 50) / 8.0, 2) - std::pow((j - 30) / 8.0, 2)) - 1));
  s.smoothed = s.combined;
  s.vetoed.assign(s.combined.size(), 0);
  s.vetoed[0] = 1;
  damn_msgs::BehaviorState b;
  b.name = "obstacle_avoidance";
  b.weight = 0.75f;
  b.active = true;
  b.age = 0.05;
  b.votes = s.combined;
  s.behaviors = {b};
  s.valid = true;
  s.peak_index = 50 * 61 + 30;
  s.commands = {0.05, 2.0};
  s.command = 0.05;
  return s;
}

bool sameColor(const Color& a, const Color& b) {
  return std::fabs(a.r - b.r) < 1e-6 && std::fabs(a.g - b.g) < 1e-6 && std::fabs(a.b - b.b) < 1e-6;
}

}  // namespace

TEST(GridChart, CoupledStateConverts) {
  VotesChartData d;
  ASSERT_EQ(chartDataFromState(coupled(), &d), "");
  ASSERT_TRUE(isGrid(d));
  ASSERT_EQ(d.axes.size(), 2u);
  EXPECT_EQ(d.axes[0].name, "turn");
  EXPECT_EQ(d.axes[0].unit, "1/m");
  EXPECT_EQ(d.axes[1].unit, "m/s");
  EXPECT_EQ(d.axes[1].count, 61u);
  EXPECT_EQ(d.commands, (std::vector<double>{0.05, 2.0}));
  EXPECT_EQ(d.smoothed.size(), 4941u);
  EXPECT_EQ(gridTitle(d), "smoothed (damn)  k=0.05 1/m, v=2 m/s (peak 0.05, 2)");
  d.valid = false;
  d.reason = "every option vetoed";
  EXPECT_EQ(gridTitle(d), "smoothed (damn)  no valid command: every option vetoed");
}

TEST(GridChart, BadGridsAreRefused) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  VotesChartData d;
  damn_msgs::ArbiterState s = coupled();
  s.smoothed[17] = nan;
  EXPECT_EQ(chartDataFromState(s, &d), "smoothed contains NaN or Inf");
  s = coupled();
  s.combined.pop_back();
  EXPECT_EQ(chartDataFromState(s, &d), "combined has 4940 values, the grid 4941");
  s = coupled();
  s.commands[0] = nan;
  EXPECT_EQ(chartDataFromState(s, &d), "commands contain NaN or Inf");
  s = coupled();
  s.axes.resize(1);
  EXPECT_NE(chartDataFromState(s, &d).find("with 1 axes"), std::string::npos);
  s = coupled();
  s.behaviors[0].age = nan;
  EXPECT_EQ(chartDataFromState(s, &d), "age of behavior 'obstacle_avoidance' is NaN or Inf");
  // The chart's own check of the plain struct.
  ASSERT_EQ(chartDataFromState(coupled(), &d), "");
  d.axes[1].count = 60;
  EXPECT_EQ(checkChartData(d), "combined has 4941 values, the grid 4860");
  ASSERT_EQ(chartDataFromState(coupled(), &d), "");
  d.commands.pop_back();
  EXPECT_EQ(checkChartData(d), "commands has 1 values, axes 2");
  d.axes.push_back(d.axes[0]);
  EXPECT_NE(checkChartData(d).find("with 3 axes"), std::string::npos);
}

TEST(GridChart, ImageHasTurnAcrossSpeedUpVetoedDark) {
  VotesChartData d;
  ASSERT_EQ(chartDataFromState(coupled(), &d), "");
  VotesChartSettings s;
  GridImage g = gridImage(d, s);
  ASSERT_EQ(g.width, 81u);
  ASSERT_EQ(g.height, 61u);
  ASSERT_EQ(g.pixels.size(), 81u * 61u);
  auto pixel = [&](std::size_t col, std::size_t row) { return g.pixels[row * g.width + col]; };
  // Not reversed: turn i is column i, speed j is row 60 - j (fast at the top).
  EXPECT_TRUE(sameColor(pixel(50, 30), voteColor(s.palette, 1.0)));
  EXPECT_TRUE(sameColor(pixel(0, 60), s.grid_vetoed_color));  // pair (0, 0)
  EXPECT_TRUE(sameColor(pixel(3, 60 - 7), voteColor(s.palette, d.smoothed[3 * 61 + 7])));
  // Reversed (turn: hard left on the left): turn i is column 80 - i.
  s.reverse_axis = true;
  s.palette = Palette::kJet;
  g = gridImage(d, s);
  EXPECT_TRUE(sameColor(pixel(30, 30), voteColor(Palette::kJet, 1.0)));
  EXPECT_TRUE(sameColor(pixel(80, 60), s.grid_vetoed_color));
  EXPECT_TRUE(sameColor(pixel(80 - 3, 60 - 7), voteColor(Palette::kJet, d.smoothed[3 * 61 + 7])));
}

TEST(GridChart, CommandPixelAtItsCellCentre) {
  VotesChartData d;
  ASSERT_EQ(chartDataFromState(coupled(), &d), "");
  VotesChartSettings s;  // (the axes are float32: 1e-4 px)
  // An 81 x 61 image drawn 1:1 at (10, 20): option (i, j) is the pixel centre (10 + i + 0.5, 20 + 60 - j + 0.5).
  PixelPoint p = gridPixel(d, s, 0.05, 2.0, 10, 20, 81, 61);
  EXPECT_NEAR(p.x, 10 + 50.5, 1e-4);
  EXPECT_NEAR(p.y, 20 + 30.5, 1e-4);
  p = gridPixel(d, s, -0.2, -1.0, 10, 20, 81, 61);  // first pair: left, bottom
  EXPECT_NEAR(p.x, 10.5, 1e-4);
  EXPECT_NEAR(p.y, 20 + 60.5, 1e-4);
  p = gridPixel(d, s, 0.2, 5.0, 10, 20, 81, 61);  // last pair: right, top
  EXPECT_NEAR(p.x, 10 + 80.5, 1e-4);
  EXPECT_NEAR(p.y, 20.5, 1e-4);
  // Reversed and scaled x2: hard left (0.2) on the left; between options interpolates.
  s.reverse_axis = true;
  p = gridPixel(d, s, 0.2, 5.0, 0, 0, 162, 122);
  EXPECT_NEAR(p.x, 1.0, 1e-4);
  EXPECT_NEAR(p.y, 1.0, 1e-4);
  p = gridPixel(d, s, 0.0525, 2.05, 0, 0, 162, 122);  // half an option past (50, 30)
  EXPECT_NEAR(p.x, (80 - 50.5 + 0.5) * 2, 1e-4);
  EXPECT_NEAR(p.y, 122 - (30.5 + 0.5) * 2, 1e-4);
}

TEST(GridChart, BehaviorImagesShowTheirOwnVotesWithoutVetoes) {
  damn_msgs::ArbiterState s = coupled();
  for (float& v : s.behaviors[0].votes) v = -1.f;  // this behavior votes -1 everywhere ...
  s.behaviors[0].votes[3 * 61 + 7] = 1.f;          // ... except on pair (3, 7)
  VotesChartData d;
  ASSERT_EQ(chartDataFromState(s, &d), "");
  VotesChartSettings st;
  const GridImage g = gridImage(d, st, d.behaviors[0].votes, false);
  ASSERT_EQ(g.pixels.size(), 81u * 61u);
  EXPECT_TRUE(sameColor(g.pixels[(60 - 7) * 81 + 3], voteColor(st.palette, 1.0)));
  EXPECT_TRUE(sameColor(g.pixels[60 * 81 + 0], voteColor(st.palette, -1.0)));  // vetoed pair (0, 0): its vote
  EXPECT_TRUE(sameColor(gridImage(d, st, d.behaviors[0].votes, true).pixels[60 * 81], st.grid_vetoed_color));
}
