#include "damn_arbiter/gaussian_smoother.h"

#include <cmath>
#include <stdexcept>

namespace damn_arbiter {

GaussianSmoother::GaussianSmoother(const CommandSpace& space, const std::vector<double>& sigma)
    : space_(space), kernels_(space.dims()) {
  if (sigma.size() != space.dims()) throw std::invalid_argument("smoothing_sigma: need one value per axis");
  for (std::size_t d = 0; d < space.dims(); ++d) {
    if (!std::isfinite(sigma[d]) || sigma[d] < 0.0)
      throw std::invalid_argument("smoothing_sigma must be finite and >= 0");
    const Axis& axis = space.axis(d);
    const double s = sigma[d] / axis.step();  // in options
    AxisKernel& k = kernels_[d];
    if (s <= 0.0) continue;
    enabled_ = true;
    k.radius = std::min(static_cast<int>(std::ceil(3.0 * s)), axis.count - 1);
    k.taps.resize(static_cast<std::size_t>(2 * k.radius + 1));
    for (int j = -k.radius; j <= k.radius; ++j) k.taps[static_cast<std::size_t>(j + k.radius)] = std::exp(-0.5 * j * j / (s * s));
    k.norm.resize(static_cast<std::size_t>(axis.count));
    for (int i = 0; i < axis.count; ++i) {
      double sum = 0.0;
      for (int j = -k.radius; j <= k.radius; ++j)
        if (i + j >= 0 && i + j < axis.count) sum += k.taps[static_cast<std::size_t>(j + k.radius)];
      k.norm[static_cast<std::size_t>(i)] = 1.0 / sum;
    }
  }
}

void GaussianSmoother::apply(const std::vector<double>& in, std::vector<double>* out) {
  *out = in;
  if (!enabled_) return;
  scratch_.resize(in.size());
  for (std::size_t d = 0; d < space_.dims(); ++d) {
    const AxisKernel& k = kernels_[d];
    if (k.radius == 0) continue;
    const std::vector<double>& src = *out;
    const int count = space_.axis(d).count;
    const std::size_t stride = space_.stride(d);
    for (std::size_t flat = 0; flat < src.size(); ++flat) {
      const int i = space_.index(flat, d);
      const int lo = std::max(-k.radius, -i), hi = std::min(k.radius, count - 1 - i);
      double acc = 0.0;
      const double* row = src.data() + flat;
      for (int j = lo; j <= hi; ++j)
        acc += k.taps[static_cast<std::size_t>(j + k.radius)] * row[static_cast<std::ptrdiff_t>(j) * static_cast<std::ptrdiff_t>(stride)];
      scratch_[flat] = acc * k.norm[static_cast<std::size_t>(i)];
    }
    out->swap(scratch_);
  }
}

}  // namespace damn_arbiter
