#pragma once
// The VoteHistogram on a coupled (2-D, turn x speed) state, without OGRE: a heat-map fan of
// the candidate arcs, each arc cut along its length into one cell per speed option (the
// slowest speed at the vehicle, the fastest at the arc's end), coloured by the smoothed vote
// of that (turn, speed) pair; the chosen arc and a marker at the chosen speed; the label
// "k=... 1/m, v=... m/s". Unit-tested in test_grid_fan_geometry.
#include <damn_msgs/ArbiterState.h>

#include <string>

#include "damn_rviz/histogram_geometry.h"
#include "damn_rviz/vote_histogram_settings.h"

namespace damn_rviz {

// A coupled state has `axes`; a 1-D state has none.
inline bool isGridState(const damn_msgs::ArbiterState& s) { return !s.axes.empty(); }

// "" if a coupled state is consistent: exactly 2 axes (other counts: why not), each finite with
// min < max and count >= 2; combined, smoothed, vetoed (or empty) and every behavior's votes
// have count0 * count1 values, all finite; when valid, 2 finite commands and peak_index in range.
std::string validateGridState(const damn_msgs::ArbiterState& state);

// "" if `layout` can draw the (valid) grid state: Arcs, or Auto with a first axis named
// "turn"; else why not (an Axis layout has no room for a second dimension).
std::string gridLayoutError(const damn_msgs::ArbiterState& state, Layout layout);

// Value of option i of an axis.
double axisValue(const damn_msgs::VoteAxis& axis, double i);
// Fractional option index of value v on an axis (0 .. count-1 inside the axis).
double axisIndex(const damn_msgs::VoteAxis& axis, double v);

// Arc length from the vehicle to the centre of the cell at fractional speed index j.
double speedDistance(const VoteHistogramSettings& settings, const damn_msgs::VoteAxis& speed, double j);

// Colour of pair (turn i, speed j): the palette's colour of its smoothed vote, vetoed pairs dark.
Color gridCellColor(const damn_msgs::ArbiterState& state, const VoteHistogramSettings& settings, std::size_t i,
                    std::size_t j);

// The vetoed colour of the fan (also the 1-D fan's).
constexpr Color kVetoedColor{0.08f, 0.08f, 0.08f, 1.f};

// Builds the scene of a grid state that passed validateGridState() and gridLayoutError():
// `bars` holds the cells (2 triangles each, turn-major like the votes, then the command
// marker's 2 triangles), `command_line` the chosen arc, `label` the command.
void buildGridScene(const damn_msgs::ArbiterState& state, const VoteHistogramSettings& settings, HistogramScene* out);

}  // namespace damn_rviz
