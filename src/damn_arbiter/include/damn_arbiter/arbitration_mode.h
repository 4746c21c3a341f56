#pragma once
// How an arbiter turns votes into a command.
//   damn:     normalized weighted sum of all fresh votes, smoothed, best option refined
//             (the paper's command fusion).
//   priority: only the highest-weight fresh behavior's votes count (subsumption-style
//             baseline the paper argues against, sec. 2.1); lighter behaviors only break
//             its ties.
//   average:  weighted mean of each fresh behavior's preferred command (the vector-addition
//             / motor-schema baseline, which can pick a command no behavior wanted).
#include <string>

namespace damn_arbiter {

enum class ArbitrationMode { kDamn, kPriority, kAverage };

// Returns false (and leaves *mode alone) for an unknown name.
bool parseMode(const std::string& name, ArbitrationMode* mode);
std::string modeName(ArbitrationMode mode);

}  // namespace damn_arbiter
