#include "damn_arbiter/gaussian_smoother.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "damn_arbiter/vector_clones.h"

namespace damn_arbiter {

namespace {
// One axis' pass: dst[e] = norm[i] * sum over j = lo .. hi of taps[j] src[e + j stride], where i
// is e's option on the axis and lo .. hi the taps that fall inside. Each option's sum runs over j
// in ascending order however it is vectorised, so every path gives the same bits.
DAMN_VECTOR_CLONES
void smoothAxis(const double* src, double* dst, int count, std::ptrdiff_t stride, std::size_t lines, const double* taps,
                int radius, const double* norm) {
  for (std::size_t outer = 0; outer < lines; ++outer) {
    const std::ptrdiff_t block = static_cast<std::ptrdiff_t>(outer) * count * stride;
    if (stride == 1) {  // the last axis: the options where every tap is inside, all at once
      const double* line = src + block;
      double* out = dst + block;
      const int first = std::min(radius, count), last = std::max(first, count - radius);  // [first, last)
      std::fill(out + first, out + last, 0.0);
      for (int j = -radius; j <= radius; ++j) {
        const double t = taps[j];
        for (int i = first; i < last; ++i) out[i] += t * line[i + j];
      }
      for (int i = 0; i < count; ++i) {
        if (i >= first && i < last) {
          out[i] *= norm[i];
          continue;
        }
        const int lo = std::max(-radius, -i), hi = std::min(radius, count - 1 - i);
        double acc = 0.0;
        for (int j = lo; j <= hi; ++j) acc += taps[j] * line[i + j];
        out[i] = acc * norm[i];
      }
      continue;
    }
    // An outer axis: whole rows of `stride` contiguous options at once.
    for (int i = 0; i < count; ++i) {
      const int lo = std::max(-radius, -i), hi = std::min(radius, count - 1 - i);
      double* row_out = dst + block + i * stride;
      const double* centre = src + block + i * stride;
      std::fill(row_out, row_out + stride, 0.0);
      for (int j = lo; j <= hi; ++j) {
        const double t = taps[j];
        const double* row = centre + j * stride;
        for (std::ptrdiff_t inner = 0; inner < stride; ++inner) row_out[inner] += t * row[inner];
      }
      for (std::ptrdiff_t inner = 0; inner < stride; ++inner) row_out[inner] *= norm[i];
    }
  }
}
}  // namespace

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
    // Capped in double: a sigma of 1e10 steps does not fit an int (UB, then a negative radius).
    k.radius = static_cast<int>(std::min(std::ceil(3.0 * s), static_cast<double>(axis.count - 1)));
    k.taps.resize(static_cast<std::size_t>(2 * k.radius + 1));
    for (int j = -k.radius; j <= k.radius; ++j)
      k.taps[static_cast<std::size_t>(j + k.radius)] = std::exp(-0.5 * j * j / (s * s));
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
  if (!enabled_) {
    *out = in;
    return;
  }
  // The first pass reads `in` itself; each pass writes scratch_, which then becomes *out.
  const double* src = in.data();
  out->resize(in.size());
  scratch_.resize(in.size());
  bool passed = false;
  for (std::size_t d = 0; d < space_.dims(); ++d) {
    const AxisKernel& k = kernels_[d];
    if (k.radius == 0) continue;
    const int count = space_.axis(d).count;
    const std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(space_.stride(d));
    const std::size_t lines = in.size() / (static_cast<std::size_t>(count) * static_cast<std::size_t>(stride));
    smoothAxis(src, scratch_.data(), count, stride, lines, k.taps.data() + k.radius, k.radius, k.norm.data());
    out->swap(scratch_);
    src = out->data();
    passed = true;
  }
  if (!passed) *out = in;
}

}  // namespace damn_arbiter
