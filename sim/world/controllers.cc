#include "sim/world/controllers.h"

#include <algorithm>
#include <cmath>

namespace mrslam {
namespace sim {

Wanderer::Wanderer(const WandererOptions& options, uint64_t seed)
    : options_(options), random_(seed) {}

VelocityCommand Wanderer::Update(const LaserScan& scan) {
  const WandererOptions& o = options_;
  if (next_change_s_ < 0.0 || scan.time_s >= next_change_s_) {
    drift_ = random_.Uniform(-o.max_wander_angular, o.max_wander_angular);
    next_change_s_ = scan.time_s + o.wander_change_s * (0.5 + random_.Uniform());
  }
  // Free distance along the corridor swept by the body, and how open each side is.
  const double half_width = o.robot_radius + o.side_margin;
  double ahead = scan.range_max;
  double left_space = 0.0, right_space = 0.0;
  const size_t n = scan.ranges.size();
  directions_.Update(scan);
  for (size_t i = 0; i < n; ++i) {
    const double range = scan.ranges[i] <= scan.range_max ? scan.ranges[i] : scan.range_max;
    const double x = range * directions_.Cos(i);
    const double y = range * directions_.Sin(i);
    if (x > 0.0 && std::abs(y) < half_width) ahead = std::min(ahead, x - o.robot_radius);
    if (directions_.Sin(i) > 0.0) {
      left_space += range;
    } else {
      right_space += range;
    }
  }
  if (turn_direction_ != 0) {
    // Hysteresis: keep turning the same way until the way is clearly open.
    if (ahead > 1.5 * o.stop_distance) {
      turn_direction_ = 0;
    } else {
      return {0.0, turn_direction_ * o.turn_speed};
    }
  }
  if (ahead < o.stop_distance) {
    turn_direction_ = left_space >= right_space ? 1 : -1;
    return {0.0, turn_direction_ * o.turn_speed};
  }
  const double slow = std::clamp(
      (ahead - o.stop_distance) / std::max(o.slow_distance - o.stop_distance, 1e-6), 0.2, 1.0);
  return {o.cruise_speed * slow, drift_};
}

RouteFollower::RouteFollower(const RouteFollowerOptions& options,
                             std::vector<Eigen::Vector2d> waypoints)
    : options_(options), waypoints_(std::move(waypoints)) {}

VelocityCommand RouteFollower::Update(const Rigid2& pose) {
  const RouteFollowerOptions& o = options_;
  for (size_t guard = 0; !done() && guard <= waypoints_.size(); ++guard) {
    if ((waypoints_[next_] - pose.translation()).norm() >= o.waypoint_tolerance) break;
    ++next_;
    if (o.loop && next_ == waypoints_.size()) next_ = 0;
  }
  if (done()) return {};
  const Eigen::Vector2d to_target = waypoints_[next_] - pose.translation();
  const double error = NormalizeAngle(std::atan2(to_target.y(), to_target.x()) - pose.angle());
  VelocityCommand command;
  command.angular =
      std::clamp(o.heading_gain * error, -o.max_angular_velocity, o.max_angular_velocity);
  if (std::abs(error) > o.turn_in_place_error) return command;
  double speed = o.max_linear_velocity * std::cos(error);
  const bool last = !o.loop && next_ + 1 == waypoints_.size();
  if (last && o.slow_down_distance > 0.0) {
    speed *= std::clamp(to_target.norm() / o.slow_down_distance, 0.1, 1.0);
  }
  command.linear = speed;
  return command;
}

}  // namespace sim
}  // namespace mrslam
