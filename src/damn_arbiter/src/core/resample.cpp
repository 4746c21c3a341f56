#include "damn_arbiter/resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace damn_arbiter {

namespace {
// Where one target option falls on one source axis.
struct Tap {
  bool inside = false;
  int lo = 0;       // lower source index
  double frac = 0;  // weight of lo+1
};

std::vector<Tap> taps(const Axis& from, const Axis& to) {
  std::vector<Tap> t(static_cast<std::size_t>(to.count));
  // A tolerance of a millionth of a source step keeps grid points that coincide in exact
  // arithmetic (e.g. the shared edge of two grids) inside.
  const double eps = 1e-6;
  for (int i = 0; i < to.count; ++i) {
    const double x = (to.value(i) - from.min) / from.step();
    if (x < -eps || x > from.count - 1 + eps) continue;
    const double xc = std::min(std::max(x, 0.0), static_cast<double>(from.count - 1));
    int lo = static_cast<int>(std::floor(xc));
    if (lo >= from.count - 1) lo = from.count - 2;
    t[static_cast<std::size_t>(i)] = Tap{true, lo, xc - lo};
  }
  return t;
}
}  // namespace

void resample(const CommandSpace& from, const std::vector<float>& votes, const CommandSpace& to,
              std::vector<float>* out) {
  if (from.dims() != to.dims()) throw std::invalid_argument("resample: spaces differ in dimension");
  if (votes.size() != from.size()) throw std::invalid_argument("resample: vote count does not match grid");
  const std::size_t dims = to.dims();
  bool same = true;
  for (std::size_t d = 0; d < dims; ++d)
    same = same && from.axis(d).count == to.axis(d).count && from.axis(d).min == to.axis(d).min &&
           from.axis(d).max == to.axis(d).max;
  if (same) {  // a behavior on the arbiter's own grid (the usual case): nothing to interpolate
    out->assign(votes.begin(), votes.end());
    return;
  }
  std::vector<std::vector<Tap>> axis_taps(dims);
  for (std::size_t d = 0; d < dims; ++d) axis_taps[d] = taps(from.axis(d), to.axis(d));

  out->assign(to.size(), 0.0f);
  const std::size_t corners = std::size_t{1} << dims;
  for (std::size_t flat = 0; flat < to.size(); ++flat) {
    bool inside = true;
    for (std::size_t d = 0; d < dims && inside; ++d)
      inside = axis_taps[d][static_cast<std::size_t>(to.index(flat, d))].inside;
    if (!inside) continue;
    double sum = 0.0;
    for (std::size_t c = 0; c < corners; ++c) {
      double w = 1.0;
      std::size_t src = 0;
      for (std::size_t d = 0; d < dims; ++d) {
        const Tap& tap = axis_taps[d][static_cast<std::size_t>(to.index(flat, d))];
        const bool upper = (c >> d) & 1u;
        w *= upper ? tap.frac : 1.0 - tap.frac;
        src += from.stride(d) * static_cast<std::size_t>(tap.lo + (upper ? 1 : 0));
      }
      if (w != 0.0) sum += w * votes[src];
    }
    (*out)[flat] = static_cast<float>(sum);
  }
}

void broadcast(const CommandSpace& space, std::size_t axis, const std::vector<float>& line, std::vector<float>* out) {
  if (axis >= space.dims() || line.size() != static_cast<std::size_t>(space.axis(axis).count))
    throw std::invalid_argument("broadcast: the line does not match the axis");
  out->resize(space.size());
  // Row-major: option i of the axis repeats in runs of stride(axis), every stride * count options.
  const std::size_t stride = space.stride(axis), period = stride * line.size();
  for (std::size_t base = 0; base < out->size(); base += period)
    for (std::size_t i = 0; i < line.size(); ++i)
      std::fill_n(out->begin() + static_cast<std::ptrdiff_t>(base + i * stride), stride, line[i]);
}

}  // namespace damn_arbiter
