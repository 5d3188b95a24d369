#include "nav/navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/map_stats.h"

namespace mrslam::nav {
namespace {

// Unknown cells kept round a target beyond the map, so that the goal is not on its edge.
constexpr double kTargetMargin = 0.5;

}  // namespace

const char* NavStateName(NavState state) {
  switch (state) {
    case NavState::kOperation:
      return "operation";
    case NavState::kPause:
      return "pause";
    case NavState::kStopped:
      return "stopped";
    case NavState::kFailure:
      return "failure";
  }
  return "?";
}

const char* TargetOutcomeDetail(TargetOutcome outcome) {
  switch (outcome) {
    case TargetOutcome::kNone:
      return "no target";
    case TargetOutcome::kActive:
      return "active";
    case TargetOutcome::kReached:
      return "reached";
    case TargetOutcome::kGaveUpNoPath:
      return "gave_up: no path";
    case TargetOutcome::kGaveUpNoProgress:
      return "gave_up: no progress";
    case TargetOutcome::kCancelled:
      return "cancelled";
  }
  return "?";
}

bool GaveUp(TargetOutcome outcome) {
  return outcome == TargetOutcome::kGaveUpNoPath || outcome == TargetOutcome::kGaveUpNoProgress;
}

Navigator::Navigator(const NavigatorOptions& options)
    : options_(options), controller_(options.controller) {
  // The planner and the controller must agree on the robot's size.
  options_.controller.robot_radius_m = options_.cost_map.robot_radius_m;
  controller_ = LocalController(options_.controller);
}

void Navigator::UpdateMap(const OccupancyGrid& map) {
  has_map_ = !map.empty();
  if (!has_map_) {
    map_ = map;
    return;
  }
  mapkno_ = KnownShare(map);
  // Grown straight from `map`: growing a copy of it would copy the cells twice.
  if (target_) {
    GrowToContain(map, target_->point, kTargetMargin, &map_);
  } else {
    map_ = map;
  }
  BuildCostMap(map_, options_.cost_map, {}, &cost_map_);
  map_changed_ = true;
}

void Navigator::UpdatePose(const Rigid2& pose, double time_s) {
  if (pose_) {
    const double step = (pose.translation() - pose_->translation()).norm();
    if (step <= options_.max_pose_step_m) dtrav_ += step;
  }
  pose_ = pose;
  last_pose_time_s_ = time_s;
}

void Navigator::UpdateScan(const std::vector<Eigen::Vector2d>& points_robot, double time_s) {
  scan_points_ = points_robot;
  has_scan_ = true;
  last_scan_time_s_ = time_s;
}

void Navigator::SetTarget(int64_t id, const Eigen::Vector2d& target, double time_s) {
  if (target_ && target_->id == id) return;
  target_ = Target{id, target, time_s, std::nullopt};
  if (pose_) target_->start_position = pose_->translation();
  look_around_.reset();
  last_target_id_ = id;
  last_target_point_ = target;
  outcome_ = TargetOutcome::kActive;
  path_.clear();
  plan_failures_ = 0;
  last_plan_time_s_ = -1e9;
  best_drest_ = std::numeric_limits<double>::infinity();
  last_progress_time_s_ = time_s;
  blocked_since_s_ = -1.0;
  blocked_replans_ = 0;
  backup_until_s_ = -1.0;
  if (has_map_ && GrowToContain(target, kTargetMargin, &map_)) {
    BuildCostMap(map_, options_.cost_map, {}, &cost_map_);
  }
}

void Navigator::CancelTarget(int64_t id) {
  if (!target_ || (id >= 0 && target_->id != id)) return;
  FinishTarget(TargetOutcome::kCancelled);
}

bool Navigator::ReachedWithoutMoving() const {
  if (options_.look_around_rad <= 0.0 || !target_ || !target_->start_position || !pose_) {
    return false;
  }
  const Eigen::Vector2d position = pose_->translation();
  if ((position - *target_->start_position).norm() > options_.goal_tolerance_m) return false;
  return !last_look_around_position_ ||
         (position - *last_look_around_position_).norm() > options_.goal_tolerance_m;
}

void Navigator::FinishTarget(TargetOutcome outcome) {
  target_.reset();
  look_around_.reset();
  path_.clear();
  outcome_ = outcome;
  blocked_since_s_ = -1.0;
}

bool Navigator::Replan(double time_s, bool with_scan_obstacles) {
  last_plan_time_s_ = time_s;
  map_changed_ = false;
  std::optional<GridPath> plan;
  if (with_scan_obstacles && pose_) {
    std::vector<Eigen::Vector2d> obstacles;
    const double range_sq = options_.scan_obstacle_range_m * options_.scan_obstacle_range_m;
    for (const Eigen::Vector2d& p : scan_points_) {
      if (p.squaredNorm() <= range_sq) obstacles.push_back(*pose_ * p);
    }
    plan = PlanOn(BuildCostMap(map_, options_.cost_map, obstacles), obstacles);
  } else {
    plan = PlanOn(cost_map_, {});
  }
  if (!plan) {
    ++plan_failures_;
    path_.clear();
    return false;
  }
  plan_failures_ = 0;
  path_ = std::move(plan->points);
  return true;
}

std::optional<GridPath> Navigator::PlanOn(const CostMap& map,
                                          const std::vector<Eigen::Vector2d>& extra_obstacles) {
  relaxed_path_ = false;
  std::optional<GridPath> plan =
      PlanPath(map, pose_->translation(), target_->point, options_.planner);
  if (plan) {
    plan->points = SmoothPath(map, plan->points, options_.smoother);
    return plan;
  }
  if (!(options_.relaxed_clearance_m > 0.0)) return plan;
  const CostMap relaxed_map = BuildCostMap(
      map_, WithRelaxedClearance(options_.cost_map, options_.relaxed_clearance_m), extra_obstacles);
  plan = PlanPath(relaxed_map, pose_->translation(), target_->point, options_.planner);
  if (!plan) return plan;
  plan->points = SmoothPath(relaxed_map, plan->points, options_.smoother);
  relaxed_path_ = true;
  return plan;
}

double Navigator::RemainingPathLength() const {
  if (path_.empty() || !pose_) return 0.0;
  const Eigen::Vector2d position = pose_->translation();
  // Project onto the nearest segment, then add the rest of the path.
  size_t best_segment = 0;
  double best_t = 0.0;
  double best_sq = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path_.size(); ++i) {
    const Eigen::Vector2d d = path_[i + 1] - path_[i];
    const double len_sq = d.squaredNorm();
    const double t =
        len_sq > 0.0 ? std::clamp((position - path_[i]).dot(d) / len_sq, 0.0, 1.0) : 0.0;
    const double sq = (path_[i] + t * d - position).squaredNorm();
    if (sq < best_sq) {
      best_sq = sq;
      best_segment = i;
      best_t = t;
    }
  }
  if (path_.size() == 1) return (path_.front() - position).norm();
  const Eigen::Vector2d projection =
      path_[best_segment] + best_t * (path_[best_segment + 1] - path_[best_segment]);
  double length = std::sqrt(best_sq) + (path_[best_segment + 1] - projection).norm();
  for (size_t i = best_segment + 1; i + 1 < path_.size(); ++i) {
    length += (path_[i + 1] - path_[i]).norm();
  }
  return length;
}

