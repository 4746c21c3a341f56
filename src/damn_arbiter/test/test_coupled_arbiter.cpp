// The coupled (turn x speed) arbiter core against a naive re-computation, mixed 1-D and 2-D
// voters, validation, expiry and veto.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "damn_arbiter/arbiter_core.h"

using namespace damn_arbiter;

namespace {
constexpr int kTurns = 81, kSpeeds = 61;

ArbiterParams coupledParams(double turn_sigma = 0.01, double speed_sigma = 0.1) {
  ArbiterParams p;
  p.space = "drive";
  p.axes = {ArbiterParams::axisDefaults("turn"), ArbiterParams::axisDefaults("speed")};
  p.axes[0].smoothing_sigma = turn_sigma;
  p.axes[1].smoothing_sigma = speed_sigma;
  p.behaviors = {{"avoid", 0.75, true, true, true}, {"goal", 0.25}, {"limit", 0.1, true, true}};
  return p;
}

Ballot grid(const std::string& name, double stamp, const std::vector<float>& votes) {
  Ballot b;
  b.behavior = name;
  b.stamp = stamp;
  b.axis_names = {"turn", "speed"};
  b.axes = {Axis{-0.2, 0.2, kTurns}, Axis{-1.0, 5.0, kSpeeds}};
  b.votes = votes;
  return b;
}

Ballot line(const std::string& name, double stamp, const std::string& axis, double min, double max,
            const std::vector<float>& votes) {
  Ballot b;
  b.behavior = name;
  b.stamp = stamp;
  b.axis = axis;
  b.min = min;
  b.max = max;
  b.votes = votes;
  return b;
}

std::vector<float> randomVotes(std::mt19937* rng, std::size_t n, double p_veto) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::bernoulli_distribution veto(p_veto);
  std::vector<float> v(n);
  for (float& x : v) x = veto(*rng) ? -1.0f : u(*rng);
  return v;
}

// Deliberately naive: weighted sum, a 2-D Gaussian over the options inside the grid (renormalised
// over them), the best non-vetoed option (ties: nearest previous in options), a parabola per axis.
struct NaiveResult {
  std::vector<double> smoothed;
  long peak = -1;
  double turn = 0, speed = 0;
};

NaiveResult naive(const std::vector<std::vector<float>>& votes, const std::vector<double>& w,
                  const std::vector<bool>& veto, double st, double ss, const std::vector<double>& previous) {
  const double dt = 0.4 / (kTurns - 1), ds = 6.0 / (kSpeeds - 1);
  const int n = kTurns * kSpeeds;
  std::vector<double> combined(n, 0.0);
  std::vector<bool> vetoed(n, false);
  double wsum = 0;
  for (double x : w) wsum += x;
  for (std::size_t b = 0; b < votes.size(); ++b)
    for (int i = 0; i < n; ++i) {
      combined[i] += w[b] * votes[b][i] / wsum;
      if (veto[b] && votes[b][i] <= -1.0f + 1e-6f) vetoed[i] = true;
    }
  NaiveResult r;
  r.smoothed.assign(n, 0.0);
  const int rt = static_cast<int>(std::ceil(3.0 * (st / dt))), rs = static_cast<int>(std::ceil(3.0 * (ss / ds)));
  for (int i = 0; i < kTurns; ++i)
    for (int j = 0; j < kSpeeds; ++j) {
      double sum = 0, norm = 0;
      for (int k = -rt; k <= rt; ++k)
        for (int l = -rs; l <= rs; ++l) {
          const int a = i + k, c = j + l;
          if (a < 0 || a >= kTurns || c < 0 || c >= kSpeeds) continue;
          const double g =
              std::exp(-(k * dt) * (k * dt) / (2 * st * st)) * std::exp(-(l * ds) * (l * ds) / (2 * ss * ss));
          sum += g * combined[a * kSpeeds + c];
          norm += g;
        }
      r.smoothed[i * kSpeeds + j] = sum / norm;
    }
  double best = -std::numeric_limits<double>::infinity(), best_dist = 0;
  const double pi = (previous[0] + 0.2) / dt, pj = (previous[1] + 1.0) / ds;
  for (int f = 0; f < n; ++f) {
    if (vetoed[f]) continue;
    const int i = f / kSpeeds, j = f % kSpeeds;
    const double dist = std::hypot(i - pi, j - pj);
    if (r.smoothed[f] > best + 1e-9 || (std::abs(r.smoothed[f] - best) <= 1e-9 && dist < best_dist)) {
      best = std::max(best, r.smoothed[f]);
      best_dist = dist;
      r.peak = f;
    }
  }
  const int i = static_cast<int>(r.peak / kSpeeds), j = static_cast<int>(r.peak % kSpeeds);
  auto vertex = [](double a, double b, double c) {
    const double den = a - 2 * b + c;
    return den < 0 ? std::max(-0.5, std::min(0.5, 0.5 * (a - c) / den)) : 0.0;
  };
  auto S = [&](int a, int c) { return r.smoothed[a * kSpeeds + c]; };
  auto V = [&](int a, int c) { return static_cast<bool>(vetoed[a * kSpeeds + c]); };
  double oi = 0, oj = 0;
  if (i > 0 && i < kTurns - 1) {
    oi = vertex(S(i - 1, j), S(i, j), S(i + 1, j));
    if ((oi < 0 && V(i - 1, j)) || (oi > 0 && V(i + 1, j))) oi = 0;
  }
  if (j > 0 && j < kSpeeds - 1) {
    oj = vertex(S(i, j - 1), S(i, j), S(i, j + 1));
    if ((oj < 0 && V(i, j - 1)) || (oj > 0 && V(i, j + 1))) oj = 0;
  }
  r.turn = -0.2 + (i + oi) * dt;
  r.speed = -1.0 + (j + oj) * ds;
  return r;
}
}  // namespace

