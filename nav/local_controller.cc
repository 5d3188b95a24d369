#include "nav/local_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrslam::nav {
namespace {

// Pose after moving for t along arc (v, w) from the origin, facing +x.
Eigen::Vector3d ArcPose(double v, double w, double t) {
  if (std::abs(w) < 1e-6) return Eigen::Vector3d(v * t, 0.0, 0.0);
  const double theta = w * t;
  return Eigen::Vector3d(v / w * std::sin(theta), v / w * (1.0 - std::cos(theta)), theta);
}

// Angular speed that turns the robot on the spot towards a heading error, fast enough to move.
double TurnOnSpot(const LocalControllerOptions& options, double error) {
  double w = std::clamp(options.heading_gain * error, -options.max_angular, options.max_angular);
  if (std::abs(w) < 0.3 && std::abs(error) > 0.05) w = std::copysign(0.3, error);
  return w;
}

// What the arcs are scored against: the carrot (robot frame) and the near scan points.
struct ArcGoal {
  Eigen::Vector2d carrot;
  double carrot_distance;
  std::vector<Eigen::Vector2d> near;  // scan points within obstacle_range_m
  double clearance_now;               // distance to the nearest of them
};

// The best forward arc that keeps `safety` (or does not come closer than now), goes no
// faster than `cap` and turns by at most `max_turn` until it is scored, into `command`;
// false when there is none (command untouched).
bool BestForwardArc(const LocalController& controller, const ArcGoal& goal, double safety,
                    double cap, double max_turn, VelocityCommand* command) {
  const LocalControllerOptions& o = controller.options();
  const double min_clearance = std::min(o.robot_radius_m + safety, goal.clearance_now - 1e-6);
  double best_score = -std::numeric_limits<double>::infinity();
  bool any_forward = false;
  for (int iv = 1; iv <= o.linear_samples; ++iv) {
    const double v = cap * iv / o.linear_samples;
    for (int iw = 0; iw < o.angular_samples; ++iw) {
      const double w = -o.max_angular + 2.0 * o.max_angular * iw / (o.angular_samples - 1);
      const double clearance = controller.ArcClearance(v, w, goal.near, min_clearance);
      if (clearance < min_clearance) continue;
      // Score the arc at the time it covers the carrot distance (or the horizon).
      const double t = std::min(o.horizon_s, goal.carrot_distance / std::max(v, 1e-3));
      if (std::abs(w) * t > max_turn) continue;
      const Eigen::Vector3d end = ArcPose(v, w, t);
      const Eigen::Vector2d to_carrot = goal.carrot - end.head<2>();
      const double heading_diff =
          to_carrot.norm() < 1e-3
              ? 0.0
              : std::abs(NormalizeAngle(std::atan2(to_carrot.y(), to_carrot.x()) - end.z()));
      const double progress = goal.carrot_distance - to_carrot.norm();
      // Circling on the spot with a little forward speed is not a way forward.
      if (progress < o.min_progress_share * v * t) continue;
      any_forward = true;
      const double score = o.heading_weight * (1.0 - heading_diff / M_PI) +
                           o.progress_weight * progress +
                           o.clearance_weight * std::min(clearance - min_clearance, 0.5) / 0.5 +
                           o.velocity_weight * v / std::max(o.max_linear, 1e-6);
      if (score > best_score) {
        best_score = score;
        command->linear = v;
        command->angular = w;
      }
    }
  }
  return any_forward;
}

}  // namespace

LocalController::LocalController(const LocalControllerOptions& options) : options_(options) {
  options_.max_linear = std::clamp(options_.max_linear, 0.0, kKobukiMaxLinear);
  options_.max_angular = std::clamp(options_.max_angular, 0.0, kKobukiMaxAngular);
  options_.linear_samples = std::max(1, options_.linear_samples);
  options_.angular_samples = std::max(3, options_.angular_samples | 1);  // odd: includes w = 0
}

Eigen::Vector2d LocalController::Carrot(const std::vector<Eigen::Vector2d>& path,
                                        const Eigen::Vector2d& position, double lookahead) {
  if (path.empty()) return position;
  if (path.size() == 1) return path.front();
  size_t best_segment = 0;
  double best_t = 0.0;
  double best_sq = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const double len_sq = d.squaredNorm();
    const double t =
        len_sq > 0.0 ? std::clamp((position - path[i]).dot(d) / len_sq, 0.0, 1.0) : 0.0;
    const double sq = (path[i] + t * d - position).squaredNorm();
    if (sq < best_sq) {
      best_sq = sq;
      best_segment = i;
      best_t = t;
    }
  }
  double remaining = lookahead;
  Eigen::Vector2d point =
      path[best_segment] + best_t * (path[best_segment + 1] - path[best_segment]);
  for (size_t i = best_segment; i + 1 < path.size(); ++i) {
    const double left = (path[i + 1] - point).norm();
    if (left >= remaining) return point + (path[i + 1] - point) * (remaining / left);
    remaining -= left;
    point = path[i + 1];
  }
  return path.back();
}

