#ifndef MRSLAM_SIM_WORLD_CONTROLLERS_H_
#define MRSLAM_SIM_WORLD_CONTROLLERS_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/beam_directions.h"
#include "common/rigid2.h"
#include "sim/world/random.h"
#include "sim/world/sensor_data.h"

namespace mrslam {
namespace sim {

struct VelocityCommand {
  double linear = 0.0;   // m/s
  double angular = 0.0;  // rad/s
};

struct WandererOptions {
  double cruise_speed = 0.5;        // m/s when the way ahead is clear
  double turn_speed = 1.5;          // rad/s when turning away from an obstacle
  double robot_radius = 0.177;      // m, the corridor checked ahead is this plus margin wide
  double side_margin = 0.08;        // m
  double stop_distance = 0.45;      // m ahead of the body: closer obstacles make it turn
  double slow_distance = 1.2;       // m ahead: closer obstacles slow it down
  double wander_change_s = 3.0;     // mean time between changes of the random drift
  double max_wander_angular = 0.6;  // rad/s, largest random drift while cruising
};

// A random walk that avoids obstacles using only the robot's own laser scan: cruise with
// a random, slowly changing turn rate; when the corridor ahead is blocked, turn in place
// towards the more open side (keeping that direction until clear, so it never dithers).
class Wanderer {
 public:
  Wanderer(const WandererOptions& options, uint64_t seed);
  VelocityCommand Update(const LaserScan& scan);

 private:
  WandererOptions options_;
  Random random_;
  double drift_ = 0.0;
  double next_change_s_ = -1.0;
  int turn_direction_ = 0;  // 0 when not turning, else +1 (left) / -1 (right)
  // Beam directions of the last scan geometry seen, so cos/sin run once, not per scan.
  BeamDirections directions_;
};

struct RouteFollowerOptions {
  double max_linear_velocity = 0.5;   // m/s
  double max_angular_velocity = 1.5;  // rad/s
  double heading_gain = 2.0;          // angular = gain * heading error
  double turn_in_place_error = 0.6;   // rad: larger heading errors turn without driving
  double waypoint_tolerance = 0.15;   // m: a waypoint closer than this is reached
  double slow_down_distance = 0.5;    // m before the final waypoint
  bool loop = false;                  // start over after the last waypoint
};

// Drives through waypoints (world frame) using the true pose: steer at the current
// waypoint, turn in place when it lies far off the heading, slow down at the end.
class RouteFollower {
 public:
  RouteFollower(const RouteFollowerOptions& options, std::vector<Eigen::Vector2d> waypoints);
  VelocityCommand Update(const Rigid2& pose);
  bool done() const { return next_ >= waypoints_.size(); }
  size_t next_waypoint() const { return next_; }
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }

 private:
  RouteFollowerOptions options_;
  std::vector<Eigen::Vector2d> waypoints_;
  size_t next_ = 0;
};

}  // namespace sim
}  // namespace mrslam

#endif  // MRSLAM_SIM_WORLD_CONTROLLERS_H_
