#pragma once
// ObstacleGrid: a CostGrid fixed in a world frame (the map frame), built from obstacle
// points. A cell hit by points in `min_hits` different scans becomes an obstacle; every
// cell within `inflation` m of an obstacle is lethal (the vehicle, a point at base_link,
// keeps its half-width plus a margin clear), and within a further `cost_radius` m the
// cost falls linearly from 253 to 0 (paths keep some distance when they can). Cells never
// near an obstacle stay unknown (optimistic). Costs only rise: the world is static.
// Its per-cell data (the CostGrid's costs, hit counts, last scan) is stored in tiles
// allocated where points fall (tile_directory.h), so a large grid costs memory only where
// it has seen something. With centre_on_first_pose the grid has no origin until
// placeAround() (the first vehicle pose) puts its centre there; points before that are
// ignored.
// Plain C++, no ROS types.
#include <cstdint>
#include <string>
#include <vector>

#include "damn_planners/cost_grid.h"
#include "damn_planners/pod_array.h"
#include "damn_planners/tile_directory.h"

namespace damn_planners {

struct ObstacleGridParams {
  double resolution = 0.25;  // m per cell
  double origin_x = -100.0;  // m, world position of the grid's lower-left corner
  double origin_y = -100.0;  // m
  double width = 200.0;      // m along x
  double height = 200.0;     // m along y
  // No fixed origin: the grid (width x height) is centred on the first pose (placeAround).
  bool centre_on_first_pose = false;
  double inflation = 1.3;    // m around an obstacle that is lethal (vehicle half-width + margin)
  double cost_radius = 2.0;  // m beyond the inflation over which the cost falls to 0
  int min_hits = 2;          // scans that must see a cell before it is an obstacle
  CostGridParams costs;

  // "" if usable, else "<field>: <reason>".
  std::string check() const;
};

struct WorldPoint {
  double x, y;
};

class ObstacleGrid {
 public:
  explicit ObstacleGrid(const ObstacleGridParams& params);

  // The obstacle points of one scan (world frame, m); points outside the grid are ignored.
  // Changed cells accumulate until takeChanged().
  void addScan(const std::vector<WorldPoint>& points);
  // Marks cells as obstacles at once (e.g. from an occupancy grid), without min_hits.
  void addObstacles(const std::vector<WorldPoint>& points);
  std::vector<int> takeChanged();

  const CostGrid& grid() const { return grid_; }
  // The origin is set (always, unless centre_on_first_pose and not yet placeAround()).
  bool placed() const { return placed_; }
  // Centres the grid on (x, y) (world frame, m) if it has no origin yet; true if it has one.
  bool placeAround(double x, double y);
  const ObstacleGridParams& params() const { return p_; }
  double resolution() const { return p_.resolution; }
  // World point -> cell index, -1 outside (or not placed).
  int cellAt(double x, double y) const;
  // Centre of a cell in the world frame.
  WorldPoint centre(int cell) const;
  std::size_t obstacleCells() const { return obstacles_; }

 private:
  void markObstacle(int cell);

  ObstacleGridParams p_;
  CostGrid grid_;
  // hits_ and last_scan_ by tile address (tiles_; slot 0: the default, zeros, never written).
  int hitsAddress(int cell) const { return tiles_.address(grid_.cellX(cell), grid_.cellY(cell)); }
  int ensureHits(int cell);

  bool placed_ = true;
  TileDirectory tiles_;
  PodArray<std::uint8_t> hits_;        // scans that saw the cell (saturating), 255 = obstacle
  PodArray<std::uint32_t> last_scan_;  // scan id that last counted the cell
  std::uint32_t scan_ = 0;
  struct Offset {
    int dx, dy;
    Cost cost;
  };
  std::vector<Offset> disc_;  // inflation + cost band around an obstacle cell
  std::vector<int> changed_;
  std::size_t obstacles_ = 0;
};

}  // namespace damn_planners