void Navigator::FillStatus(NavState state, const std::string& detail, NavStatus* status) const {
  status->state = state;
  status->detail = detail;
  status->mapkno = mapkno_;
  status->dtrav = dtrav_;
  status->has_target = target_.has_value();
  status->target_id = last_target_id_;
  status->target = last_target_point_;
  status->outcome = outcome_;
  status->drest = target_ ? (path_.empty() && pose_ ? (target_->point - pose_->translation()).norm()
                                                    : RemainingPathLength())
                          : 0.0;
}

bool Navigator::InputsMissing(double time_s, NavStatus* status) const {
  const bool had_inputs = pose_.has_value() && has_scan_;
  if (!had_inputs || !has_map_) {
    FillStatus(NavState::kPause,
               !pose_       ? "waiting for pose"
               : !has_scan_ ? "waiting for scan"
                            : "waiting for map",
               status);
    return true;
  }
  if (time_s - last_pose_time_s_ > options_.input_timeout_s ||
      time_s - last_scan_time_s_ > options_.input_timeout_s) {
    FillStatus(
        NavState::kFailure,
        time_s - last_pose_time_s_ > options_.input_timeout_s ? "pose timeout" : "scan timeout",
        status);
    return true;
  }
  return false;
}

void Navigator::StepAtTarget(double time_s, NavOutput* out) {
  const Eigen::Vector2d position = pose_->translation();
  if (!look_around_ && ReachedWithoutMoving()) {
    look_around_ = LookAround{
        pose_->angle(), 0.0,
        time_s + 3.0 * options_.look_around_rad / std::max(options_.look_around_speed, 0.1)};
    last_look_around_position_ = position;
  }
  if (look_around_) {
    look_around_->turned_rad +=
        std::abs(NormalizeAngle(pose_->angle() - look_around_->last_heading));
    look_around_->last_heading = pose_->angle();
    if (look_around_->turned_rad < options_.look_around_rad && time_s < look_around_->deadline_s) {
      out->command.angular = options_.look_around_speed;
      FillStatus(NavState::kOperation, "looking around", &out->status);
      return;
    }
  }
  FinishTarget(TargetOutcome::kReached);
  FillStatus(NavState::kStopped, TargetOutcomeDetail(outcome_), &out->status);
}

