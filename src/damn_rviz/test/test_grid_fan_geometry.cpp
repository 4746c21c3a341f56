// The VoteHistogram on a coupled turn x speed state, without OGRE: validation, the heat-map
// cells along each arc (slow near the vehicle, fast at the end), vetoed cells, the chosen arc,
// its speed marker and the label.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "damn_rviz/grid_fan_geometry.h"
#include "damn_rviz/histogram_geometry.h"

using namespace damn_rviz;

namespace {

damn_msgs::VoteAxis axis(const char* name, float min, float max, unsigned count) {
  damn_msgs::VoteAxis a;
  a.name = name;
  a.min = min;
  a.max = max;
  a.count = count;
  return a;
}

// 81 turn x 61 speed options with one peak at (k 0.05, v 2.0) = (i 50, j 30); pair (0, 0) vetoed.
damn_msgs::ArbiterState coupled() {
  damn_msgs::ArbiterState s;
  s.space = "drive";
  s.mode = "damn";
  s.axes = {axis("turn", -0.2f, 0.2f, 81), axis("speed", -1.f, 5.f, 61)};
  s.min = -0.2f;
  s.max = 0.2f;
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
  b.votes = s.combined;
  s.behaviors = {b};
  s.peak_index = 50 * 61 + 30;
  s.commands = {0.05, 2.0};
  s.command = 0.05;
  s.valid = true;
  return s;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool sameColor(const Color& a, const Color& b) {
  return std::fabs(a.r - b.r) < 1e-6 && std::fabs(a.g - b.g) < 1e-6 && std::fabs(a.b - b.b) < 1e-6;
}

}  // namespace

TEST(GridValidate, AcceptsTheCoupledState) {
  EXPECT_EQ(validateState(coupled()), "");
  EXPECT_EQ(gridLayoutError(coupled(), Layout::kAuto), "");
  EXPECT_EQ(gridLayoutError(coupled(), Layout::kArcs), "");
}

TEST(GridValidate, RejectsOtherAxisCounts) {
  damn_msgs::ArbiterState s = coupled();
  s.axes.push_back(axis("pan", 0.f, 1.f, 2));
  EXPECT_EQ(validateState(s), "coupled state with 3 axes: only 2 (turn x speed) can be drawn");
  s.axes.resize(1);
  EXPECT_EQ(validateState(s), "coupled state with 1 axes: only 2 (turn x speed) can be drawn");
}

TEST(GridValidate, RejectsSizesNaNAndBadAxes) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  damn_msgs::ArbiterState s = coupled();
  s.smoothed.pop_back();
  EXPECT_EQ(validateState(s), "smoothed has 4940 values, the grid 4941");
  s = coupled();
  s.combined.resize(81);
  EXPECT_EQ(validateState(s), "combined has 81 values, the grid 4941");
  s = coupled();
  s.vetoed.resize(10);
  EXPECT_EQ(validateState(s), "vetoed has 10 values, the grid 4941");
  s = coupled();
  s.smoothed[100] = nan;
  EXPECT_EQ(validateState(s), "smoothed contains NaN or Inf");
  s = coupled();
  s.combined[7] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(validateState(s), "combined contains NaN or Inf");
  s = coupled();
  s.behaviors[0].votes[3] = nan;
  EXPECT_EQ(validateState(s), "votes of behavior 'obstacle_avoidance' contain NaN or Inf");
  s = coupled();
  s.behaviors[0].votes.resize(61);
  EXPECT_EQ(validateState(s), "behavior 'obstacle_avoidance' has 61 votes, the grid 4941");
  s = coupled();
  s.behaviors[0].weight = nan;
  EXPECT_EQ(validateState(s), "weight of behavior 'obstacle_avoidance' is NaN or Inf");
  s = coupled();
  s.axes[1].max = nan;
  EXPECT_EQ(validateState(s), "axis 'speed': min or max is NaN or Inf");
  s = coupled();
  s.axes[0].max = s.axes[0].min;
  EXPECT_EQ(validateState(s), "axis 'turn': min must be < max");
  s = coupled();
  s.axes[1].count = 1;
  EXPECT_EQ(validateState(s), "axis 'speed': count must be >= 2");
  s = coupled();
  s.commands = {0.05};
  EXPECT_EQ(validateState(s), "commands has 1 values, axes 2");
  s = coupled();
  s.commands[1] = nan;
  EXPECT_EQ(validateState(s), "commands contain NaN or Inf");
  s = coupled();
  s.peak_index = 4941;
  EXPECT_EQ(validateState(s), "peak_index out of range");
  // Not valid: commands and peak_index are not used.
  s.valid = false;
  s.commands.clear();
  EXPECT_EQ(validateState(s), "");
}

TEST(GridValidate, LayoutAxisOrAnotherFirstAxisIsAnError) {
  damn_msgs::ArbiterState s = coupled();
  EXPECT_NE(gridLayoutError(s, Layout::kAxis).find("Layout Axis cannot show a 2-D state"), std::string::npos);
  s.axes[0].name = "pan";
  EXPECT_NE(gridLayoutError(s, Layout::kAuto).find("first axis is 'pan'"), std::string::npos);
  EXPECT_EQ(gridLayoutError(s, Layout::kArcs), "");
}

