// Coupled (turn x speed) votes of obstacle avoidance and limit turn (paper, sec. 2.4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "damn_behaviors/arc_voter.h"
#include "damn_behaviors/limit_turn.h"
#include "damn_behaviors/obstacle_votes.h"

using namespace damn_behaviors;

namespace {
std::vector<double> curvatures() {
  std::vector<double> k;
  for (int i = 0; i <= 40; ++i) k.push_back(-0.2 + 0.01 * i);
  return k;
}
std::vector<double> speeds() {
  std::vector<double> v;
  for (int j = 0; j <= 60; ++j) v.push_back(-1.0 + 0.1 * j);
  return v;
}
// A post 0.6 m wide on the straight line, `ahead` m in front of the base_link origin.
std::vector<Point2f> post(double ahead) {
  std::vector<Point2f> pts;
  for (double y = -0.3; y <= 0.3; y += 0.05) pts.push_back({static_cast<float>(ahead), static_cast<float>(y)});
  return pts;
}
}  // namespace

TEST(ObstacleVotes, LatencyLengthensTheStopAndSafeSpeedInvertsIt) {
  ObstacleVoteParams p;
  EXPECT_DOUBLE_EQ(stoppingDistance(p, 4.0), 16.0 / 4.0 + 1.0);
  p.latency = 0.3;
  EXPECT_DOUBLE_EQ(stoppingDistance(p, 4.0), 1.2 + 16.0 / 4.0 + 1.0);
  for (double d : {0.5, 1.0, 3.0, 10.0, 40.0}) {
    const double v = safeSpeed(p, d);
    if (d <= p.min_distance)
      EXPECT_DOUBLE_EQ(v, 0.0);
    else
      EXPECT_NEAR(stoppingDistance(p, v), d, 1e-9) << d;
  }
  p.latency = -0.1;
  EXPECT_EQ(p.check(), "latency: must be finite and >= 0 s");
}

// A post 7 m ahead: the straight arc is good slowly and vetoed fast; a free arc that the vehicle
// is already driving is good fast too. The 1-D votes are the same with or without the grid.
TEST(CoupledVotes, ObstacleAvoidanceJudgesEachArcsSpeedsByItsOwnFreeDistance) {
  ArcEvaluatorParams a;
  ObstacleVoteParams v;
  BackUpParams b;
  ArcVoter with_grid(a, v, b), without(a, v, b);
  const auto k = curvatures();
  const auto s = speeds();
  const auto pts = post(a.front + 7.0);
  const VehicleMotion motion{Pose2D{}, 2.0, 0.1, 0.1};  // 2 m/s on the free left arc
  std::vector<float> turn, speed, grid, turn1, speed1;
  with_grid.vote(pts, 0.0, motion, k, s, &turn, &speed, &grid);
  without.vote(pts, 0.0, motion, k, s, &turn1, &speed1);
  EXPECT_EQ(turn, turn1);
  EXPECT_EQ(speed, speed1);
  ASSERT_EQ(grid.size(), k.size() * s.size());
  const std::size_t straight = 20, left = 30, ns = s.size();
  auto g = [&](std::size_t i, double v) {
    return grid[i * ns + static_cast<std::size_t>(std::lround((v + 1.0) / 0.1))];
  };
  const double free_straight = with_grid.forwardFree()[straight];
  ASSERT_LT(free_straight, 8.0);
  ASSERT_GT(with_grid.forwardFree()[left], 10.0);  // free to its quarter turn
  const double safe = safeSpeed(v, free_straight);
  EXPECT_FLOAT_EQ(g(straight, 1.0), std::min(turnVote(v, free_straight, 1.0), speedVote(1.0, safe)));
  EXPECT_GT(g(straight, 1.0), -1.0f);               // slowly: good enough
  EXPECT_FLOAT_EQ(g(straight, safe + 0.2), -1.0f);  // too fast to stop before the post
  EXPECT_GT(g(left, safe + 0.2), g(straight, safe + 0.2));
  EXPECT_FLOAT_EQ(g(left, 3.0), 1.0f);  // the free arc at 3 m/s
  // Standing and backing: the lower of the two 1-D votes.
  for (std::size_t i = 0; i < k.size(); ++i) {
    EXPECT_FLOAT_EQ(g(i, 0.0), std::min(turn[i], speed[10]));
    EXPECT_FLOAT_EQ(g(i, -0.5), std::min(turn[i], speed[5]));
  }
}

