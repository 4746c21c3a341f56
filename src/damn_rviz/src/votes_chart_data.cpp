#include "damn_rviz/votes_chart_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace damn_rviz {

namespace {
bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

std::string checkGridData(const VotesChartData& d) {
  if (d.axes.size() != 2)
    return "coupled state with " + std::to_string(d.axes.size()) + " axes: only 2 (turn x speed) can be shown";
  for (const ChartAxis& a : d.axes) {
    if (!std::isfinite(a.min) || !std::isfinite(a.max)) return "axis '" + a.name + "': min or max is NaN or Inf";
    if (!(a.min < a.max)) return "axis '" + a.name + "': min must be < max";
    if (a.count < 2) return "axis '" + a.name + "': count must be >= 2";
  }
  const std::size_t n = d.axes[0].count * d.axes[1].count;
  auto size = [&](const char* what, std::size_t got) {
    return std::string(what) + " has " + std::to_string(got) + " values, the grid " + std::to_string(n);
  };
  if (d.combined.size() != n) return size("combined", d.combined.size());
  if (d.smoothed.size() != n) return size("smoothed", d.smoothed.size());
  if (!d.vetoed.empty() && d.vetoed.size() != n) return size("vetoed", d.vetoed.size());
  if (!allFinite(d.combined)) return "combined contains NaN or Inf";
  if (!allFinite(d.smoothed)) return "smoothed contains NaN or Inf";
  if (d.valid) {
    if (d.commands.size() != 2) return "commands has " + std::to_string(d.commands.size()) + " values, axes 2";
    if (!allFinite(d.commands)) return "commands contain NaN or Inf";
    if (d.peak_index < 0 || static_cast<std::size_t>(d.peak_index) >= n) return "peak_index out of range";
  }
  for (const ChartBehavior& b : d.behaviors) {
    if (b.votes.size() != n)
      return "behavior '" + b.name + "' has " + std::to_string(b.votes.size()) + " votes, the grid " +
             std::to_string(n);
    if (!allFinite(b.votes)) return "votes of behavior '" + b.name + "' contain NaN or Inf";
    if (!std::isfinite(b.weight)) return "weight of behavior '" + b.name + "' is NaN or Inf";
    if (!std::isfinite(b.age)) return "age of behavior '" + b.name + "' is NaN or Inf";
  }
  return "";
}

}  // namespace

std::string checkChartData(const VotesChartData& d) {
  if (isGrid(d)) return checkGridData(d);
  const std::size_t n = d.combined.size();
  if (n == 0) return "no votes (combined is empty)";
  if (n < 2) return "only one option (combined has 1 value)";
  if (d.smoothed.size() != n)
    return "smoothed has " + std::to_string(d.smoothed.size()) + " values, combined " + std::to_string(n);
  if (!d.vetoed.empty() && d.vetoed.size() != n)
    return "vetoed has " + std::to_string(d.vetoed.size()) + " values, combined " + std::to_string(n);
  if (!std::isfinite(d.min) || !std::isfinite(d.max)) return "min or max is NaN or Inf";
  if (!(d.min < d.max)) return "min must be < max";
  if (!allFinite(d.combined)) return "combined contains NaN or Inf";
  if (!allFinite(d.smoothed)) return "smoothed contains NaN or Inf";
  if (d.valid) {
    if (!std::isfinite(d.command)) return "command is NaN or Inf";
    if (d.peak_index < 0 || static_cast<std::size_t>(d.peak_index) >= n) return "peak_index out of range";
  }
  for (const ChartBehavior& b : d.behaviors) {
    if (b.votes.size() != n)
      return "behavior '" + b.name + "' has " + std::to_string(b.votes.size()) + " votes, combined " +
             std::to_string(n);
    if (!allFinite(b.votes)) return "votes of behavior '" + b.name + "' contain NaN or Inf";
    if (!std::isfinite(b.weight)) return "weight of behavior '" + b.name + "' is NaN or Inf";
    if (!std::isfinite(b.age)) return "age of behavior '" + b.name + "' is NaN or Inf";
  }
  return "";
}

double optionValue(const VotesChartData& d, std::size_t i) {
  const std::size_t n = d.combined.size();
  if (n < 2) return d.min;
  return d.min + (d.max - d.min) * static_cast<double>(i) / static_cast<double>(n - 1);
}

double chartX(const VotesChartSettings& s, double min, double max, double v, double left, double width) {
  double f = (v - min) / (max - min);
  if (s.reverse_axis) f = 1.0 - f;
  return left + f * width;
}