TEST(GridScene, OneCellPerPairAlongEachArcSlowNearFastFar) {
  const damn_msgs::ArbiterState s = coupled();
  VoteHistogramSettings st;
  HistogramScene sc;
  buildScene(s, st, &sc);  // dispatches to buildGridScene
  EXPECT_EQ(sc.layout, Layout::kArcs);
  EXPECT_TRUE(sc.series.empty());                  // no bars of 4941 options
  ASSERT_EQ(sc.bars.size(), 81u * 61u * 6u + 6u);  // the cells, then the marker
  ASSERT_EQ(sc.bar_colors.size(), sc.bars.size());
  for (const Vec3& p : sc.bars) ASSERT_TRUE(finite(p));
  const double ds = st.arc_length / 61;
  // Cell (i, j) starts at arc length j * ds on curvature k_i - half the spacing.
  for (int i : {0, 40, 80}) {
    for (int j : {0, 30, 60}) {
      const std::size_t c = (static_cast<std::size_t>(i) * 61 + j) * 6;
      const double k = -0.2 + 0.4 * i / 80.0;
      const Vec3 a = candidatePoint(st, Layout::kArcs, -0.2, 0.2, k - 0.0025, ds * j);
      const Vec3 far = candidatePoint(st, Layout::kArcs, -0.2, 0.2, k + 0.0025, ds * (j + 1));
      EXPECT_NEAR(sc.bars[c].x, a.x, 1e-6) << i << " " << j;
      EXPECT_NEAR(sc.bars[c].y, a.y, 1e-6) << i << " " << j;
      EXPECT_NEAR(sc.bars[c + 2].x, far.x, 1e-6) << i << " " << j;
      EXPECT_NEAR(sc.bars[c + 2].y, far.y, 1e-6) << i << " " << j;
      EXPECT_GT(sc.bars[c].z, 0.0);
      EXPECT_TRUE(sameColor(sc.bar_colors[c], gridCellColor(s, st, i, j)));
    }
  }
  // Straight ahead (i 40): the fastest cell ends at the arc's length.
  EXPECT_NEAR(sc.bars[(40 * 61 + 60) * 6 + 2].x, st.arc_length, 1e-3);
  // Colours: the peak pair is the palette's +1, the vetoed pair (0, 0) dark, others in between.
  EXPECT_TRUE(sameColor(gridCellColor(s, st, 50, 30), voteColor(st.palette, 1.0)));
  EXPECT_TRUE(sameColor(gridCellColor(s, st, 0, 0), kVetoedColor));
  EXPECT_TRUE(sameColor(gridCellColor(s, st, 0, 1), voteColor(st.palette, s.smoothed[1])));
  st.palette = Palette::kJet;
  EXPECT_TRUE(sameColor(gridCellColor(s, st, 50, 30), voteColor(Palette::kJet, 1.0)));
}

TEST(GridScene, ChosenArcMarkerAtTheChosenSpeedAndLabel) {
  const damn_msgs::ArbiterState s = coupled();
  VoteHistogramSettings st;
  HistogramScene sc;
  buildGridScene(s, st, &sc);
  // The chosen arc, whole, on curvature 0.05 (a circle of radius 20 about (0, 20)).
  ASSERT_EQ(sc.command_line.size(), 33u);
  for (const Vec3& p : sc.command_line) EXPECT_NEAR(std::hypot(p.x, p.y - 20.0), 20.0, 1e-6);
  EXPECT_NEAR(sc.command_line.back().x, 20.0 * std::sin(0.05 * st.arc_length), 1e-6);
  // The marker (the last 6 vertices, command colour) is centred at speed 2.0's cell: index 30,
  // arc length 4 * 30.5 / 61 = 2 m.
  EXPECT_NEAR(speedDistance(st, s.axes[1], axisIndex(s.axes[1], 2.0)), 2.0, 1e-9);
  const Vec3 centre = candidatePoint(st, Layout::kArcs, -0.2, 0.2, 0.05, 2.0);
  double mx = 0, my = 0;
  for (std::size_t q = sc.bars.size() - 6; q < sc.bars.size(); ++q) {
    EXPECT_TRUE(sameColor(sc.bar_colors[q], st.command_color));
    EXPECT_GT(sc.bars[q].z, sc.command_line[0].z);  // above the arc, above the cells
    mx += sc.bars[q].x / 6;
    my += sc.bars[q].y / 6;
  }
  EXPECT_NEAR(mx, centre.x, 0.02);
  EXPECT_NEAR(my, centre.y, 0.02);
  EXPECT_TRUE(sc.has_label);
  EXPECT_EQ(sc.label, "k=0.0500 1/m, v=2.00 m/s (peak 0.0500, 2.00)");
  EXPECT_TRUE(std::isfinite(sc.label_position.x) && std::isfinite(sc.label_position.z));
}

TEST(GridScene, InvalidHiddenAndNoFan) {
  damn_msgs::ArbiterState s = coupled();
  s.valid = false;
  s.reason = "every option vetoed";
  s.commands.clear();
  VoteHistogramSettings st;
  HistogramScene sc;
  buildGridScene(s, st, &sc);
  EXPECT_TRUE(sc.command_line.empty());
  EXPECT_EQ(sc.bars.size(), 81u * 61u * 6u);  // no marker
  EXPECT_EQ(sc.label, "drive: no valid command (every option vetoed)");
  st.show_fan = false;
  st.show_text = false;
  buildGridScene(coupled(), st, &sc);
  EXPECT_EQ(sc.bars.size(), 6u);  // the marker only
  EXPECT_EQ(sc.command_line.size(), 33u);
  EXPECT_FALSE(sc.has_label);
}
