#include "damn_rviz/histogram_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "damn_rviz/grid_fan_geometry.h"

namespace damn_rviz {

namespace {

constexpr int kArcSegments = 16;
constexpr float kInactiveAlpha = 0.35f;

template <typename T>
bool allFinite(const std::vector<T>& v) {
  return std::all_of(v.begin(), v.end(), [](T x) { return std::isfinite(x); });
}

double optionValue(const damn_msgs::ArbiterState& s, std::size_t i) {
  const std::size_t n = s.combined.size();
  return s.min + (static_cast<double>(s.max) - s.min) * static_cast<double>(i) / static_cast<double>(n - 1);
}

Vec3 sub(const Vec3& a, const Vec3& b) { return Vec3{a.x - b.x, a.y - b.y, a.z - b.z}; }
double norm(const Vec3& a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

void addQuad(const Vec3& p, const Vec3& across, double half_width, double z0, double z1, const Color& c,
             HistogramScene* out) {
  const Vec3 a{p.x - across.x * half_width, p.y - across.y * half_width, z0};
  const Vec3 b{p.x + across.x * half_width, p.y + across.y * half_width, z0};
  const Vec3 cc{b.x, b.y, z1};
  const Vec3 d{a.x, a.y, z1};
  for (const Vec3& v : {a, b, cc, a, cc, d}) {
    out->bars.push_back(v);
    out->bar_colors.push_back(c);
  }
}

}  // namespace

std::string validateState(const damn_msgs::ArbiterState& s) {
  if (isGridState(s)) return validateGridState(s);
  const std::size_t n = s.combined.size();
  if (n == 0) return "no votes (combined is empty)";
  if (n < 2) return "only one option (combined has 1 value)";
  if (s.smoothed.size() != n)
    return "smoothed has " + std::to_string(s.smoothed.size()) + " values, combined " + std::to_string(n);
  if (!std::isfinite(s.min) || !std::isfinite(s.max)) return "min or max is NaN or Inf";
  if (!(s.min < s.max)) return "min must be < max";
  if (!allFinite(s.combined)) return "combined contains NaN or Inf";
  if (!allFinite(s.smoothed)) return "smoothed contains NaN or Inf";
  if (!s.vetoed.empty() && s.vetoed.size() != n)
    return "vetoed has " + std::to_string(s.vetoed.size()) + " values, combined " + std::to_string(n);
  if (s.valid) {
    if (!std::isfinite(s.command)) return "command is NaN or Inf";
    if (s.peak_index < 0 || static_cast<std::size_t>(s.peak_index) >= n) return "peak_index out of range";
  }
  for (const damn_msgs::BehaviorState& b : s.behaviors) {
    if (b.votes.size() != n)
      return "behavior '" + b.name + "' has " + std::to_string(b.votes.size()) + " votes, combined " +
             std::to_string(n);
    if (!allFinite(b.votes)) return "votes of behavior '" + b.name + "' contain NaN or Inf";
    if (!std::isfinite(b.weight)) return "weight of behavior '" + b.name + "' is NaN or Inf";
  }
  return "";
}

Layout effectiveLayout(Layout layout, const std::string& space) {
  if (layout != Layout::kAuto) return layout;
  return space == "turn" ? Layout::kArcs : Layout::kAxis;
}

std::string unitOf(const std::string& space) {
  if (space == "turn") return "1/m";
  if (space == "speed") return "m/s";
  return "";
}

Vec3 candidatePoint(const VoteHistogramSettings& st, Layout layout, double min, double max, double v, double s) {
  if (layout == Layout::kAxis) {
    // Lateral position: min on the right (-y), max on the left (+y), like curvature (REP 103).
    const double y = -st.axis_width / 2.0 + st.axis_width * (v - min) / (max - min);
    return Vec3{s, y, 0.0};
  }
  const double ks = v * s;
  if (std::fabs(ks) < 1e-9) return Vec3{s, v * s * s / 2.0, 0.0};
  return Vec3{std::sin(ks) / v, (1.0 - std::cos(ks)) / v, 0.0};
}

void buildScene(const damn_msgs::ArbiterState& s, const VoteHistogramSettings& st, HistogramScene* out) {
  if (isGridState(s)) return buildGridScene(s, st, out);
  *out = HistogramScene();
  const std::size_t n = s.combined.size();
  const Layout layout = effectiveLayout(st.layout, s.space);
  out->layout = layout;
  const double base = layout == Layout::kArcs ? st.arc_length : st.axis_distance;
  auto point = [&](double v, double dist) { return candidatePoint(st, layout, s.min, s.max, v, dist); };

  // The fan: each candidate from the origin to the first ring, coloured by its smoothed vote.
  if (st.show_fan) {
    const int segments = layout == Layout::kArcs ? kArcSegments : 1;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = optionValue(s, i);
      const bool vetoed = !s.vetoed.empty() && s.vetoed[i];
      const Color c = vetoed ? Color{0.08f, 0.08f, 0.08f, st.alpha} : voteColor(st.palette, s.smoothed[i], st.alpha);
      // Arcs: from the origin. Axis: a strip one ring deep in front of the first row of bars.
      const double start = layout == Layout::kArcs ? 0.0 : std::max(0.0, base - st.ring_spacing);
      for (int k = 0; k < segments; ++k) {
        const double s0 = start + (base - start) * k / segments, s1 = start + (base - start) * (k + 1) / segments;
        out->fan.push_back(point(v, s0));
        out->fan.push_back(point(v, s1));
        out->fan_colors.push_back(c);
        out->fan_colors.push_back(c);
      }
    }
  }

