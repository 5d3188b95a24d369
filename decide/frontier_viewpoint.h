#ifndef MRSLAM_DECIDE_FRONTIER_VIEWPOINT_H_
#define MRSLAM_DECIDE_FRONTIER_VIEWPOINT_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/occupancy_grid.h"
#include "decide/frontier_finder.h"

namespace mrslam::decide {

struct ViewpointOptions {
  // The laser must see a frontier cell from at most this far. The report's coverage counts
  // what a laser sees within 1.5 m of where the disc can go (nav::ReachableFreeArea), so a
  // frontier further from every reachable place adds nothing a robot could be asked to know.
  double range_m = 1.5;
  int occupied_threshold = 50;  // as FrontierOptions
};

// Where a robot can look at a frontier that its disc cannot get to (behind a gap narrower
// than the robot, in clutter): the reached cell (`reached` as FindFrontiers gives them) nearest to
// the frontier through free space, within range_m of one of its cells and joined to that cell by a
// straight line of free cells. Empty when there is none.
std::optional<Eigen::Vector2i> FindViewpoint(const OccupancyGrid& grid,
                                             const std::vector<uint8_t>& reached,
                                             const Frontier& frontier,
                                             const ViewpointOptions& options = {});

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_FRONTIER_VIEWPOINT_H_
