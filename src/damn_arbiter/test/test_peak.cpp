#include <gtest/gtest.h>

#include <cmath>

#include "damn_arbiter/gaussian_smoother.h"
#include "damn_arbiter/peak.h"

using namespace damn_arbiter;

namespace {
const CommandSpace kSpace = CommandSpace::line(0.0, 10.0, 11);  // step 1
}

TEST(Peak, ParabolaVertexOfKnownQuadratic) {
  // y = -(x - 4.3)^2 sampled at integers: the vertex is exactly 4.3.
  std::vector<double> y(11);
  for (int i = 0; i < 11; ++i) y[i] = -(i - 4.3) * (i - 4.3);
  const long p = bestOption(kSpace, y, {}, {0.0});
  EXPECT_EQ(p, 4);
  EXPECT_NEAR(refinePeak(kSpace, y, {}, p)[0], 4.3, 1e-12);
}

TEST(Peak, OffsetClampedToHalfStep) {
  // Not a quadratic: a steep left neighbour would push the vertex beyond half a step.
  std::vector<double> y = {0, 0, 0, 0.99, 1.0, 0.0, 0, 0, 0, 0, 0};
  const long p = bestOption(kSpace, y, {}, {0.0});
  ASSERT_EQ(p, 4);
  const double c = refinePeak(kSpace, y, {}, p)[0];
  EXPECT_GE(c, 3.5);
  EXPECT_LT(c, 4.0);
}

TEST(Peak, EdgesGiveTheEdgeValue) {
  std::vector<double> y(11);
  for (int i = 0; i < 11; ++i) y[i] = i;  // increasing: best is the last option
  EXPECT_EQ(bestOption(kSpace, y, {}, {0.0}), 10);
  EXPECT_DOUBLE_EQ(refinePeak(kSpace, y, {}, 10)[0], 10.0);
  for (int i = 0; i < 11; ++i) y[i] = -i;
  EXPECT_EQ(bestOption(kSpace, y, {}, {10.0}), 0);
  EXPECT_DOUBLE_EQ(refinePeak(kSpace, y, {}, 0)[0], 0.0);
}

TEST(Peak, TiesGoToOptionNearestPreviousCommand) {
  std::vector<double> y = {0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0};
  EXPECT_EQ(bestOption(kSpace, y, {}, {2.0}), 1);
  EXPECT_EQ(bestOption(kSpace, y, {}, {7.4}), 8);
  std::vector<double> flat(11, 0.5);
  EXPECT_EQ(bestOption(kSpace, flat, {}, {6.2}), 6);
  EXPECT_EQ(bestOption(kSpace, flat, {}, {0.0}), 0);
}

TEST(Peak, VetoedOptionsSkippedAndNotApproached) {
  std::vector<double> y = {0, 0, 0, 0.8, 1.0, 0.9, 0, 0, 0, 0, 0};
  std::vector<std::uint8_t> veto(11, 0);
  veto[4] = 1;
  const long p = bestOption(kSpace, y, veto, {0.0});
  EXPECT_EQ(p, 5);
  // The parabola through 4, 5, 6 would move left, towards the vetoed option 4: it stays put.
  EXPECT_DOUBLE_EQ(refinePeak(kSpace, y, veto, p)[0], 5.0);
  std::vector<std::uint8_t> all(11, 1);
  EXPECT_EQ(bestOption(kSpace, y, all, {0.0}), -1);
}

TEST(Smoother, FlatStaysFlatAtEdges) {
  GaussianSmoother s(kSpace, {2.0});
  std::vector<double> in(11, 0.7), out;
  s.apply(in, &out);
  for (double v : out) EXPECT_NEAR(v, 0.7, 1e-12);
}

TEST(Smoother, ImpulseSpreadsAsGaussian) {
  GaussianSmoother s(CommandSpace::line(-10.0, 10.0, 41), {1.0});  // step 0.5, sigma 2 options
  std::vector<double> in(41, 0.0), out;
  in[20] = 1.0;
  s.apply(in, &out);
  double norm = 0;
  for (int k = -6; k <= 6; ++k) norm += std::exp(-0.5 * k * k / 4.0);
  for (int k = -6; k <= 6; ++k) EXPECT_NEAR(out[20 + k], std::exp(-0.5 * k * k / 4.0) / norm, 1e-12) << k;
  EXPECT_DOUBLE_EQ(out[20 + 7], 0.0);  // beyond 3 sigma
}

TEST(Smoother, RejectsBadSigma) {
  EXPECT_THROW(GaussianSmoother(kSpace, {-1.0}), std::invalid_argument);
  EXPECT_THROW(GaussianSmoother(kSpace, {NAN}), std::invalid_argument);
  EXPECT_THROW(GaussianSmoother(kSpace, {1.0, 1.0}), std::invalid_argument);
}