TEST(CoupledParams, CheckNamesTheAxis) {
  ArbiterParams p = coupledParams();
  EXPECT_EQ(p.check(), "");
  p.axes[1].count = 1;
  EXPECT_EQ(p.check(), "speed/count: must be at least 2");
  p = coupledParams();
  p.axes[0].max = -0.3;
  EXPECT_EQ(p.check(), "turn/min: must be less than max");
  p = coupledParams();
  p.axes.pop_back();
  EXPECT_EQ(p.check().rfind("axes:", 0), 0u) << p.check();
  p = coupledParams();
  p.axes[1].name = "turn";
  EXPECT_EQ(p.check(), "axes: 'turn' listed twice");
  p = coupledParams();
  p.axes[1].count = 200;  // 81 x 200 = 16200 > max_options 10000
  EXPECT_EQ(p.check().rfind("axes: the grid has more options", 0), 0u) << p.check();
  p = coupledParams();
  p.axes[1].smoothing_sigma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ArbiterCore{p}, std::invalid_argument);
}

// Random grid votes (some vetoes), random weights: the coupled core gives the naive result.
TEST(CoupledArbiter, MatchesNaiveRecomputation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uw(0.05, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    ArbiterParams p = coupledParams(trial % 2 ? 0.01 : 0.02, trial % 3 ? 0.1 : 0.25);
    for (BehaviorParams& b : p.behaviors) b.weight = uw(rng);
    ArbiterCore core(p);
    std::vector<std::vector<float>> votes;
    std::vector<double> w;
    std::vector<bool> veto;
    for (const BehaviorParams& b : p.behaviors) {
      votes.push_back(randomVotes(&rng, kTurns * kSpeeds, b.veto ? 0.05 : 0.0));
      ASSERT_EQ(core.submit(grid(b.name, 1.0, votes.back()), 1.0), RejectReason::kNone);
      w.push_back(b.weight);
      veto.push_back(b.veto);
    }
    const ArbitrationResult& r = core.arbitrate(1.1);
    ASSERT_TRUE(r.fusion.valid) << r.fusion.reason;
    const NaiveResult e = naive(votes, w, veto, p.axes[0].smoothing_sigma, p.axes[1].smoothing_sigma, {0.0, 0.0});
    for (std::size_t i = 0; i < e.smoothed.size(); i += 97) ASSERT_NEAR(r.fusion.smoothed[i], e.smoothed[i], 1e-9);
    EXPECT_EQ(r.fusion.peak_index, e.peak) << "trial " << trial;
    ASSERT_EQ(r.commands.size(), 2u);
    EXPECT_NEAR(r.commands[0], e.turn, 1e-9);
    EXPECT_NEAR(r.commands[1], e.speed, 1e-9);
    EXPECT_DOUBLE_EQ(r.command, r.commands[0]);
  }
}

