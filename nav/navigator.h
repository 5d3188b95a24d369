#ifndef MRSLAM_NAV_NAVIGATOR_H_
#define MRSLAM_NAV_NAVIGATOR_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "nav/cost_map.h"
#include "nav/grid_planner.h"
#include "nav/local_controller.h"
#include "nav/path_smoother.h"

namespace mrslam::nav {

struct NavigatorOptions {
  CostMapOptions cost_map;
  GridPlannerOptions planner;
  PathSmootherOptions smoother;
  LocalControllerOptions controller;
  double goal_tolerance_m = 0.3;  // a target this close is reached
  double replan_period_s = 2.0;   // the path is replanned this often on the newest map
  // Give-up rule: a target is dropped when the remaining path length (drest) has not shrunk
  // by progress_step_m for progress_timeout_s, or after max_plan_failures plans in a row
  // found no path (one attempt per replan_period_s while failing).
  double progress_timeout_s = 25.0;
  double progress_step_m = 0.3;
  int max_plan_failures = 3;
  // When no path fits the robot's disc, the planner tries once more with the disc this much
  // smaller: a real map's walls are a cell or two thicker than the walls, and its speckle
  // narrows passages the robot passes in fact. Contact is the local controller's to avoid,
  // and no progress still gives up. 0: no second attempt.
  double relaxed_clearance_m = 0.05;
  // Blocked this long (no free forward arc), the robot replans with the scan's points
  // as obstacles, so that the new path goes around a robot or anything the map lacks.
  double blocked_replan_s = 1.5;
  double scan_obstacle_range_m = 2.0;
  // Still blocked after such a replan (two robots nose to nose), the robot backs up at
  // backup_speed for backup_s, when the map shows the cells behind it free, then replans.
  double backup_speed = 0.12;
  double backup_s = 1.5;
  // In clutter (a return within controller.safety_m of the disc) with no free arc, the robot
  // crawls along its plan (LocalController::Crawl), minding only the returns farther than
  // this from every obstacle cell of its map: walls it already holds are the plan's to keep
  // clear of, and their returns are noisy at a pocket's few centimetres.
  double mapped_return_m = 0.08;
  // No pose or scan for this long after having had them: the state becomes failure.
  double input_timeout_s = 3.0;
  // dtrav ignores pose steps longer than this (a SLAM correction is not travel).
  double max_pose_step_m = 0.5;
  // A target that is reached without moving (a frontier in the laser's blind sector behind
  // the robot, as at the start of every run: the target nearest it is where the robot
  // stands) is first looked at: the robot turns on the spot by look_around_rad at
  // look_around_speed, then reports it reached. Otherwise it reports "reached" at once, the
  // frontier stays, and the decider sends it back until its revisit grace runs out: 7 s lost
  // at the start of each run. Once per place: not again within goal_tolerance_m of the last
  // look-around. 0 disables.
  double look_around_rad = 3.1416;  // the Hokuyo's 240 deg leave 120 deg unseen behind
  double look_around_speed = 1.2;   // rad/s
};

// The robot's state as robot_status_t carries it (same numbering).
enum class NavState : int8_t { kOperation = 0, kPause = 1, kStopped = 2, kFailure = 3 };
const char* NavStateName(NavState state);

// What became of the latest target, as robot_status_t's outcome carries it (same numbering
// as its OUTCOME_* constants).
enum class TargetOutcome : int8_t {
  kNone = 0,    // no target yet
  kActive = 1,  // the current target is being followed
  kReached = 2,
  kGaveUpNoPath = 3,      // max_plan_failures plans in a row found no path
  kGaveUpNoProgress = 4,  // drest did not shrink by progress_step_m for progress_timeout_s
  kCancelled = 5,
};
// The status detail that tells it, e.g. "gave_up: no path" ("no target" for kNone).
const char* TargetOutcomeDetail(TargetOutcome outcome);
bool GaveUp(TargetOutcome outcome);

struct NavStatus {
  NavState state = NavState::kPause;
  double drest = 0.0;   // m, remaining path length to the target (0 without one)
  double mapkno = 0.0;  // KnownShare of the robot's own map
  double dtrav = 0.0;   // m, distance travelled
  bool has_target = false;
  int64_t target_id = -1;  // the current target, or the last one once it is over
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  TargetOutcome outcome = TargetOutcome::kNone;
  std::string detail;  // e.g. "following", "reached", "gave_up: no progress"
};

struct NavOutput {
  VelocityCommand command;
  NavStatus status;
};

// Robot-side navigation on the robot's own map: plans over the inflated map, follows the plan
// with the local controller against the latest scan, replans periodically and when blocked,
// and gives up on targets it cannot reach. Single-threaded; time is simulation time in s.
class Navigator {
 public:
  explicit Navigator(const NavigatorOptions& options = {});