// Backing out of a dead end: the grid is the lower of the two 1-D votes everywhere.
TEST(CoupledVotes, WhileBackingUpTheGridIsTheLowerOfTheTwoLines) {
  ArcEvaluatorParams a;
  ObstacleVoteParams v;
  BackUpParams b;
  ArcVoter voter(a, v, b);
  const auto k = curvatures();
  const auto s = speeds();
  std::vector<Point2f> wall;
  for (double y = -20; y <= 20; y += 0.1) wall.push_back({static_cast<float>(a.front + 1.0), static_cast<float>(y)});
  std::vector<float> turn, speed, grid;
  voter.vote(wall, 0.0, {Pose2D{}, 0.0, 0.0, 0.0}, k, s, &turn, &speed, &grid);
  voter.vote(wall, 2.0, {Pose2D{}, 0.0, 0.0, 0.0}, k, s, &turn, &speed, &grid);
  ASSERT_TRUE(voter.backingUp());
  for (std::size_t i = 0; i < k.size(); ++i)
    for (std::size_t j = 0; j < s.size(); ++j) ASSERT_FLOAT_EQ(grid[i * s.size() + j], std::min(turn[i], speed[j]));
}

// |k| v^2 <= max_lateral_accel per pair: a sharp turn is refused only where it is too fast.
TEST(CoupledVotes, LimitTurnRefusesASharpTurnOnlyAtSpeedsTooHighForIt) {
  LimitTurnParams p;  // 2 m/s^2, max_speed 5
  const auto k = curvatures();
  const auto s = speeds();
  std::vector<float> grid, speed_row, turn_row;
  limitCoupledVotes(p, k, s, 0.2, &grid);  // steering already at 0.2: no rate term there
  ASSERT_EQ(grid.size(), k.size() * s.size());
  const std::size_t ns = s.size(), sharp = 40;
  auto g = [&](std::size_t i, double v) {
    return grid[i * ns + static_cast<std::size_t>(std::lround((v + 1.0) / 0.1))];
  };
  EXPECT_FLOAT_EQ(g(sharp, 4.0), -1.0f);           // 0.2 * 16 = 3.2 m/s^2
  EXPECT_FLOAT_EQ(g(sharp, 2.0), 0.0f);            // 0.8 m/s^2
  EXPECT_FLOAT_EQ(g(sharp, -1.0), g(sharp, 1.0));  // reversing alike
  // Straight, 0.2 1/m from where the steering is: only the steering-rate term, at any speed.
  EXPECT_FLOAT_EQ(g(20, 1.0), -0.5f);
  EXPECT_FLOAT_EQ(g(20, 5.0), -0.5f);
  // Each row is the 1-D speed votes for that curvature, capped by its steering-rate vote.
  for (std::size_t i = 0; i < k.size(); i += 5) {
    limitSpeedVotes(p, s, k[i], &speed_row);
    limitTurnVotes(p, {k[i]}, 0.0, 0.2, &turn_row);
    for (std::size_t j = 0; j < ns; ++j) ASSERT_FLOAT_EQ(grid[i * ns + j], std::min(speed_row[j], turn_row[0]));
  }
}

// Driving the blocked straight arc: with the cap, no arc may be taken faster than the straight
// one allows (the steering is still on it); without, the free left arc may.
TEST(CoupledVotes, TheDrivenArcCapsEveryArcsSpeedUnlessTurnedOff) {
  ArcEvaluatorParams a;
  ObstacleVoteParams v;
  BackUpParams b;
  ArcVoter capped(a, v, b), free(a, v, b);
  free.setDrivenArcCap(false);
  const auto k = curvatures();
  const auto s = speeds();
  const auto pts = post(a.front + 7.0);
  const VehicleMotion motion{Pose2D{}, 2.0, 0.0, 0.0};  // on the straight arc, towards the post
  std::vector<float> turn, speed, with_cap, without_cap;
  capped.vote(pts, 0.0, motion, k, s, &turn, &speed, &with_cap);
  free.vote(pts, 0.0, motion, k, s, &turn, &speed, &without_cap);
  const std::size_t left = 30, ns = s.size();
  const double fast = safeSpeed(v, capped.forwardFree()[20]) + 0.2;
  const std::size_t j = static_cast<std::size_t>(std::lround((fast + 1.0) / 0.1));
  EXPECT_FLOAT_EQ(with_cap[left * ns + j], -1.0f);
  EXPECT_GT(without_cap[left * ns + j], -1.0f);
}
