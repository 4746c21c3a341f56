#include "damn_behaviors/unit_resampling.h"

#include <algorithm>
#include <cmath>

namespace damn_behaviors {

void resampleUnits(double unit_min, double unit_max, const std::vector<float>& units,
                   const std::vector<double>& options, double width, std::vector<float>* votes) {
  votes->assign(options.size(), 0.0f);
  const std::size_t n = units.size();
  if (n < 2 || !(width > 0) || !(unit_min < unit_max)) return;
  const double spacing = (unit_max - unit_min) / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < options.size(); ++i) {
    double num = 0.0, den = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double d = options[i] - (unit_min + spacing * static_cast<double>(j));
      const double g = std::exp(-d * d / (2.0 * width * width));
      num += g * units[j];
      den += g;
    }
    (*votes)[i] = den > 0 ? static_cast<float>(std::max(-1.0, std::min(1.0, num / den))) : 0.0f;
  }
}

}  // namespace damn_behaviors
