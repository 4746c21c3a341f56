#pragma once
// A Gaussian "hump" of votes around a desired command (paper, sec. 2.2: goal seeking,
// STRIPE teleoperation, and the resampling of ALVINN's output units):
//   vote(c) = 2 exp(-(c - desired)^2 / (2 width^2)) - 1,  in [-1, 1].
#include <cmath>
#include <vector>

namespace damn_behaviors {

inline void gaussianVotes(const std::vector<double>& options, double desired, double width, std::vector<float>* votes) {
  votes->resize(options.size());
  for (std::size_t i = 0; i < options.size(); ++i) {
    const double d = options[i] - desired;
    (*votes)[i] = static_cast<float>(2.0 * std::exp(-d * d / (2.0 * width * width)) - 1.0);
  }
}

// Evenly spaced command values min .. max (count >= 2), as on a VoteArray.
inline std::vector<double> optionValues(double min, double max, int count) {
  std::vector<double> v(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) v[static_cast<std::size_t>(i)] = min + (max - min) * i / (count - 1);
  return v;
}

}  // namespace damn_behaviors