  void UpdateMap(const OccupancyGrid& map);
  void UpdatePose(const Rigid2& pose, double time_s);
  // Laser returns as points in the robot frame.
  void UpdateScan(const std::vector<Eigen::Vector2d>& points_robot, double time_s);
  // A new target (own map frame) replaces the current one; the same id again is ignored.
  void SetTarget(int64_t id, const Eigen::Vector2d& target, double time_s);
  // Cancels the current target (any id when id < 0).
  void CancelTarget(int64_t id);

  // One control step: the velocity command and the status.
  NavOutput Step(double time_s);

  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  const OccupancyGrid* map() const { return has_map_ ? &map_ : nullptr; }
  const std::optional<Rigid2>& pose() const { return pose_; }
  bool has_target() const { return target_.has_value(); }
  const NavigatorOptions& options() const { return options_; }

 private:
  struct Target {
    int64_t id;
    Eigen::Vector2d point;
    double start_time_s;
    std::optional<Eigen::Vector2d> start_position;  // where the robot stood when it came
  };
  // The turn on the spot before a target reached without moving is reported reached.
  struct LookAround {
    double last_heading;
    double turned_rad = 0.0;
    double deadline_s;  // a robot that cannot turn gives up on it
  };
  bool ReachedWithoutMoving() const;
  bool Replan(double time_s, bool with_scan_obstacles);
  // A path on `map`, or else on the same map with relaxed clearance; smoothed on the map
  // that gave it.
  std::optional<GridPath> PlanOn(const CostMap& map,
                                 const std::vector<Eigen::Vector2d>& extra_obstacles);
  double RemainingPathLength() const;
  void FinishTarget(TargetOutcome outcome);
  // The stages of Step, in order.
  void FillStatus(NavState state, const std::string& detail, NavStatus* status) const;
  bool InputsMissing(double time_s, NavStatus* status) const;  // fills status when true
  std::string OutcomeDetail() const;                           // the status detail without a target
  void StepAtTarget(double time_s, NavOutput* out);
  void ReplanWhenDue(double time_s);
  bool NoProgress(double time_s);
  bool BackingUp(double time_s, NavOutput* out);
  void FollowPath(double time_s, NavOutput* out);
  bool InClutter() const;  // a return within the controller's safety margin of the disc
  // The scan's returns (robot frame) that no obstacle cell of the map explains.
  std::vector<Eigen::Vector2d> UnmappedReturns() const;

  NavigatorOptions options_;
  LocalController controller_;
  OccupancyGrid map_;
  bool has_map_ = false;
  CostMap cost_map_;
  double mapkno_ = 0.0;
  bool map_changed_ = false;

  std::optional<Rigid2> pose_;
  double last_pose_time_s_ = -1.0;
  std::vector<Eigen::Vector2d> scan_points_;
  bool has_scan_ = false;
  double last_scan_time_s_ = -1.0;
  double dtrav_ = 0.0;

  std::optional<Target> target_;
  std::optional<LookAround> look_around_;
  std::optional<Eigen::Vector2d> last_look_around_position_;
  int64_t last_target_id_ = -1;
  Eigen::Vector2d last_target_point_ = Eigen::Vector2d::Zero();
  TargetOutcome outcome_ = TargetOutcome::kNone;
  std::vector<Eigen::Vector2d> path_;
  double last_plan_time_s_ = -1e9;
  int plan_failures_ = 0;
  bool relaxed_path_ = false;  // the path came from the relaxed-clearance attempt
  double best_drest_ = 0.0;
  double last_progress_time_s_ = 0.0;
  double blocked_since_s_ = -1.0;
  int blocked_replans_ = 0;  // replans with the scan's points since the way was last free
  double backup_until_s_ = -1.0;
};

}  // namespace mrslam::nav

#endif  // MRSLAM_NAV_NAVIGATOR_H_
