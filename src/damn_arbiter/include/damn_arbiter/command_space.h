#pragma once
// A discrete command space: one or more evenly spaced axes (turn curvature, speed, or a
// pan x tilt grid). Option values are stored flat, row-major, the last axis fastest.
#include <cstddef>
#include <string>
#include <vector>

namespace damn_arbiter {

struct Axis {
  double min = 0.0;  // value of option 0, in command units
  double max = 1.0;  // value of option count-1; must be > min
  int count = 2;     // number of options, >= 2

  double step() const { return (max - min) / (count - 1); }
  double value(int i) const { return min + i * step(); }
  // Index of the option nearest to v, clamped into [0, count-1].
  int nearest(double v) const;
  // "" if usable, else what is wrong.
  std::string check() const;
};

class CommandSpace {
 public:
  CommandSpace() = default;
  // Throws std::invalid_argument if there is no axis or an axis is unusable.
  explicit CommandSpace(std::vector<Axis> axes);
  static CommandSpace line(double min, double max, int count) { return CommandSpace({Axis{min, max, count}}); }

  std::size_t dims() const { return axes_.size(); }
  const Axis& axis(std::size_t d) const { return axes_[d]; }
  std::size_t size() const { return size_; }
  // Distance in the flat array between neighbours along axis d.
  std::size_t stride(std::size_t d) const { return strides_[d]; }
  // Index of option `flat` along axis d.
  int index(std::size_t flat, std::size_t d) const { return static_cast<int>((flat / strides_[d]) % axes_[d].count); }
  double value(std::size_t flat, std::size_t d) const { return axes_[d].value(index(flat, d)); }
  // Flat index of the option nearest to a point (one value per axis).
  std::size_t nearest(const std::vector<double>& point) const;

 private:
  std::vector<Axis> axes_;
  std::vector<std::size_t> strides_;
  std::size_t size_ = 0;
};

}  // namespace damn_arbiter
