#ifndef MRSLAM_NAV_LOCAL_CONTROLLER_H_
#define MRSLAM_NAV_LOCAL_CONTROLLER_H_

#include <Eigen/Core>
#include <vector>

#include "common/rigid2.h"

namespace mrslam::nav {

// The Kobuki's hard limits: no option may exceed them.
constexpr double kKobukiMaxLinear = 0.7;    // m/s
constexpr double kKobukiMaxAngular = 3.14;  // rad/s

struct LocalControllerOptions {
  double robot_radius_m = 0.177;
  double safety_m = 0.04;  // extra clearance every predicted pose must keep
  // When no forward arc keeps safety_m (the plan threads a gap in clutter that the planner
  // allows: it only needs the disc itself to fit), arcs that keep this much are taken, at
  // most at squeeze_linear. Without it the robot stops for good where the plan goes.
  double squeeze_safety_m = 0.01;
  double squeeze_linear = 0.15;   // m/s
  double squeeze_turn_rad = 1.0;  // most a squeezing arc may turn until it is scored
  // In clutter, where no arc is free either way, the robot crawls along the plan itself
  // (Crawl): the laser's noise of a centimetre or two puts returns inside any margin in a
  // pocket barely wider than the robot, while the plan, made on the map (which averages many
  // scans), keeps clear of what the map holds. 0: never.
  double crawl_linear = 0.08;       // m/s
  double crawl_lookahead_m = 0.25;  // carrot distance along the path while crawling
  // Turn on the spot first when the path is farther off: at the lookahead, 0.05 rad drifts
  // 1.25 cm sideways, inside the 2 cm a desk pocket leaves either side of the disc.
  double crawl_align_rad = 0.05;
  double max_linear = 0.55;       // m/s, clamped to kKobukiMaxLinear
  double max_angular = 1.6;       // rad/s, clamped to kKobukiMaxAngular
  double max_linear_accel = 1.0;  // m/s^2, for slowing down before the goal
  double horizon_s = 1.3;         // how far ahead each (v, w) arc is checked: covers braking
  double sim_step_s = 0.1;
  int linear_samples = 8;            // v in (0, max_linear]
  int angular_samples = 21;          // w in [-max_angular, max_angular]
  double lookahead_m = 0.6;          // carrot distance along the path
  double rotate_in_place_rad = 0.9;  // turn on the spot when the carrot is farther off
  double heading_gain = 2.0;         // w = gain * heading error when turning on the spot
  double obstacle_range_m = 2.5;     // scan points farther than this are ignored
  // A forward arc counts only when this share of its travel brings it closer to the carrot;
  // when none does, the way is blocked and the robot stops.
  double min_progress_share = 0.25;
  // Score weights of an admissible arc.
  double heading_weight = 1.0;
  double progress_weight = 1.2;  // per metre the arc's end comes closer to the carrot
  double clearance_weight = 0.3;
  double velocity_weight = 0.4;
};

struct VelocityCommand {
  double linear = 0.0;
  double angular = 0.0;
};

struct ControllerResult {
  VelocityCommand command;
  bool blocked = false;    // no free forward arc makes progress: the way ahead is obstructed
  bool squeezing = false;  // only an arc inside the safety margin was free (slow)
  double carrot_heading_rad = 0.0;
};

// A small dynamic-window controller for a differential drive robot. It follows a path (in the
// map frame) towards a carrot point, and scores sampled (v, w) arcs that keep clear of the
// latest laser returns (in the robot frame), which include other robots and whatever the map
// does not hold yet. Turning on the spot is always allowed: the robot is a disc.
class LocalController {
 public:
  explicit LocalController(const LocalControllerOptions& options = {});

  ControllerResult Compute(const Rigid2& pose, const std::vector<Eigen::Vector2d>& path,
                           const std::vector<Eigen::Vector2d>& scan_points_robot) const;

  // Creeping along the path (see crawl_linear): turn on the spot to face the carrot, then
  // crawl towards it, blocked only by `unmapped_points_robot` (returns the caller's map does
  // not explain, such as another robot) that come within squeeze_safety_m of the disc.
  ControllerResult Crawl(const Rigid2& pose, const std::vector<Eigen::Vector2d>& path,
                         const std::vector<Eigen::Vector2d>& unmapped_points_robot) const;

  // Smallest distance from the robot's centre, moving along arc (v, w) for the horizon (from
  // the first step on), to any of `points` (robot frame). +inf when there are none. Once it
  // is below `stop_below` it returns at once, with some distance below that: callers that
  // only reject such arcs need no more (the arc checks are most of nav's CPU).
  double ArcClearance(double v, double w, const std::vector<Eigen::Vector2d>& points,
                      double stop_below = 0.0) const;

  // The point `lookahead` metres along the path past the projection of `position`.
  static Eigen::Vector2d Carrot(const std::vector<Eigen::Vector2d>& path,
                                const Eigen::Vector2d& position, double lookahead);

  const LocalControllerOptions& options() const { return options_; }

 private:
  LocalControllerOptions options_;
};

}  // namespace mrslam::nav

#endif  // MRSLAM_NAV_LOCAL_CONTROLLER_H_
