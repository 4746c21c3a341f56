#include "damn_rviz/grid_fan_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace damn_rviz {

namespace {

constexpr double kCellZ = 0.01;     // m above the ground plane: no z-fighting with rviz's grid
constexpr double kCommandZ = 0.03;  // the chosen arc above the cells
constexpr double kMarkerZ = 0.05;   // the marker above the chosen arc

template <typename T>
bool allFinite(const std::vector<T>& v) {
  return std::all_of(v.begin(), v.end(), [](T x) { return std::isfinite(x); });
}

std::string sizeError(const char* what, std::size_t got, std::size_t want) {
  return std::string(what) + " has " + std::to_string(got) + " values, the grid " + std::to_string(want);
}

void addTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Color& color, HistogramScene* out) {
  for (const Vec3& v : {a, b, c}) {
    out->bars.push_back(v);
    out->bar_colors.push_back(color);
  }
}

}  // namespace

std::string validateGridState(const damn_msgs::ArbiterState& s) {
  if (s.axes.size() != 2)
    return "coupled state with " + std::to_string(s.axes.size()) + " axes: only 2 (turn x speed) can be drawn";
  for (const damn_msgs::VoteAxis& a : s.axes) {
    if (!std::isfinite(a.min) || !std::isfinite(a.max)) return "axis '" + a.name + "': min or max is NaN or Inf";
    if (!(a.min < a.max)) return "axis '" + a.name + "': min must be < max";
    if (a.count < 2) return "axis '" + a.name + "': count must be >= 2";
  }
  const std::size_t n = static_cast<std::size_t>(s.axes[0].count) * s.axes[1].count;
  if (s.combined.size() != n) return sizeError("combined", s.combined.size(), n);
  if (s.smoothed.size() != n) return sizeError("smoothed", s.smoothed.size(), n);
  if (!s.vetoed.empty() && s.vetoed.size() != n) return sizeError("vetoed", s.vetoed.size(), n);
  if (!allFinite(s.combined)) return "combined contains NaN or Inf";
  if (!allFinite(s.smoothed)) return "smoothed contains NaN or Inf";
  if (s.valid) {
    if (s.commands.size() != 2) return "commands has " + std::to_string(s.commands.size()) + " values, axes 2";
    if (!allFinite(s.commands)) return "commands contain NaN or Inf";
    if (s.peak_index < 0 || static_cast<std::size_t>(s.peak_index) >= n) return "peak_index out of range";
  }
  for (const damn_msgs::BehaviorState& b : s.behaviors) {
    if (b.votes.size() != n)
      return "behavior '" + b.name + "' has " + std::to_string(b.votes.size()) + " votes, the grid " +
             std::to_string(n);
    if (!allFinite(b.votes)) return "votes of behavior '" + b.name + "' contain NaN or Inf";
    if (!std::isfinite(b.weight)) return "weight of behavior '" + b.name + "' is NaN or Inf";
  }
  return "";
}

std::string gridLayoutError(const damn_msgs::ArbiterState& s, Layout layout) {
  if (layout == Layout::kArcs) return "";
  if (layout == Layout::kAuto && s.axes[0].name == "turn") return "";
  if (layout == Layout::kAxis) return "Layout Axis cannot show a 2-D state (set Layout to Arcs or Auto)";
  return "2-D state whose first axis is '" + s.axes[0].name + "', not 'turn' (set Layout to Arcs)";
}

double axisValue(const damn_msgs::VoteAxis& a, double i) {
  return a.min + (static_cast<double>(a.max) - a.min) * i / static_cast<double>(a.count - 1);
}

double axisIndex(const damn_msgs::VoteAxis& a, double v) {
  return (v - a.min) / (static_cast<double>(a.max) - a.min) * static_cast<double>(a.count - 1);
}

double speedDistance(const VoteHistogramSettings& st, const damn_msgs::VoteAxis& speed, double j) {
  return st.arc_length * (j + 0.5) / static_cast<double>(speed.count);
}

Color gridCellColor(const damn_msgs::ArbiterState& s, const VoteHistogramSettings& st, std::size_t i, std::size_t j) {
  const std::size_t k = i * s.axes[1].count + j;
  if (!s.vetoed.empty() && s.vetoed[k]) return Color{kVetoedColor.r, kVetoedColor.g, kVetoedColor.b, st.alpha};
  return voteColor(st.palette, s.smoothed[k], st.alpha);
}

