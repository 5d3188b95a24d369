#ifndef MRSLAM_DECIDE_MAP_GROUP_H_
#define MRSLAM_DECIDE_MAP_GROUP_H_

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"

namespace mrslam::decide {

// A robot of a group and where its own map frame lies in the group's frame.
struct GroupMember {
  std::string robot;
  Rigid2 map_to_group;  // takes points of the robot's own map frame into the group frame
  const OccupancyGrid* own_map = nullptr;  // the robot's own map, when the builder has it
};

// Robots whose maps are merged (Algorithm 1's virtual robot, e.g. "Jade_Luna"), or one robot
// alone (then the grid is its own map and the transform the identity). Frontiers and
// decisions are computed on `grid`, in the group frame.
struct MapGroup {
  std::string name;
  OccupancyGrid grid;
  std::vector<GroupMember> members;

  const GroupMember* Find(const std::string& robot) const;
};

// Target-frame conversion: a point of the group frame in the robot's own map frame (the
// frame its navigator plans in), and back. Throw std::out_of_range for a non-member.
Eigen::Vector2d GroupToRobotFrame(const MapGroup& group, const std::string& robot,
                                  const Eigen::Vector2d& point_in_group);
Eigen::Vector2d RobotToGroupFrame(const MapGroup& group, const std::string& robot,
                                  const Eigen::Vector2d& point_in_robot_map);

// One map to compose: a grid and the transform from its frame into the output frame.
struct PlacedGrid {
  const OccupancyGrid* grid;
  Rigid2 grid_to_output;
};

// Composes grids into one axis-aligned grid of `resolution` covering all their known cells,
// for groups whose merged map is not (yet) published. Per output cell, each input is sampled
// at the cell centre (nearest cell): occupied when any input says occupied, else free when
// any says free, else unknown. Occupied wins because planning must not trust a free cell
// that another robot saw as a wall.
OccupancyGrid ComposeGrids(const std::vector<PlacedGrid>& inputs, double resolution,
                           int occupied_threshold = 50);

// Frees the occupied cells of `grid` within `radius` of a robot's trail (`points` in its own
// map frame, `own_to_grid` into the grid's), where the robot's own map (when given) has the
// cell free: its disc went there, so the wall is a teammate's, misplaced, and where its own
// map has a wall the trail ran beside it.
void ClearTrail(const std::deque<Eigen::Vector2d>& points, const Rigid2& own_to_grid,
                const OccupancyGrid* own_map, double radius, int occupied_threshold,
                OccupancyGrid* grid);

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_MAP_GROUP_H_
