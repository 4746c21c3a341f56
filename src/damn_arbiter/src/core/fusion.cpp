#include "damn_arbiter/fusion.h"

#include <algorithm>

#include "damn_arbiter/peak.h"
#include "damn_arbiter/vector_clones.h"

namespace damn_arbiter {

namespace {
DAMN_VECTOR_CLONES
void addWeighted(double* sum, const float* votes, double weight, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) sum[i] += weight * votes[i];
}

DAMN_VECTOR_CLONES
void scale(double* values, double factor, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) values[i] *= factor;
}
}  // namespace

Fusion::Fusion(const CommandSpace& space, const std::vector<double>& sigma) : space_(space), smoother_(space, sigma) {}

void Fusion::weightedSum(const std::vector<Contribution>& inputs, std::vector<double>* sum) const {
  std::fill(sum->begin(), sum->end(), 0.0);
  double total = 0.0;
  for (const Contribution& c : inputs) {
    if (c.weight <= 0.0) continue;
    addWeighted(sum->data(), c.votes->data(), c.weight, sum->size());
    total += c.weight;
  }
  if (total > 0.0) scale(sum->data(), 1.0 / total, sum->size());
}

long Fusion::priorityOption(const std::vector<Contribution>& inputs, const std::vector<std::uint8_t>& vetoed,
                            const std::vector<double>& previous) {
  // Behaviors by weight, heaviest first (stable: equal weights keep their order).
  order_.clear();
  for (const Contribution& c : inputs)
    if (c.weight > 0.0) order_.push_back(&c);
  std::stable_sort(order_.begin(), order_.end(),
                   [](const Contribution* a, const Contribution* b) { return a->weight > b->weight; });
  // Each behavior in turn keeps only its best options among those the heavier ones left:
  // the heaviest decides, the next ones only break its ties (a subsumption stack, where a
  // layer that does not care lets the layers below act).
  allowed_ = vetoed;  // 1 = not allowed
  for (const Contribution* c : order_) {
    double best = -1e300;
    for (std::size_t i = 0; i < allowed_.size(); ++i)
      if (!allowed_[i]) best = std::max(best, static_cast<double>((*c->votes)[i]));
    std::size_t left = 0;
    for (std::size_t i = 0; i < allowed_.size(); ++i) {
      if (!allowed_[i] && (*c->votes)[i] < best - kTieTolerance) allowed_[i] = 1;
      left += !allowed_[i];
    }
    if (left <= 1) break;
  }
  scratch_.assign(space_.size(), 0.0);
  return bestOption(space_, scratch_, allowed_, previous);  // what is left, nearest the last command
}

void Fusion::fuse(const std::vector<Contribution>& inputs, ArbitrationMode mode, const std::vector<double>& previous,
                  FusionResult* out) {
  const std::size_t n = space_.size();
  out->combined.resize(n);
  out->vetoed.assign(n, 0);
  out->valid = false;
  out->reason.clear();
  out->peak_index = -1;

  double total_weight = 0.0;
  for (const Contribution& c : inputs) {
    total_weight += std::max(0.0, c.weight);
    if (!c.veto) continue;
    const float* v = c.votes->data();
    for (std::size_t i = 0; i < n; ++i)
      if (v[i] <= kVetoThreshold) out->vetoed[i] = 1;
  }

  if (mode == ArbitrationMode::kPriority) {
    // What is shown as `combined`: the highest-weight behavior's votes (first of equals).
    const Contribution* top = nullptr;
    for (const Contribution& c : inputs)
      if (c.weight > 0.0 && (!top || c.weight > top->weight)) top = &c;
    if (top)
      std::copy(top->votes->begin(), top->votes->end(), out->combined.begin());
    else
      std::fill(out->combined.begin(), out->combined.end(), 0.0);
  } else {
    weightedSum(inputs, &out->combined);
  }
  smoother_.apply(out->combined, &out->smoothed);

  if (inputs.empty() || total_weight <= 0.0) {
    out->reason = inputs.empty() ? "no fresh votes" : "every fresh behavior has weight 0";
    out->command.assign(space_.dims(), 0.0);
    return;
  }
  if (std::all_of(out->vetoed.begin(), out->vetoed.end(), [](std::uint8_t v) { return v != 0; })) {
    out->reason = "every option is vetoed";
    out->command.assign(space_.dims(), 0.0);
    return;
  }

  if (mode == ArbitrationMode::kAverage) {
    // Each behavior's own best (non-vetoed) option, then the weighted mean of those commands.
    std::vector<double> mean(space_.dims(), 0.0);
    for (const Contribution& c : inputs) {
      if (c.weight <= 0.0) continue;
      scratch_.assign(c.votes->begin(), c.votes->end());
      const long best = bestOption(space_, scratch_, out->vetoed, previous);
      for (std::size_t d = 0; d < space_.dims(); ++d)
        mean[d] += c.weight * space_.value(static_cast<std::size_t>(best), d);
    }
    for (double& m : mean) m /= total_weight;
    out->command = mean;
    out->peak_index = static_cast<long>(space_.nearest(mean));
    out->valid = true;
    return;
  }

  if (mode == ArbitrationMode::kPriority) {
    out->peak_index = priorityOption(inputs, out->vetoed, previous);
    out->command = refinePeak(space_, out->smoothed, out->vetoed, out->peak_index);
    out->valid = true;
    return;
  }

  out->peak_index = bestOption(space_, out->smoothed, out->vetoed, previous);
  out->command = refinePeak(space_, out->smoothed, out->vetoed, out->peak_index);
  out->valid = true;
}

}  // namespace damn_arbiter