  // Series: the shown behaviors (weight-scaled to their share of the combined vote, or raw),
  // then the combined and the smoothed votes.
  double active_weight = 0.0, all_weight = 0.0;
  for (const damn_msgs::BehaviorState& b : s.behaviors) {
    all_weight += b.weight;
    if (b.active) active_weight += b.weight;
  }
  const double norm_weight = active_weight > 0 ? active_weight : (all_weight > 0 ? all_weight : 1.0);
  int ring = 0;
  bool any_behavior = false;
  for (std::size_t bi = 0; bi < s.behaviors.size(); ++bi) {
    const damn_msgs::BehaviorState& b = s.behaviors[bi];
    if (!st.behaviorShown(b.name)) continue;
    Series ser;
    ser.name = b.name;
    ser.ring = st.bar_mode == BarMode::kStacked ? 0 : ring++;
    ser.color = seriesColor(bi, st.alpha * (b.active ? 1.f : kInactiveAlpha));
    const double scale = st.weight_scaled ? b.weight / norm_weight : 1.0;
    for (float v : b.votes) ser.heights.push_back(v * scale);
    out->series.push_back(ser);
    any_behavior = true;
  }
  if (any_behavior && st.bar_mode == BarMode::kStacked) ring = 1;
  if (st.show_combined) {
    Series ser{"combined", ring++, Color{st.combined_color.r, st.combined_color.g, st.combined_color.b, st.alpha}, {}};
    ser.heights.assign(s.combined.begin(), s.combined.end());
    out->series.push_back(ser);
  }
  if (st.show_smoothed) {
    Series ser{"smoothed", ring++, Color{st.smoothed_color.r, st.smoothed_color.g, st.smoothed_color.b, st.alpha}, {}};
    ser.heights.assign(s.smoothed.begin(), s.smoothed.end());
    out->series.push_back(ser);
  }
  const int rings = std::max(ring, 1);

  // Bars: a vertical quad per option, across the candidates at the ring's distance.
  std::vector<double> pos_top, neg_bottom;
  for (const Series& ser : out->series) {
    const double dist = base + ser.ring * st.ring_spacing;
    const bool stacked = st.bar_mode == BarMode::kStacked && ser.ring == 0 && any_behavior && ser.name != "combined" &&
                         ser.name != "smoothed";
    if (stacked && pos_top.empty()) {
      pos_top.assign(n, 0.0);
      neg_bottom.assign(n, 0.0);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p = point(optionValue(s, i), dist);
      const Vec3 prev = point(optionValue(s, i == 0 ? 0 : i - 1), dist);
      const Vec3 next = point(optionValue(s, i + 1 == n ? n - 1 : i + 1), dist);
      Vec3 across = sub(next, prev);
      const double len = norm(across);
      if (len <= 0) continue;
      across = Vec3{across.x / len, across.y / len, 0.0};
      const double spacing = len / ((i == 0 || i + 1 == n) ? 1.0 : 2.0);
      const double half = st.bar_width * spacing / 2.0;
      const double h = ser.heights[i] * st.height_scale;
      double z0 = 0.0, z1 = h;
      if (stacked) {
        if (h >= 0) {
          z0 = pos_top[i];
          z1 = pos_top[i] + h;
          pos_top[i] = z1;
        } else {
          z1 = neg_bottom[i];
          z0 = neg_bottom[i] + h;
          neg_bottom[i] = z0;
        }
      } else if (h < 0) {
        std::swap(z0, z1);
      }
      if (z1 - z0 <= 0) continue;
      addQuad(p, across, half, z0, z1, ser.color, out);
    }
  }

  // The chosen command: its candidate from the origin to beyond the last ring, and a label.
  const double end = base + (rings - 1) * st.ring_spacing + st.ring_spacing * 0.5;
  const std::string unit = unitOf(s.space);
  char buf[160];
  if (s.valid) {
    if (st.show_command) {
      const int segments = layout == Layout::kArcs ? 2 * kArcSegments : 1;
      const double start = layout == Layout::kArcs ? 0.0 : std::max(0.0, base - st.ring_spacing);
      for (int k = 0; k <= segments; ++k)
        out->command_line.push_back(point(s.command, start + (end - start) * k / segments));
    }
    std::snprintf(buf, sizeof(buf), "%s %.4f%s%s (peak option %.4f)", s.space.c_str(), s.command,
                  unit.empty() ? "" : " ", unit.c_str(), optionValue(s, static_cast<std::size_t>(s.peak_index)));
  } else {
    std::snprintf(buf, sizeof(buf), "%s: no valid command (%s)", s.space.c_str(), s.reason.c_str());
  }
  if (st.show_text) {
    out->label = buf;
    out->has_label = true;
    Vec3 at = point(s.valid ? s.command : (static_cast<double>(s.min) + s.max) / 2.0, end);
    at.z = st.height_scale * 1.1 + st.text_size;
    out->label_position = at;
  }
}

}  // namespace damn_rviz
