#pragma once
// Constant-curvature arcs from the vehicle's origin (base_link: x forward, y left, REP 103).
#include <cmath>

namespace damn_behaviors {

struct Pose2D {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

// Pose after driving arc length s (m) with curvature k (1/m, positive = left) from the origin.
inline Pose2D arcPose(double k, double s) {
  if (std::abs(k) < 1e-9) return {s, 0.0, 0.0};
  const double a = k * s;
  return {std::sin(a) / k, (1.0 - std::cos(a)) / k, a};
}

// The transform that takes points from a frame at `p` into the frame of p's parent.
inline void toParent(const Pose2D& p, double x, double y, double* px, double* py) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  *px = p.x + c * x - s * y;
  *py = p.y + s * x + c * y;
}

// Inverse: a point in the parent frame expressed in the frame at `p`.
inline void toLocal(const Pose2D& p, double px, double py, double* x, double* y) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw), dx = px - p.x, dy = py - p.y;
  *x = c * dx + s * dy;
  *y = -s * dx + c * dy;
}

}  // namespace damn_behaviors
