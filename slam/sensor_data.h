#ifndef MRSLAM_SLAM_SENSOR_DATA_H_
#define MRSLAM_SLAM_SENSOR_DATA_H_

#include <cmath>
#include <vector>

#include "common/rigid2.h"

namespace mrslam {
namespace slam {

// One wheel-odometry reading: the robot's pose in its odometry frame at `time` (s).
struct OdometryReading {
  double time = 0.0;
  Rigid2 pose;
};

// One planar laser scan in the robot's base frame (the laser sits at the base origin).
// Beams run counter-clockwise from angle_min. A range above range_max means "no return"
// (the simulator sends range_max + 1); ranges below range_min, NaN and inf are invalid.
struct LaserScan {
  double time = 0.0;
  float angle_min = 0.0f;
  float angle_increment = 0.0f;
  float range_min = 0.0f;
  float range_max = 0.0f;
  std::vector<float> ranges;
};

// A range that is a return: finite and in [range_min, range_max).
inline bool IsReturn(const LaserScan& scan, float range) {
  return std::isfinite(range) && range >= scan.range_min && range < scan.range_max;
}
// A range that says "nothing within range_max" (finite, so inf and NaN are neither).
inline bool IsNoReturn(const LaserScan& scan, float range) {
  return std::isfinite(range) && range >= scan.range_max;
}

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SENSOR_DATA_H_