// Replan on schedule, on a new map that the path no longer fits, and after a failure.
void Navigator::ReplanWhenDue(double time_s) {
  bool path_invalid = path_.empty();
  if (!path_invalid && map_changed_) {
    for (size_t i = 1; i < path_.size() && !path_invalid; ++i) {
      if (!SegmentIsClear(cost_map_, path_[i - 1], path_[i], 1e8f)) {
        // The start segment may begin in the lethal band; only later ones count.
        path_invalid = i > 1;
      }
    }
  }
  const bool blocked_long =
      blocked_since_s_ >= 0.0 && time_s - blocked_since_s_ >= options_.blocked_replan_s;
  const bool due = time_s - last_plan_time_s_ >= options_.replan_period_s;
  if (blocked_long) {
    // Around what blocks the way; when nothing goes around it, keep the map's plan.
    if (!Replan(time_s, true)) Replan(time_s, false);
    blocked_since_s_ = time_s;  // give the new path a chance before the next attempt
    if (++blocked_replans_ >= 2) {
      blocked_replans_ = 0;
      backup_until_s_ = time_s + options_.backup_s;
    }
  } else if ((path_invalid && plan_failures_ == 0) || due) {
    Replan(time_s, false);  // after a failure, retry only on schedule
  }
}

bool Navigator::NoProgress(double time_s) {
  const double drest = RemainingPathLength();
  if (drest < best_drest_ - options_.progress_step_m) {
    best_drest_ = drest;
    last_progress_time_s_ = time_s;
  }
  return time_s - last_progress_time_s_ > options_.progress_timeout_s;
}

// Back up while the cells behind are free in the map; then plan round what blocked us.
bool Navigator::BackingUp(double time_s, NavOutput* out) {
  if (time_s >= backup_until_s_) return false;
  const Eigen::Vector2d behind =
      *pose_ * Eigen::Vector2d(-(options_.cost_map.robot_radius_m * 0.5 + 0.1), 0.0);
  const Eigen::Vector2i cell = cost_map_.geometry.CellOf(behind);
  if (cost_map_.IsTraversable(cell.x(), cell.y())) {
    out->command.linear = -options_.backup_speed;
    FillStatus(NavState::kPause, "backing up", &out->status);
    return true;
  }
  backup_until_s_ = -1.0;
  return false;
}

bool Navigator::InClutter() const {
  const double near = options_.controller.robot_radius_m + options_.controller.safety_m;
  return std::any_of(scan_points_.begin(), scan_points_.end(),
                     [&](const Eigen::Vector2d& p) { return p.norm() < near; });
}

std::vector<Eigen::Vector2d> Navigator::UnmappedReturns() const {
  std::vector<Eigen::Vector2d> unmapped;
  for (const Eigen::Vector2d& p : scan_points_) {
    const Eigen::Vector2i cell = cost_map_.geometry.CellOf(*pose_ * p);
    if (!cost_map_.Contains(cell.x(), cell.y()) ||
        cost_map_.Clearance(cell.x(), cell.y()) > options_.mapped_return_m) {
      unmapped.push_back(p);
    }
  }
  return unmapped;
}

void Navigator::FollowPath(double time_s, NavOutput* out) {
  ControllerResult control = controller_.Compute(*pose_, path_, scan_points_);
  bool crawling = false;
  if (control.blocked && InClutter()) {
    const ControllerResult crawl = controller_.Crawl(*pose_, path_, UnmappedReturns());
    crawling = !crawl.blocked;
    if (crawling) control = crawl;
  }
  out->command = control.command;
  if (control.blocked) {
    if (blocked_since_s_ < 0.0) blocked_since_s_ = time_s;
    FillStatus(NavState::kPause, "blocked", &out->status);
  } else {
    blocked_since_s_ = -1.0;
    blocked_replans_ = 0;
    FillStatus(NavState::kOperation,
               crawling        ? "crawling out of clutter"
               : relaxed_path_ ? "following (relaxed clearance)"
                               : "following",
               &out->status);
  }
}

NavOutput Navigator::Step(double time_s) {
  NavOutput out;
  if (InputsMissing(time_s, &out.status)) return out;
  if (!target_) {
    FillStatus(NavState::kStopped, TargetOutcomeDetail(outcome_), &out.status);
    return out;
  }
  if ((target_->point - pose_->translation()).norm() <= options_.goal_tolerance_m) {
    StepAtTarget(time_s, &out);
    return out;
  }
  ReplanWhenDue(time_s);
  if (plan_failures_ >= options_.max_plan_failures) {
    FinishTarget(TargetOutcome::kGaveUpNoPath);
    FillStatus(NavState::kStopped, TargetOutcomeDetail(outcome_), &out.status);
    return out;
  }
  if (path_.empty()) {
    FillStatus(NavState::kPause, "planning failed, retrying", &out.status);
    return out;
  }
  // Give up when no progress is made.
  if (NoProgress(time_s)) {
    FinishTarget(TargetOutcome::kGaveUpNoProgress);
    FillStatus(NavState::kStopped, TargetOutcomeDetail(outcome_), &out.status);
    return out;
  }
  if (!BackingUp(time_s, &out)) FollowPath(time_s, &out);
  return out;
}

}  // namespace mrslam::nav