void buildGridScene(const damn_msgs::ArbiterState& s, const VoteHistogramSettings& st, HistogramScene* out) {
  *out = HistogramScene();
  out->layout = Layout::kArcs;
  const damn_msgs::VoteAxis& turn = s.axes[0];
  const damn_msgs::VoteAxis& speed = s.axes[1];
  const double half_dk = (static_cast<double>(turn.max) - turn.min) / (turn.count - 1) / 2.0;
  const double ds = st.arc_length / speed.count;
  auto point = [&](double k, double dist, double z) {
    Vec3 p = candidatePoint(st, Layout::kArcs, turn.min, turn.max, k, dist);
    p.z = z;
    return p;
  };

  // The heat map: cell (i, j) spans the curvatures halfway to the neighbouring options and
  // the j-th of count1 equal pieces of the arc length.
  if (st.show_fan) {
    out->bars.reserve(static_cast<std::size_t>(turn.count) * speed.count * 6 + 6);
    out->bar_colors.reserve(out->bars.capacity());
    for (std::size_t i = 0; i < turn.count; ++i) {
      const double k = axisValue(turn, static_cast<double>(i));
      for (std::size_t j = 0; j < speed.count; ++j) {
        const double s0 = ds * j, s1 = ds * (j + 1);
        const Vec3 a = point(k - half_dk, s0, kCellZ), b = point(k + half_dk, s0, kCellZ);
        const Vec3 c = point(k + half_dk, s1, kCellZ), d = point(k - half_dk, s1, kCellZ);
        const Color color = gridCellColor(s, st, i, j);
        addTriangle(a, b, c, color, out);
        addTriangle(a, c, d, color, out);
      }
    }
  }

  const std::string turn_unit = unitOf(turn.name), speed_unit = unitOf(speed.name);
  char buf[200];
  if (s.valid) {
    const double k = s.commands[0], v = s.commands[1];
    // The chosen arc, whole, and a marker (a diamond across it) at the chosen speed's cell.
    if (st.show_command) {
      const int segments = 32;
      for (int q = 0; q <= segments; ++q)
        out->command_line.push_back(point(k, st.arc_length * q / segments, kCommandZ));
      const double at = std::min(st.arc_length, std::max(0.0, speedDistance(st, speed, axisIndex(speed, v))));
      const double r = std::max(3.0 * st.command_width, 0.6 * ds);
      const Vec3 c = point(k, at, kMarkerZ);
      const Vec3 f = point(k, at + r, kMarkerZ), bk = point(k, std::max(0.0, at - r), kMarkerZ);
      // Across the arc: perpendicular to its chord through the marker.
      double ax = -(f.y - bk.y), ay = f.x - bk.x;
      const double len = std::sqrt(ax * ax + ay * ay);
      if (len > 0) {
        ax = ax / len * r;
        ay = ay / len * r;
        const Vec3 l{c.x + ax, c.y + ay, kMarkerZ}, rr{c.x - ax, c.y - ay, kMarkerZ};
        const Color mc{st.command_color.r, st.command_color.g, st.command_color.b, 1.f};
        addTriangle(bk, rr, f, mc, out);
        addTriangle(bk, f, l, mc, out);
      }
    }
    const std::size_t pi = static_cast<std::size_t>(s.peak_index) / speed.count;
    const std::size_t pj = static_cast<std::size_t>(s.peak_index) % speed.count;
    std::snprintf(buf, sizeof(buf), "k=%.4f%s%s, v=%.2f%s%s (peak %.4f, %.2f)", k, turn_unit.empty() ? "" : " ",
                  turn_unit.c_str(), v, speed_unit.empty() ? "" : " ", speed_unit.c_str(),
                  axisValue(turn, static_cast<double>(pi)), axisValue(speed, static_cast<double>(pj)));
  } else {
    std::snprintf(buf, sizeof(buf), "%s: no valid command (%s)", s.space.c_str(), s.reason.c_str());
  }
  if (st.show_text) {
    out->label = buf;
    out->has_label = true;
    const double k = s.valid ? s.commands[0] : (static_cast<double>(turn.min) + turn.max) / 2.0;
    Vec3 at = point(k, st.arc_length + st.ring_spacing * 0.5, 0.0);
    at.z = st.text_size;
    out->label_position = at;
  }
}

}  // namespace damn_rviz
