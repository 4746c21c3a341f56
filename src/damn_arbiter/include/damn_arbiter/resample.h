#pragma once
// Maps a behavior's votes from its own grid onto the arbiter's grid (DAMN lets every
// behavior vote on the options it knows): multi-linear interpolation inside the
// behavior's range, 0 ("no opinion") outside it.
#include <vector>

#include "damn_arbiter/command_space.h"

namespace damn_arbiter {

// `votes` has from.size() values; `out` gets to.size() values. Both spaces must have the
// same number of axes.
void resample(const CommandSpace& from, const std::vector<float>& votes, const CommandSpace& to,
              std::vector<float>* out);

// A coupled arbiter's use of a 1-D vote on one of its axes: out[flat] = line[option of `flat`
// along `axis`], the same vote for every option of the other axes. line has space.axis(axis).count
// values; out gets space.size().
void broadcast(const CommandSpace& space, std::size_t axis, const std::vector<float>& line, std::vector<float>* out);

}  // namespace damn_arbiter
