#ifndef MRSLAM_SIM_SCENARIO_FLOOR_PLAN_PREPARATION_H_
#define MRSLAM_SIM_SCENARIO_FLOOR_PLAN_PREPARATION_H_

#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"

namespace mrslam::sim {

// Turns a real map into a floor plan the simulator can build walls from.
struct FloorPlanPreparation {
  bool unknown_as_wall = false;  // unknown cells become occupied (the source's unseen space)
  // Occupied blobs (8-connected) of fewer cells than this become free: a real map's speckle
  // (people, noise) would otherwise stand in the robots' way as pillars. 0: keep them all.
  int despeckle_cells = 0;
};
void PrepareFloorPlan(const FloorPlanPreparation& preparation, OccupancyGrid* plan);

// `count` start poses as far apart as the free space allows: greedy farthest points by path
// length (4-connected cells) over the largest region where a disc of radius + clearance fits,
// the first one farthest from that region's first cell. Headings are 0. Deterministic.
// Returns fewer poses when the region has fewer cells than `count`.
std::vector<Rigid2> FarApartStarts(const OccupancyGrid& plan, int count, double radius_m,
                                   double clearance_m, bool unknown_is_wall);

}  // namespace mrslam::sim

#endif  // MRSLAM_SIM_SCENARIO_FLOOR_PLAN_PREPARATION_H_
