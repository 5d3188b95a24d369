#ifndef MRSLAM_NAV_COST_MAP_H_
#define MRSLAM_NAV_COST_MAP_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "common/occupancy_grid.h"

namespace mrslam::nav {

// How a three-valued grid becomes a planning cost map.
struct CostMapOptions {
  double robot_radius_m = 0.177;   // Kobuki
  double safety_margin_m = 0.08;   // cells closer than radius + margin cost `inflated_cost`
  double cost_decay_m = 0.35;      // beyond radius + margin the wall penalty fades over this
  double inflated_cost = 8.0;      // extra cost per cell inside the margin band
  double wall_penalty = 3.0;       // extra cost per cell at the start of the decay band
  double unknown_cost = 2.0;       // extra cost per unknown cell (they may be planned through)
  bool unknown_is_lethal = false;  // true: never plan through unknown cells
  int occupied_threshold = 50;     // cell values >= this are obstacles (as CountCells)
};

// A planning view of a grid: the Euclidean distance from each cell to the nearest obstacle
// cell, and from it a lethal flag and a per-cell traversal cost. Plain data for hot loops.
struct CostMap {
  GridGeometry geometry;
  std::vector<float> obstacle_distance_m;  // centre to centre; large when there is no obstacle
  std::vector<uint8_t> lethal;             // 1: the robot's disc would touch an obstacle
  std::vector<float> cost;                 // >= 1 per cell step; meaningless where lethal
  std::vector<uint8_t> unknown;            // 1: the source cell was unknown

  bool Contains(int cx, int cy) const { return geometry.Contains(cx, cy); }
  bool IsLethal(int cx, int cy) const { return lethal[geometry.Index(cx, cy)] != 0; }
  // Lethal outside the map too, so that callers never step off it.
  bool IsTraversable(int cx, int cy) const { return Contains(cx, cy) && !IsLethal(cx, cy); }
  float Cost(int cx, int cy) const { return cost[geometry.Index(cx, cy)]; }
  float Clearance(int cx, int cy) const { return obstacle_distance_m[geometry.Index(cx, cy)]; }
};

// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher's lower-envelope method, run
// once along rows and once along columns): the squared distance in cells from each cell to
// the nearest cell where `is_source` is non-zero. Cells with no source get a huge value.
std::vector<float> SquaredDistanceTransform(const std::vector<uint8_t>& is_source, int width,
                                            int height);

// Whether FreeOccupiedNear may free the occupied cell (x, y); empty: every one.
using MayFreeCell = std::function<bool(int x, int y)>;

// Frees the occupied cells of *grid within `radius` (m) of `centre` (in the grid's frame) that
// `may_free` allows; unknown cells stay unknown. For cells a robot's disc is known to cover,
// or to have covered, that a map holds as obstacles.
void FreeOccupiedNear(const Eigen::Vector2d& centre, double radius, const MayFreeCell& may_free,
                      OccupancyGrid* grid);
// A copy of `grid` with the occupied cells within `radius` of any of `points` freed.
OccupancyGrid FreeOccupiedNear(const OccupancyGrid& grid,
                               const std::vector<Eigen::Vector2d>& points, double radius);

// Grows `grid` with unknown cells, on its own cell lattice, until it holds `point` with
// `margin_m` to spare; false when it held it already. A target beyond the robot's own map
// (where only a teammate has been) is then planned to through unknown space, as targets
// within the map are, instead of having no path at all. A point so far that the grid would
// pass 10^8 cells is not grown to (false).
bool GrowToContain(const Eigen::Vector2d& point, double margin_m, OccupancyGrid* grid);
// The same from `grid` into *out, which gets `grid` as it is when it does not grow: one copy
// for a caller that would copy the grid before growing it (a navigator taking a new map).
bool GrowToContain(const OccupancyGrid& grid, const Eigen::Vector2d& point, double margin_m,
                   OccupancyGrid* out);

// The same options with the robot's disc `relaxation_m` smaller (never below 0): the second
// attempt of a planner when nothing fits the disc.
CostMapOptions WithRelaxedClearance(const CostMapOptions& options, double relaxation_m);

// Builds the cost map of `grid`. `extra_obstacles` (points in the grid's frame, e.g. laser
// returns of things the map does not have yet, like other robots) are treated as occupied.
CostMap BuildCostMap(const OccupancyGrid& grid, const CostMapOptions& options,
                     const std::vector<Eigen::Vector2d>& extra_obstacles = {});
// The same into *map, reusing its storage (a navigator's map, rebuilt with every new grid).
void BuildCostMap(const OccupancyGrid& grid, const CostMapOptions& options,
                  const std::vector<Eigen::Vector2d>& extra_obstacles, CostMap* map);

}  // namespace mrslam::nav

#endif  // MRSLAM_NAV_COST_MAP_H_
