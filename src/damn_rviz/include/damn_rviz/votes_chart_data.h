#pragma once
// What the VotesPanel's chart paints, as plain data (no ROS, no Qt), and the panel's pure
// logic: the command axis, the consistency check done before painting, and the mapping
// from a weight slider's position to a set_weights request. Unit-tested (test_votes_chart).
#include <string>
#include <vector>

#include "damn_rviz/palette.h"

namespace damn_rviz {

struct ChartBehavior {
  std::string name;
  double weight = 0.0;
  bool active = false;
  double age = -1.0;  // s since its votes were stamped, -1 = never received
  bool veto = false;
  std::vector<double> votes;  // on the arbiter's grid, same size as combined
};

// One axis of a coupled arbiter's grid (damn_msgs/VoteAxis).
struct ChartAxis {
  std::string name;  // "turn", "speed"
  std::string unit;  // "1/m", "m/s" or ""
  double min = 0.0, max = 1.0;
  std::size_t count = 0;
};

// One arbitration cycle, the paper's Figure 2: each behavior's votes (a, b), the combined
// votes (c), the smoothed votes and the interpolated command (d).
struct VotesChartData {
  std::string space;            // e.g. "turn"
  std::string unit;             // "1/m", "m/s" or ""
  std::string mode;             // "damn", "priority", "average"
  std::string weight_set;       // "" if none
  double min = 0.0, max = 1.0;  // command value of the first and the last option
  std::vector<double> combined;
  std::vector<double> smoothed;
  std::vector<bool> vetoed;  // empty or one per option
  bool valid = false;
  int peak_index = -1;   // best option in smoothed (valid only)
  double command = 0.0;  // interpolated command (valid only)
  std::string reason;    // why not valid
  std::vector<ChartBehavior> behaviors;
  // A coupled arbiter's grid: 2 axes (turn, speed); the votes above are row-major over them
  // (the last axis fastest). Empty for a 1-D arbiter.
  std::vector<ChartAxis> axes;
  std::vector<double> commands;  // the coupled command, one value per axis (valid only)
};

struct VotesChartSettings {
  bool reverse_axis = false;  // true: max at the left (turn: hard left on the left, like the paper)
  Color combined_color{1.0f, 0.67f, 0.0f, 1.0f};
  Color smoothed_color{0.0f, 0.67f, 1.0f, 1.0f};
  Color command_color{0.85f, 0.0f, 0.0f, 1.0f};
  Palette palette = Palette::kRedGreen;                // the grid image's vote colours
  Color grid_vetoed_color{0.08f, 0.08f, 0.08f, 1.0f};  // vetoed pairs in the grid image
  Color grid_marker_color{1.0f, 1.0f, 1.0f, 1.0f};     // the command's cross-hair (white: not in the palettes)
};

inline bool isGrid(const VotesChartData& d) { return !d.axes.empty(); }

// "" if the chart can paint `d`: at least 2 options, sizes agree, everything finite, min < max,
// peak_index in range when valid; a grid: 2 axes, sizes = count0 * count1, 2 finite commands. The chart paints nothing
// (and says why) otherwise.
std::string checkChartData(const VotesChartData& d);

// Option i's command value.
double optionValue(const VotesChartData& d, std::size_t i);

// Pixel x of command value v on a chart axis from `left` spanning `width` pixels.
double chartX(const VotesChartSettings& s, double min, double max, double v, double left, double width);

// A coupled state's smoothed votes as an image: one pixel per pair, the first axis (turn)
// across (reversed like the 1-D axis with reverse_axis: hard left on the left), the second
// (speed) up (the top row is the highest speed); palette colours, vetoed pairs dark.
struct GridImage {
  std::size_t width = 0, height = 0;
  std::vector<Color> pixels;  // row-major, top row first
};
GridImage gridImage(const VotesChartData& d, const VotesChartSettings& s);
// The same image of other values on the grid (a behavior's votes), with or without the vetoes.
GridImage gridImage(const VotesChartData& d, const VotesChartSettings& s, const std::vector<double>& values,
                    bool show_vetoes);

// Pixel position of the pair (v0, v1) on the grid image drawn into the rectangle (left, top,
// width, height): option values at their cells' centres.
struct PixelPoint {
  double x = 0.0, y = 0.0;
};
PixelPoint gridPixel(const VotesChartData& d, const VotesChartSettings& s, double v0, double v1, double left,
                     double top, double width, double height);

// The chart's title of the grid: "smoothed (damn)  k=0.05 1/m, v=2 m/s (peak 0.05, 2)" or
// "... no valid command: <reason>".
std::string gridTitle(const VotesChartData& d);

// Index of the largest value (first of equal maxima), -1 if empty.
int argMax(const std::vector<double>& v);

// A weight slider: integer positions 0..steps for weights 0..max_weight.
struct WeightSliderScale {
  double max_weight = 1.0;
  int steps = 1000;
};
// Slider position of a weight, clamped to [0, steps]; NaN -> 0.
int sliderFromWeight(const WeightSliderScale& scale, double weight);
// Weight of a slider position (clamped to [0, steps]).
double weightFromSlider(const WeightSliderScale& scale, int position);
// The range a slider needs so that every weight in `weights` fits: max(configured, largest weight).
WeightSliderScale scaleFor(double configured_max, const std::vector<double>& weights, int steps = 1000);

// A set_weights request (damn_msgs/SetWeights) without the ROS type.
struct WeightsRequest {
  std::vector<std::string> behaviors;
  std::vector<float> weights;
  std::string name;
};
// Moving one behavior's slider asks for that behavior's weight only (the others keep theirs),
// named `set_name` (shown as ArbiterState.weight_set).
WeightsRequest makeWeightsRequest(const std::string& behavior, const WeightSliderScale& scale, int position,
                                  const std::string& set_name);

// Text of a behavior's age/active state, e.g. "active, 0.05 s", "stale, 1.3 s", "never received".
std::string behaviorStateText(const ChartBehavior& b);

}  // namespace damn_rviz
