#pragma once
// Separating obstacles from the ground in a point cloud (base_link, z up). Three models:
//   band:   the ground is z = 0 (flat world, REP 105 base_link on the ground);
//   plane:  the ground is the given plane (e.g. fitted by RANSAC);
//   local:  the ground under a point is the lowest point within one `cell` of it, raised
//           by `max_slope` times the horizontal distance to that point (rolling terrain:
//           a hill rises at most max_slope, an obstacle's face much faster).
// A point is an obstacle if it is between min_height and max_height above its ground.
#include <string>
#include <vector>

namespace damn_behaviors {

struct Point3 {
  float x, y, z;
};

struct GroundFilterParams {
  std::string model = "local";  // band | plane | local
  double min_height = 0.3;      // m above the ground that counts as an obstacle
  double max_height = 2.5;      // m above the ground; higher points (overhangs) are ignored
  double cell = 1.0;            // m, neighbourhood of the local model
  double max_slope = 0.5;       // rise per metre that is still ground (local model; 0.5 = 27 degrees)

  std::string check() const;
};

// plane: a x + b y + c z + d = 0 with an upward unit normal (used by model "plane").
void obstaclePoints(const GroundFilterParams& p, const std::vector<Point3>& points, const double plane[4],
                    std::vector<Point3>* obstacles);

}  // namespace damn_behaviors
