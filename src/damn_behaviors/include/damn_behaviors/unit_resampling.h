#pragma once
// Resampling an ALVINN output layer onto the DAMN turn vote space (paper, Figure 5): each
// vote is the Gaussian-weighted mean of the output units around its curvature,
//   vote(k) = sum_j u_j g(k - k_j) / sum_j g(k - k_j),  g(d) = exp(-d^2 / (2 width^2)),
// so a coarse, noisy layer of ~30 units becomes a smooth vote over any number of options.
#include <vector>

namespace damn_behaviors {

// units evenly spaced over [unit_min, unit_max] (at least 2); width in curvature units (> 0).
void resampleUnits(double unit_min, double unit_max, const std::vector<float>& units,
                   const std::vector<double>& options, double width, std::vector<float>* votes);

}  // namespace damn_behaviors
