#pragma once
// The VoteHistogram's geometry, without OGRE: where each candidate arc, bar and the command
// go in the message's frame, and their colours. The Visual only uploads this to OGRE, so the
// layout (rings, stacking, weight scaling, arcs vs axis) is unit-tested here.
#include <damn_msgs/ArbiterState.h>

#include <string>
#include <vector>

#include "damn_rviz/palette.h"
#include "damn_rviz/vote_histogram_settings.h"

namespace damn_rviz {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// One row of bars: a behavior, the combined or the smoothed votes.
struct Series {
  std::string name;  // behavior name, "combined" or "smoothed"
  int ring = 0;      // 0 = innermost
  Color color;
  std::vector<double> heights;  // bar height per option, in votes (before height_scale)
};

struct HistogramScene {
  Layout layout = Layout::kArcs;  // effective layout (never kAuto)
  std::vector<Vec3> fan;          // line list: 2 vertices per segment
  std::vector<Color> fan_colors;  // one per fan vertex
  std::vector<Vec3> bars;         // triangle list: 3 vertices per triangle
  std::vector<Color> bar_colors;  // one per bar vertex
  std::vector<Series> series;
  std::vector<Vec3> command_line;  // polyline of the chosen command (empty if hidden or not valid)
  Vec3 label_position;
  std::string label;  // e.g. "turn 0.0332 1/m (peak option 0.0350)"
  bool has_label = false;
};

// "" if the state can be drawn, else why not (empty votes, NaN/Inf, sizes that disagree, ...).
// A coupled state (with `axes`) is checked by validateGridState() (grid_fan_geometry.h).
std::string validateState(const damn_msgs::ArbiterState& state);

// Layout actually used for a space: kAuto -> arcs for "turn", axis otherwise.
Layout effectiveLayout(Layout layout, const std::string& space);

// Unit shown after command values: "1/m" for turn, "m/s" for speed, "" otherwise.
std::string unitOf(const std::string& space);

// Builds the scene of a state that passed validateState(); a coupled state's by buildGridScene().
void buildScene(const damn_msgs::ArbiterState& state, const VoteHistogramSettings& settings, HistogramScene* out);

// Point at distance s along the candidate of command value v (arcs: curvature v, arc length s;
// axis: s ahead, lateral offset of v on the axis).
Vec3 candidatePoint(const VoteHistogramSettings& settings, Layout layout, double min, double max, double v, double s);

}  // namespace damn_rviz
