#ifndef MRSLAM_NAV_GRID_PLANNER_H_
#define MRSLAM_NAV_GRID_PLANNER_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "nav/cost_map.h"

namespace mrslam::nav {

struct GridPlannerOptions {
  // A start cell inside the lethal band (the robot brushed a wall, or the map moved) may be
  // left through lethal cells up to this far, so that the robot can always get out.
  double start_escape_radius_m = 0.35;
  // Cells under the robot itself are never walls (the robot stands there): another robot's
  // laser may have mapped it as an obstacle. Within this radius of the start even obstacle
  // cells may be left through. Kept below the robot's radius minus half a cell, so that no
  // real wall can be crossed.
  double start_footprint_radius_m = 0.15;
  // A lethal goal (a frontier next to a wall) is moved to the nearest traversable cell
  // within this distance; farther than that, there is no path.
  double goal_snap_radius_m = 0.5;
  // Whether paths may cross unknown cells (at the cost map's unknown_cost). The navigator
  // does (a merged map's target may lie beyond what the robot has seen); decide's wavefront
  // does not, as frontiers are reached through known space.
  bool allow_unknown = true;
};

// A path in the cost map's frame, from the start to the goal, cell centres after the start.
struct GridPath {
  std::vector<Eigen::Vector2d> points;
  double cost = 0.0;  // sum of cell costs times step lengths (cells)
};

double PathLength(const std::vector<Eigen::Vector2d>& points);

// 8-connected A* with the octile heuristic (admissible: every cell costs at least 1). Diagonal
// moves may not cut the corner of a lethal cell. Returns nullopt when the goal cannot be
// reached (or the start or goal lies off the map).
std::optional<GridPath> PlanPath(const CostMap& map, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal,
                                 const GridPlannerOptions& options = {});

// The same costs as PlanPath, as a wavefront from one source over the whole map (Dijkstra),
// so that one call gives the path cost to every target. Values are in metres of weighted path
// (cost * resolution); unreachable cells hold +infinity.
struct DistanceField {
  GridGeometry geometry;
  std::vector<float> cost_m;
  float At(int cx, int cy) const;  // +inf off the map
  float At(const Eigen::Vector2d& point) const;
};
// With `targets`, the wavefront stops once all of them are settled (cells farther than the
// farthest target keep +infinity), which is all a cost-to-targets query needs.
DistanceField ComputeDistanceField(const CostMap& map, const Eigen::Vector2d& source,
                                   const GridPlannerOptions& options = {},
                                   const std::vector<Eigen::Vector2d>* targets = nullptr);
// The same into *field, reusing its storage: callers that run one wavefront per robot keep
// one field and save a large map's allocation each time.
void ComputeDistanceField(const CostMap& map, const Eigen::Vector2d& source,
                          const GridPlannerOptions& options,
                          const std::vector<Eigen::Vector2d>* targets, DistanceField* field);

// The traversable cell nearest to `cell` within `radius_cells` (Chebyshev rings, then
// Euclidean nearest among them), or nullopt.
std::optional<Eigen::Vector2i> NearestTraversableCell(const CostMap& map,
                                                      const Eigen::Vector2i& cell,
                                                      int radius_cells);

}  // namespace mrslam::nav

#endif  // MRSLAM_NAV_GRID_PLANNER_H_
