#ifndef MRSLAM_NAV_REACHABLE_AREA_H_
#define MRSLAM_NAV_REACHABLE_AREA_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.h"

namespace mrslam::nav {

// The free area an explorer can be asked to know, as a mask over `floor_plan`'s cells (1:
// counts): the free cells the centre of a disc of `robot_radius_m` can reach from any of
// `starts`, plus the free cells a laser sees from there within `rim_m` (straight lines through
// free cells). The rim takes in what the disc cannot cover itself: the band along walls, the
// gaps between clutter, and what shows of a room through a gap narrower than the robot. Free
// cells round a corner behind such a gap are seen from nowhere the robot can go, so that no
// explorer could know them; they do not count. A start in the disc's lethal band (a robot
// parked at a desk) may leave it through any free cell within `start_escape_m` of it, as the
// planner's start escape (GridPlannerOptions::start_escape_radius_m) lets a robot out.
std::vector<uint8_t> ReachableFreeArea(const OccupancyGrid& floor_plan, double robot_radius_m,
                                       const std::vector<Eigen::Vector2d>& starts, double rim_m,
                                       double start_escape_m = 0.35);

}  // namespace mrslam::nav

#endif  // MRSLAM_NAV_REACHABLE_AREA_H_
