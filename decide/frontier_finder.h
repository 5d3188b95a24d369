#ifndef MRSLAM_DECIDE_FRONTIER_FINDER_H_
#define MRSLAM_DECIDE_FRONTIER_FINDER_H_

#include <Eigen/Core>
#include <vector>

#include "common/occupancy_grid.h"
#include "nav/cost_map.h"

namespace mrslam::decide {

struct FrontierOptions {
  // Clusters whose cell count times the resolution is below this are ignored (speckle, gaps
  // between wall cells).
  double min_size_m = 0.4;
  int occupied_threshold = 50;  // as CountCells: >= this is occupied, 0 .. this-1 is free
  // A seed (robot) standing in the lethal band may leave it within this radius.
  double seed_escape_radius_m = 0.4;
  // Cells under a robot are passable even when mapped occupied (another robot's laser saw
  // it there); see nav::GridPlannerOptions::start_footprint_radius_m.
  double seed_footprint_radius_m = 0.15;
};

// One frontier: a cluster of frontier cells.
struct Frontier {
  std::vector<Eigen::Vector2i> cells;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();     // mean of the cell centres (grid frame)
  Eigen::Vector2i target_cell = Eigen::Vector2i::Zero();  // reached cell nearest the centroid
  Eigen::Vector2d target = Eigen::Vector2d::Zero();       // its centre: where to send a robot
  double size_m = 0.0;                                    // cells * resolution
  bool at_map_edge = false;  // touches the grid's border (outside counts as unknown)
};

// Wavefront frontier detection (Keidar & Kaminka): a breadth-first search from the seeds (the
// robots' positions, grid frame) through known free space only, so that only frontiers that
// can be reached are found and the unexplored rest of the grid is never scanned.
//
// A frontier cell is a reached free cell with at least one unknown 4-neighbour, where cells
// outside the grid count as unknown: a free cell on the grid's border is a frontier, so that
// maps that grow past their allocated extent keep being explored. (explore_lite uses the
// unknown cell next to free; taking the free side means every frontier cell is a place the
// robot can stand on.) Frontier cells are clustered 8-connected; clusters smaller than
// min_size_m are dropped.
//
// With a cost map (built from the same grid), the search only crosses cells that the robot's
// disc fits in, so frontiers behind gaps narrower than the robot are not reachable. A cluster
// is seeded by reached frontier cells but also takes in the unreached frontier cells it
// touches (a door's cells next to its jambs), so that its size is the opening's; its target is
// always a reached cell. `reached_cells`, when given, gets the wavefront's reached cells (1):
// where the robots can go; empty for an empty grid.
std::vector<Frontier> FindFrontiers(const OccupancyGrid& grid,
                                    const std::vector<Eigen::Vector2d>& seeds,
                                    const FrontierOptions& options = {},
                                    const nav::CostMap* cost_map = nullptr,
                                    std::vector<uint8_t>* reached_cells = nullptr);

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_FRONTIER_FINDER_H_
