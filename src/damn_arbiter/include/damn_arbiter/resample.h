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

}  // namespace damn_arbiter
