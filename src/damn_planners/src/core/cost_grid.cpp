#include "damn_planners/cost_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace damn_planners {

constexpr std::array<int, 8> CostGrid::kDx;
constexpr std::array<int, 8> CostGrid::kDy;

std::string CostGridParams::check() const {
  if (!(cost_weight >= 0) || !std::isfinite(cost_weight)) return "cost_weight: must be a finite number >= 0";
  if (!(unknown_cost >= 0) || !std::isfinite(unknown_cost)) return "unknown_cost: must be a finite number >= 0";
  return "";
}

namespace {
int checkedWidth(int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("CostGrid: width and height must be > 0");
  if (static_cast<long long>(width) * height >= (1LL << 31))
    throw std::invalid_argument("CostGrid: width * height must be < 2^31");
  return width;
}
}  // namespace

CostGrid::CostGrid(int width, int height, const CostGridParams& params, Cost fill, int tile_bits)
    : w_(checkedWidth(width, height)), h_(height), tiles_(width, height, tile_bits) {
  const std::string err = params.check();
  if (!err.empty()) throw std::invalid_argument("CostGrid: " + err);
  // cellY(): m = ceil(2^(31 + l) / w), l = ceil(log2 w); then (i m) >> (31 + l) = i / w for
  // every i < 2^31, and i m < 2^64.
  int l = 0;
  while ((1LL << l) < width) ++l;
  div_shift_ = 31 + l;
  div_mul_ = static_cast<std::uint64_t>((((__uint128_t)1 << div_shift_) + static_cast<unsigned>(width) - 1) /
                                        static_cast<unsigned>(width));
  cells_.assign(static_cast<std::size_t>(tiles_.tileCells()), kUnknown);
  version_.assign(1, 0);
  if (fill != kUnknown) {
    for (int y = 0; y < height; y += tiles_.tileSize())
      for (int x = 0; x < width; x += tiles_.tileSize()) allocate(x, y);
    std::fill(cells_.data() + tiles_.tileCells(), cells_.data() + cells_.size(),
              fill);  // (cells off the grid too: never read)
  }
  for (int c = 0; c <= kMaxWeighted; ++c)
    mult_[static_cast<std::size_t>(c)] = 1.0 + params.cost_weight * c / kMaxWeighted;
  mult_[kLethal] = kInf;
  mult_[kUnknown] = 1.0 + params.unknown_cost;
  min_mult_ = std::min(1.0, mult_[kUnknown]);
  // Half-costs rounded to multiples of kCostQuantum: every sum of them (a path cost, a key)
  // is then exact in a double, so that ties are ties (see cost_grid.h).
  const auto quantize = [](double v) { return std::isinf(v) ? v : std::round(v / kCostQuantum) * kCostQuantum; };
  for (std::size_t c = 0; c < 256; ++c) {
    half_[c] = quantize(0.5 * mult_[c]);
    diag_half_[c] = quantize(M_SQRT1_2 * mult_[c]);
  }
  // The cheapest straight and diagonal steps (no rounding can make an edge cheaper).
  h_straight_ = 2 * *std::min_element(half_.begin(), half_.end());
  h_diag_ = 2 * *std::min_element(diag_half_.begin(), diag_half_.end());
  for (std::size_t d = 0; d < 8; ++d) off_[d] = kDy[d] * width + kDx[d];
}

void CostGrid::allocate(int x, int y) {
  if (tiles_.slot(x, y) != 0) return;
  tiles_.allocate(x, y);
  cells_.resize(cells_.size() + static_cast<std::size_t>(tiles_.tileCells()), kUnknown);
  version_.push_back(1);  // a new tile counts as written (copyTo)
}

void CostGrid::copyTo(std::vector<Cost>* cells, std::vector<std::uint32_t>* versions) const {
  if (versions->empty()) cells->assign(static_cast<std::size_t>(size()), kUnknown);  // unallocated tiles
  versions->resize(version_.size(), 0);  // new slots: never copied (a written tile's version is > 0)
  const int t = tiles_.tileSize();
  for (int s = 1; s < tiles_.slots(); ++s) {
    const std::size_t su = static_cast<std::size_t>(s);
    if ((*versions)[su] == version_[su]) continue;
    (*versions)[su] = version_[su];
    const int x0 = tiles_.originX(s), y0 = tiles_.originY(s), n = std::min(t, w_ - x0);
    for (int y = y0; y < std::min(y0 + t, h_); ++y) {
      const Cost* src = tile(s) + tiles_.local(x0, y);
      std::copy(src, src + n, cells->begin() + index(x0, y));
    }
  }
}

}  // namespace damn_planners