GridImage gridImage(const VotesChartData& d, const VotesChartSettings& s) { return gridImage(d, s, d.smoothed, true); }

GridImage gridImage(const VotesChartData& d, const VotesChartSettings& s, const std::vector<double>& values,
                    bool show_vetoes) {
  GridImage img;
  img.width = d.axes[0].count;
  img.height = d.axes[1].count;
  img.pixels.resize(img.width * img.height);
  for (std::size_t i = 0; i < img.width; ++i) {
    const std::size_t col = s.reverse_axis ? img.width - 1 - i : i;
    for (std::size_t j = 0; j < img.height; ++j) {
      const std::size_t k = i * img.height + j;
      const std::size_t row = img.height - 1 - j;
      img.pixels[row * img.width + col] =
          show_vetoes && !d.vetoed.empty() && d.vetoed[k] ? s.grid_vetoed_color : voteColor(s.palette, values[k]);
    }
  }
  return img;
}

PixelPoint gridPixel(const VotesChartData& d, const VotesChartSettings& s, double v0, double v1, double left,
                     double top, double width, double height) {
  const ChartAxis &a0 = d.axes[0], &a1 = d.axes[1];
  double f0 = (v0 - a0.min) / (a0.max - a0.min) * static_cast<double>(a0.count - 1);  // option index
  if (s.reverse_axis) f0 = static_cast<double>(a0.count - 1) - f0;
  const double f1 = (v1 - a1.min) / (a1.max - a1.min) * static_cast<double>(a1.count - 1);
  PixelPoint p;
  p.x = left + (f0 + 0.5) * width / static_cast<double>(a0.count);
  p.y = top + height - (f1 + 0.5) * height / static_cast<double>(a1.count);
  return p;
}

std::string gridTitle(const VotesChartData& d) {
  std::string t = "smoothed (" + d.mode + ")  ";
  if (!d.valid) return t + "no valid command: " + d.reason;
  const ChartAxis &a0 = d.axes[0], &a1 = d.axes[1];
  const std::size_t n1 = a1.count;
  const std::size_t pi = static_cast<std::size_t>(d.peak_index) / n1, pj = static_cast<std::size_t>(d.peak_index) % n1;
  auto value = [](const ChartAxis& a, std::size_t i) {
    return a.min + (a.max - a.min) * static_cast<double>(i) / static_cast<double>(a.count - 1);
  };
  char buf[200];
  std::snprintf(buf, sizeof(buf), "k=%.4g%s%s, v=%.3g%s%s (peak %.4g, %.3g)", d.commands[0], a0.unit.empty() ? "" : " ",
                a0.unit.c_str(), d.commands[1], a1.unit.empty() ? "" : " ", a1.unit.c_str(), value(a0, pi),
                value(a1, pj));
  return t + buf;
}

int argMax(const std::vector<double>& v) {
  if (v.empty()) return -1;
  return static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin());
}

int sliderFromWeight(const WeightSliderScale& scale, double weight) {
  if (!std::isfinite(weight) || weight <= 0.0 || !(scale.max_weight > 0.0)) return 0;
  const double p = std::round(weight / scale.max_weight * scale.steps);
  return static_cast<int>(std::min<double>(p, scale.steps));
}

double weightFromSlider(const WeightSliderScale& scale, int position) {
  position = std::max(0, std::min(position, scale.steps));
  return scale.max_weight * static_cast<double>(position) / static_cast<double>(scale.steps);
}

WeightSliderScale scaleFor(double configured_max, const std::vector<double>& weights, int steps) {
  WeightSliderScale s;
  s.steps = std::max(1, steps);
  s.max_weight = std::isfinite(configured_max) && configured_max > 0.0 ? configured_max : 1.0;
  for (double w : weights)
    if (std::isfinite(w) && w > s.max_weight) s.max_weight = w;
  return s;
}

WeightsRequest makeWeightsRequest(const std::string& behavior, const WeightSliderScale& scale, int position,
                                  const std::string& set_name) {
  WeightsRequest r;
  r.behaviors.push_back(behavior);
  r.weights.push_back(static_cast<float>(weightFromSlider(scale, position)));
  r.name = set_name;
  return r;
}

std::string behaviorStateText(const ChartBehavior& b) {
  if (b.age < 0.0) return "never received";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%s, %.2f s", b.active ? "active" : "stale", b.age);
  return buf;
}

}  // namespace damn_rviz