// 1-D voters only, each on one axis: the coupled arbiter decides what a turn and a speed
// arbiter decide apart (the weighted sum of broadcast votes is separable).
TEST(CoupledArbiter, OneAxisVotersReproduceTwoArbiters) {
  std::mt19937 rng(3);
  ArbiterParams c = coupledParams();
  c.behaviors = {{"steer", 0.6}, {"throttle", 0.4}, {"steer2", 0.3}};
  ArbiterCore coupled(c);
  ArbiterParams t = ArbiterParams::defaultsFor("turn"), s = ArbiterParams::defaultsFor("speed");
  t.behaviors = {{"steer", 0.6}, {"steer2", 0.3}};
  s.behaviors = {{"throttle", 0.4}};
  ArbiterCore turn(t), speed(s);
  for (int trial = 0; trial < 10; ++trial) {
    const double now = 1.0 + trial;
    std::vector<float> a = randomVotes(&rng, kTurns, 0), b = randomVotes(&rng, kTurns, 0),
                       v = randomVotes(&rng, kSpeeds, 0);
    ASSERT_EQ(coupled.submit(line("steer", now, "turn", -0.2, 0.2, a), now), RejectReason::kNone);
    ASSERT_EQ(coupled.submit(line("steer2", now, "turn", -0.2, 0.2, b), now), RejectReason::kNone);
    ASSERT_EQ(coupled.submit(line("throttle", now, "speed", -1, 5, v), now), RejectReason::kNone);
    ASSERT_EQ(turn.submit(line("steer", now, "", -0.2, 0.2, a), now), RejectReason::kNone);
    ASSERT_EQ(turn.submit(line("steer2", now, "turn", -0.2, 0.2, b), now), RejectReason::kNone);
    ASSERT_EQ(speed.submit(line("throttle", now, "", -1, 5, v), now), RejectReason::kNone);
    const ArbitrationResult& r = coupled.arbitrate(now);
    ASSERT_TRUE(r.fusion.valid);
    EXPECT_NEAR(r.commands[0], turn.arbitrate(now).command, 1e-9);
    EXPECT_NEAR(r.commands[1], speed.arbitrate(now).command, 1e-9);
  }
}

// The coupling itself: a tight free arc is good only slowly, the straight one at any speed.
// The speed chosen depends on the arc chosen, which two 1-D arbiters cannot express.
TEST(CoupledArbiter, SpeedDependsOnTheArc) {
  ArbiterParams p = coupledParams(0.0, 0.0);
  ArbiterCore core(p);
  std::vector<float> avoid(kTurns * kSpeeds, -1.0f);
  const int straight = 40, left = 70;
  for (int j = 0; j < kSpeeds; ++j) {
    const double v = -1.0 + j * 0.1;
    avoid[left * kSpeeds + j] = v >= 0 && v <= 1.0 ? 1.0f : -1.0f;      // left arc: free for 1 m/s
    avoid[straight * kSpeeds + j] = v >= 0 && v <= 4.0 ? 0.9f : -1.0f;  // straight: free for 4 m/s, less liked
  }
  std::vector<float> goal_speed(kSpeeds);
  for (int j = 0; j < kSpeeds; ++j) goal_speed[j] = static_cast<float>(1.0 - std::abs(-1.0 + j * 0.1 - 3.0) / 4.0);
  ASSERT_EQ(core.submit(grid("avoid", 0.0, avoid), 0.0), RejectReason::kNone);
  ASSERT_EQ(core.submit(line("goal", 0.0, "speed", -1, 5, goal_speed), 0.0), RejectReason::kNone);
  ArbitrationResult r = core.arbitrate(0.0);
  ASSERT_TRUE(r.fusion.valid) << r.fusion.reason;
  // 0.75 * 0.9 + 0.25 * 1 (straight at 3 m/s) beats 0.75 * 1 + 0.25 * 0.5 (left at 1 m/s).
  EXPECT_NEAR(r.commands[0], 0.0, 1e-9);
  EXPECT_NEAR(r.commands[1], 3.0, 1e-9);
  // Straight blocked: the left arc, and only at the speed it is free for.
  for (int j = 0; j < kSpeeds; ++j) avoid[straight * kSpeeds + j] = -1.0f;
  ASSERT_EQ(core.submit(grid("avoid", 0.1, avoid), 0.1), RejectReason::kNone);
  r = core.arbitrate(0.1);
  ASSERT_TRUE(r.fusion.valid);
  EXPECT_NEAR(r.commands[0], -0.2 + left * 0.005, 1e-9);
  // At most 1 m/s: the parabola through 0.9, 1.0 and the vetoed 1.1 m/s moves away from the veto.
  EXPECT_GT(r.commands[1], 0.9);
  EXPECT_LE(r.commands[1], 1.0);
}

