#ifndef MRSLAM_TESTS_SLAM_SYNTHETIC_WORLD_H_
#define MRSLAM_TESTS_SLAM_SYNTHETIC_WORLD_H_

#include <Eigen/Core>
#include <random>
#include <vector>

#include "common/rigid2.h"
#include "slam/multi_resolution_map.h"
#include "slam/sensor_data.h"

namespace mrslam {
namespace slam {
namespace testing {

// A world of line segments with an exact ray caster: known rooms for the SLAM tests.
class SegmentWorld {
 public:
  void AddSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  // An axis-aligned rectangle outline.
  void AddBox(double x0, double y0, double x1, double y1);

  // Distance along the ray to the first segment, or infinity.
  double CastRay(const Eigen::Vector2d& origin, double angle) const;
  double DistanceToNearestWall(const Eigen::Vector2d& point) const;

  // A Hokuyo-like scan (683 beams over 240 degrees, 0.02..5.6 m) from `pose`; beams without
  // a return carry range_max + 1. Gaussian range noise when stddev > 0.
  LaserScan Scan(const Rigid2& pose, double time, double noise_stddev = 0.0,
                 std::mt19937_64* rng = nullptr) const;

 private:
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments_;
};

// An 8 m x 6 m room with a pillar, an inner wall and an L-shaped nook, so that every
// scan constrains x, y and heading.
SegmentWorld MakeRoomWithFurniture();
// A 10 m x 5 m room with two pillars and a doorway into a second room.
SegmentWorld MakeTwoRooms();

// True poses every `period` seconds: turn in place towards each waypoint at turn_rate
// (rad/s), then drive straight to it at speed (m/s).
std::vector<Rigid2> PlanMotion(const Rigid2& start, const std::vector<Eigen::Vector2d>& waypoints,
                               double speed, double turn_rate, double period = 0.02);

// Robot-frame endpoints of a scan's returns.
std::vector<Eigen::Vector2d> Returns(const LaserScan& scan);
// A map of scans taken at known poses (world frame), with range noise when stddev > 0.
MultiResolutionMap MapFromScans(const SegmentWorld& world, const std::vector<Rigid2>& poses,
                                double noise_stddev = 0.0, std::mt19937_64* rng = nullptr);

}  // namespace testing
}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_TESTS_SLAM_SYNTHETIC_WORLD_H_