double LocalController::ArcClearance(double v, double w, const std::vector<Eigen::Vector2d>& points,
                                     double stop_below) const {
  double clearance_sq = std::numeric_limits<double>::infinity();
  const double stop_sq = stop_below > 0.0 ? stop_below * stop_below : 0.0;
  const int steps =
      std::max(1, static_cast<int>(std::ceil(options_.horizon_s / options_.sim_step_s)));
  for (int s = 1; s <= steps; ++s) {
    const Eigen::Vector3d pose = ArcPose(v, w, s * options_.sim_step_s);
    for (const Eigen::Vector2d& p : points) {
      const double dx = p.x() - pose.x();
      const double dy = p.y() - pose.y();
      clearance_sq = std::min(clearance_sq, dx * dx + dy * dy);
    }
    if (clearance_sq < stop_sq) break;
  }
  return std::sqrt(clearance_sq);
}

ControllerResult LocalController::Compute(
    const Rigid2& pose, const std::vector<Eigen::Vector2d>& path,
    const std::vector<Eigen::Vector2d>& scan_points_robot) const {
  ControllerResult result;
  if (path.empty()) return result;
  ArcGoal goal;
  const Eigen::Vector2d carrot_map = Carrot(path, pose.translation(), options_.lookahead_m);
  goal.carrot = pose.inverse() * carrot_map;  // robot frame
  const double goal_distance = (path.back() - pose.translation()).norm();
  const double heading_error = std::atan2(goal.carrot.y(), goal.carrot.x());
  result.carrot_heading_rad = heading_error;

  // Only near points matter; this also bounds the cost of the arc checks.
  goal.near.reserve(scan_points_robot.size());
  const double range_sq = options_.obstacle_range_m * options_.obstacle_range_m;
  for (const Eigen::Vector2d& p : scan_points_robot) {
    if (p.squaredNorm() <= range_sq) goal.near.push_back(p);
  }
  // Already closer than the margin (squeezed past clutter, or another robot came close): any
  // arc that never gets closer than now is allowed, so that the robot can get away.
  goal.clearance_now = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : goal.near)
    goal.clearance_now = std::min(goal.clearance_now, p.norm());

  if (std::abs(heading_error) > options_.rotate_in_place_rad) {
    result.command.angular = TurnOnSpot(options_, heading_error);
    return result;
  }

  // Do not arrive faster than the robot can brake.
  const double speed_cap =
      std::min(options_.max_linear,
               std::sqrt(2.0 * options_.max_linear_accel * std::max(0.0, goal_distance)) + 0.05);
  goal.carrot_distance = goal.carrot.norm();
  bool any_forward = BestForwardArc(*this, goal, options_.safety_m, speed_cap,
                                    std::numeric_limits<double>::infinity(), &result.command);
  if (!any_forward && options_.squeeze_safety_m < options_.safety_m) {
    // Slowly and nearly straight: at a crawl, tight circles would pass for progress.
    any_forward = BestForwardArc(*this, goal, options_.squeeze_safety_m,
                                 std::min(speed_cap, options_.squeeze_linear),
                                 options_.squeeze_turn_rad, &result.command);
    result.squeezing = any_forward;
  }
  if (!any_forward) {
    // Turning on the spot is always safe for a disc: face the carrot, and the next
    // (re)plan may find the way free.
    result.blocked = true;
    result.command.linear = 0.0;
    result.command.angular =
        std::abs(heading_error) > 0.1 ? TurnOnSpot(options_, heading_error) : 0.0;
  }
  return result;
}

ControllerResult LocalController::Crawl(
    const Rigid2& pose, const std::vector<Eigen::Vector2d>& path,
    const std::vector<Eigen::Vector2d>& unmapped_points_robot) const {
  ControllerResult result;
  result.blocked = true;
  if (path.empty() || options_.crawl_linear <= 0.0) return result;
  const Eigen::Vector2d carrot =
      pose.inverse() * Carrot(path, pose.translation(), options_.crawl_lookahead_m);
  const double heading_error = std::atan2(carrot.y(), carrot.x());
  result.carrot_heading_rad = heading_error;
  result.blocked = false;
  result.squeezing = true;
  if (std::abs(heading_error) > options_.crawl_align_rad) {
    result.command.angular = TurnOnSpot(options_, heading_error);
    return result;
  }
  const double v = std::min(options_.crawl_linear, carrot.norm());
  const double w = std::clamp(options_.heading_gain * heading_error, -options_.max_angular,
                              options_.max_angular);
  double clearance_now = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : unmapped_points_robot) {
    clearance_now = std::min(clearance_now, p.norm());
  }
  const double needed =
      std::min(options_.robot_radius_m + options_.squeeze_safety_m, clearance_now - 1e-6);
  if (ArcClearance(v, w, unmapped_points_robot, needed) < needed) {
    result.blocked = true;
    return result;
  }
  result.command.linear = v;
  result.command.angular = w;
  return result;
}

}  // namespace mrslam::nav