TEST(CoupledArbiter, OneBehaviorsVotesOnSeveralAxesAreAveragedAndKeepTheirVetoes) {
  ArbiterParams p = coupledParams(0.0, 0.0);
  p.behaviors = {{"avoid", 1.0, true, true}};
  ArbiterCore core(p);
  std::vector<float> t(kTurns, 0.5f), s(kSpeeds, -0.5f);
  t[10] = -1.0f;  // a vetoed turn
  s[50] = 1.0f;
  ASSERT_EQ(core.submit(line("avoid", 0.0, "turn", -0.2, 0.2, t), 0.0), RejectReason::kNone);
  ASSERT_EQ(core.submit(line("avoid", 0.0, "speed", -1, 5, s), 0.0), RejectReason::kNone);
  const ArbitrationResult& r = core.arbitrate(0.0);
  ASSERT_TRUE(r.fusion.valid);
  const std::vector<float>& cast = core.behaviors()[0].votes;
  EXPECT_FLOAT_EQ(cast[3 * kSpeeds + 7], 0.0f);    // (0.5 - 0.5) / 2
  EXPECT_FLOAT_EQ(cast[3 * kSpeeds + 50], 0.75f);  // (0.5 + 1) / 2
  for (int j = 0; j < kSpeeds; ++j) {
    EXPECT_FLOAT_EQ(cast[10 * kSpeeds + j], -1.0f);  // the veto stays one whatever the speed vote
    EXPECT_TRUE(r.fusion.vetoed[10 * kSpeeds + j]);
  }
  EXPECT_NEAR(r.commands[1], 4.0, 1e-9);
}

TEST(CoupledArbiter, RejectsVotesOnOtherAxes) {
  ArbiterCore core(coupledParams());
  const std::vector<float> ok(kTurns * kSpeeds, 0.0f);
  Ballot b = grid("avoid", 0.0, ok);
  std::swap(b.axis_names[0], b.axis_names[1]);  // right sizes, wrong order
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kWrongAxes);
  b = grid("avoid", 0.0, ok);
  b.axis_names[1] = "pan";
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kWrongAxes);
  b = grid("avoid", 0.0, ok);
  b.axes.pop_back();
  b.axis_names.pop_back();
  b.votes.resize(kTurns);
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kWrongAxes);  // one axis of two
  EXPECT_EQ(core.submit(line("goal", 0.0, "pan", -1, 1, {0.f, 0.f}), 0.0), RejectReason::kWrongAxes);
  EXPECT_EQ(core.submit(line("goal", 0.0, "", -1, 1, {0.f, 0.f}), 0.0), RejectReason::kWrongAxes);
  b = grid("avoid", 0.0, ok);
  b.votes.pop_back();
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kBadGrid);
  b = grid("avoid", 0.0, ok);
  b.axes[1].count = 1;
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kBadGrid);
  b = grid("avoid", 0.0, ok);
  b.axes[0].max = -0.2;
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kBadRange);
  b = grid("avoid", 0.0, ok);
  b.axes[1].min = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kNonFinite);
  b = grid("avoid", 0.0, ok);
  b.votes[100] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kNonFinite);
  b = grid("avoid", 0.0, ok);
  b.votes[100] = 1.5f;
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kOutOfRange);
  b = grid("avoid", 0.0, ok);
  b.axes.clear();  // a VoteGrid without axes
  b.axis_names = {""};
  EXPECT_EQ(core.submit(b, 0.0), RejectReason::kWrongAxes);
  const auto& avoid = core.behaviors()[0];
  EXPECT_EQ(avoid.rejected[static_cast<std::size_t>(RejectReason::kWrongAxes)], 4u);
  EXPECT_EQ(avoid.accepted, 0u);
  // A 1-D arbiter takes no grid.
  ArbiterParams t = ArbiterParams::defaultsFor("turn");
  t.behaviors = {{"avoid", 1.0}};
  ArbiterCore one(t);
  EXPECT_EQ(one.submit(grid("avoid", 0.0, ok), 0.0), RejectReason::kWrongAxes);
  EXPECT_EQ(one.submit(line("avoid", 0.0, "speed", -1, 5, {0.f, 0.f}), 0.0), RejectReason::kWrongAxes);
}

// Each part expires on its own; a required behavior whose parts all expired stops the vehicle.
TEST(CoupledArbiter, PartsExpireOnTheirOwn) {
  ArbiterParams p = coupledParams(0.0, 0.0);
  ArbiterCore core(p);
  std::vector<float> avoid(kTurns * kSpeeds, 0.0f);
  avoid[60 * kSpeeds + 30] = 1.0f;
  std::vector<float> t(kTurns, 0.0f);
  t[20] = 0.5f;
  ASSERT_EQ(core.submit(grid("avoid", 0.0, avoid), 0.0), RejectReason::kNone);
  Ballot turn_line = line("avoid", 0.5, "turn", -0.2, 0.2, t);
  turn_line.lifetime = 1.0;
  ASSERT_EQ(core.submit(turn_line, 0.5), RejectReason::kNone);
  ArbitrationResult r = core.arbitrate(0.9);  // both fresh: their mean, 0.5 at the grid's +1, 0.25 at the line's
  ASSERT_TRUE(r.fusion.valid);
  EXPECT_NEAR(r.commands[0], -0.2 + 60 * 0.005, 1e-9);
  r = core.arbitrate(1.2);  // the grid (vote_timeout 1 s) expired, the line (lifetime 1 s) not
  ASSERT_TRUE(r.fusion.valid);
  EXPECT_NEAR(r.commands[0], -0.2 + 20 * 0.005, 1e-9);
  EXPECT_TRUE(core.behaviors()[0].active);
  EXPECT_NEAR(core.behaviors()[0].age, 0.7, 1e-9);  // since its newest votes
  r = core.arbitrate(1.6);
  EXPECT_FALSE(r.fusion.valid);
  EXPECT_EQ(r.fusion.reason, "no fresh votes");
  EXPECT_EQ(r.commands, (std::vector<double>{0.0, 0.0}));  // the fallbacks
}

TEST(CoupledArbiter, EverythingVetoedIsInvalid) {
  ArbiterCore core(coupledParams());
  ASSERT_EQ(core.submit(grid("avoid", 0.0, std::vector<float>(kTurns * kSpeeds, -1.0f)), 0.0), RejectReason::kNone);
  ASSERT_EQ(core.submit(line("goal", 0.0, "turn", -0.2, 0.2, std::vector<float>(kTurns, 1.0f)), 0.0),
            RejectReason::kNone);
  const ArbitrationResult& r = core.arbitrate(0.0);
  EXPECT_FALSE(r.fusion.valid);
  EXPECT_EQ(r.fusion.peak_index, -1);
}

// The baselines on the grid: priority takes the heaviest behavior's best pair (lighter ones
// break its ties), average the weighted mean of each behavior's best pair.
TEST(CoupledArbiter, PriorityAndAverageModesWorkOnTheGrid) {
  ArbiterParams p = coupledParams(0.0, 0.0);
  p.behaviors = {{"heavy", 0.7}, {"light", 0.3}};
  std::vector<float> heavy(kTurns * kSpeeds, 0.0f), light(kTurns * kSpeeds, 0.0f);
  for (int j = 0; j < kSpeeds; ++j) heavy[60 * kSpeeds + j] = 1.0f;  // turn 0.1, any speed
  light[20 * kSpeeds + 40] = 1.0f;                                   // turn -0.1 at 3 m/s
  light[60 * kSpeeds + 30] = 0.5f;                                   // turn 0.1 at 2 m/s
  p.mode = ArbitrationMode::kPriority;
  ArbiterCore priority(p);
  ASSERT_EQ(priority.submit(grid("heavy", 0.0, heavy), 0.0), RejectReason::kNone);
  ASSERT_EQ(priority.submit(grid("light", 0.0, light), 0.0), RejectReason::kNone);
  const ArbitrationResult& r = priority.arbitrate(0.0);
  ASSERT_TRUE(r.fusion.valid);
  EXPECT_NEAR(r.commands[0], 0.1, 1e-9);  // heavy's turn; light breaks the tie of its speeds
  EXPECT_NEAR(r.commands[1], 2.0, 1e-9);
  p.mode = ArbitrationMode::kAverage;
  ArbiterCore average(p);
  ASSERT_EQ(average.submit(grid("heavy", 0.0, heavy), 0.0), RejectReason::kNone);
  ASSERT_EQ(average.submit(grid("light", 0.0, light), 0.0), RejectReason::kNone);
  const ArbitrationResult& a = average.arbitrate(0.0);
  ASSERT_TRUE(a.fusion.valid);
  // heavy's best: turn 0.1 at the speed nearest the previous command (0 m/s); light's: (-0.1, 3).
  EXPECT_NEAR(a.commands[0], 0.7 * 0.1 + 0.3 * -0.1, 1e-9);
  EXPECT_NEAR(a.commands[1], 0.7 * 0.0 + 0.3 * 3.0, 1e-9);
}
