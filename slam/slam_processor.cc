#include "slam/slam_processor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrslam {
namespace slam {
namespace {

Rigid2 Interpolate(const OdometryReading& a, const OdometryReading& b, double time) {
  const double span = b.time - a.time;
  const double f = span > 0.0 ? std::clamp((time - a.time) / span, 0.0, 1.0) : 1.0;
  const Eigen::Vector2d t =
      a.pose.translation() + f * (b.pose.translation() - a.pose.translation());
  return Rigid2(t, a.pose.angle() + f * NormalizeAngle(b.pose.angle() - a.pose.angle()));
}

Eigen::Matrix3d CovarianceFromOdometry(const Rigid2& delta) {
  // Stage's default odom_error, as a loose stand-in when no match is possible.
  const double t = 0.03 * delta.translation().norm() + 0.01;
  const double a = 0.05 * std::abs(delta.angle()) + 0.01;
  return Eigen::Vector3d(t * t, t * t, a * a).asDiagonal();
}

// R * covariance * R^T for a covariance over (x, y, theta), with R the rotation by `angle`
// on (x, y): the same uncertainty expressed in a frame turned by -angle.
Eigen::Matrix3d RotateCovariance(const Eigen::Matrix3d& covariance, double angle) {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(angle).toRotationMatrix();
  return rotation * covariance * rotation.transpose();
}

// The matcher's prior from odometry: its standard deviations grow with the motion, scaled
// by the scan residual's variance so that the two terms weigh alike.
Eigen::Vector3d OdometryPriorInformation(const SlamOptions& options, const Rigid2& delta) {
  const double t = options.odometry_min_translation_stddev +
                   options.odometry_translation_fraction * delta.translation().norm();
  const double a = options.odometry_min_rotation_stddev +
                   options.odometry_rotation_fraction * std::abs(delta.angle());
  return options.scan_residual_variance *
         Eigen::Vector3d(1.0 / (t * t), 1.0 / (t * t), 1.0 / (a * a));
}

// A match that moved the prediction beyond the limits is likelier a wrong local minimum than
// the odometry being that far off.
bool IsImplausibleMatch(const SlamOptions& options, const Rigid2& predicted,
                        const Rigid2& matched) {
  const Rigid2 correction = predicted.inverse() * matched;
  return correction.translation().norm() > options.max_correction_distance ||
         std::abs(correction.angle()) > options.max_correction_angle ||
         !matched.translation().allFinite();
}

}  // namespace

double SlamProcessor::ScaleEstimate::value() const {
  return std::clamp(matched_times_odometry / odometry_squared, 1.0 / max_deviation, max_deviation);
}

Eigen::Vector2d SlamProcessor::odometry_scale() const {
  if (!options_.calibrate_odometry) return Eigen::Vector2d::Ones();
  return Eigen::Vector2d(translation_scale_.value(), rotation_scale_.value());
}

SlamProcessor::SlamProcessor(const SlamOptions& options)
    : options_(options),
      map_(options.map),
      matcher_(options.matcher),
      loop_closer_(options.loop_closure, options.matcher),
      graph_(options.pose_graph),
      scan_to_scan_(options.local_constraints.matcher),
      line_smoother_(options.line_smoother),
      line_landmarks_(options.line_landmarks),
      translation_scale_{options.calibration_prior_m * options.calibration_prior_m,
                         options.calibration_prior_m * options.calibration_prior_m,
                         options.calibration_max_scale},
      rotation_scale_{options.calibration_prior_rad * options.calibration_prior_rad,
                      options.calibration_prior_rad * options.calibration_prior_rad,
                      options.calibration_max_scale},
      loop_submap_(options.map) {
  if (options.map.num_levels < 3) {
    throw std::invalid_argument("SlamOptions: map.num_levels must be at least 3");
  }
  if (!(options.calibration_prior_m > 0.0) || !(options.calibration_prior_rad > 0.0) ||
      !(options.calibration_max_scale >= 1.0)) {
    throw std::invalid_argument(
        "SlamOptions: calibration priors must be > 0 and calibration_max_scale >= 1");
  }
  if (options.optimization_window_nodes < 0 || options.full_optimization_interval < 1) {
    throw std::invalid_argument(
        "SlamOptions: optimization_window_nodes must be >= 0 and full_optimization_interval "
        ">= 1");
  }
  hits_robot_.reserve(1024);
  no_return_robot_.reserve(1024);
  hits_map_.reserve(1024);
  miss_ends_map_.reserve(1024);
  no_return_map_.reserve(1024);
}

void SlamProcessor::AddOdometry(const OdometryReading& reading) {
  if (!std::isfinite(reading.time) || !reading.pose.translation().allFinite() ||
      !std::isfinite(reading.pose.angle())) {
    return;
  }
  if (!odometry_.empty() && reading.time < odometry_.back().time) return;  // out of order
  odometry_.push_back(reading);
  while (odometry_.size() > 2 &&
         odometry_.front().time < reading.time - options_.odometry_buffer_seconds) {
    odometry_.pop_front();
  }
}

bool SlamProcessor::OdometryAt(double time, Rigid2* pose) const {
  if (odometry_.empty()) return false;
  if (time <= odometry_.front().time) {
    *pose = odometry_.front().pose;
    return true;
  }
  if (time >= odometry_.back().time) {
    *pose = odometry_.back().pose;
    return true;
  }
  const auto after =
      std::lower_bound(odometry_.begin(), odometry_.end(), time,
                       [](const OdometryReading& reading, double t) { return reading.time < t; });
  *pose = Interpolate(*(after - 1), *after, time);
  return true;
}

bool SlamProcessor::ExtractBeams(const LaserScan& scan) {
  hits_robot_.clear();
  no_return_robot_.clear();
  const size_t n = scan.ranges.size();
  if (n == 0 || n > 100000 || !std::isfinite(scan.angle_min) ||
      !std::isfinite(scan.angle_increment) || !std::isfinite(scan.range_max) ||
      !std::isfinite(scan.range_min) || !(scan.range_max > 0.0f) ||
      !(scan.range_min < scan.range_max)) {
    return false;
  }
  directions_.Update(scan);
  const float clear =
      static_cast<float>(std::min<double>(options_.no_return_clear_distance, scan.range_max));
  MarkForegroundClusters(scan);
  // Foreground clusters stay as they are: they are dropped below.
  const bool smooth = options_.line_smoother.enabled;
  if (smooth)
    counters_.smoothed_beams += line_smoother_.Smooth(scan, dropped_, &ranges_).smoothed_beams;
  const std::vector<float>& ranges = smooth ? ranges_ : scan.ranges;
  for (size_t i = 0; i < n; ++i) {
    if (dropped_[i]) continue;
    const float r = ranges[i];
    // In float, as the points always were: the benchmarks' figures depend on every bit.
    const float c = static_cast<float>(directions_.Cos(i));
    const float s = static_cast<float>(directions_.Sin(i));
    if (IsReturn(scan, r)) {
      hits_robot_.emplace_back(r * c, r * s);
    } else if (IsNoReturn(scan, r)) {
      no_return_robot_.emplace_back(clear * c, clear * s);
    }  // NaN, inf, too close: no use
  }
  return static_cast<int>(hits_robot_.size()) >= options_.min_valid_returns;
}

void SlamProcessor::MarkForegroundClusters(const LaserScan& scan) {
  const size_t n = scan.ranges.size();
  dropped_.assign(n, 0);
  if (!(options_.max_foreground_cluster_width > 0.0)) return;
  const double jump = options_.foreground_cluster_jump;
  auto is_hit = [&](size_t i) { return IsReturn(scan, scan.ranges[i]); };
  // Range of beam i for the neighbour test: no return is infinitely far.
  auto far_range = [&](size_t i) {
    const float r = scan.ranges[i];
    if (IsNoReturn(scan, r)) return 1e9;
    return is_hit(i) ? static_cast<double>(r) : -1.0;  // NaN / too close: unknown
  };
  size_t a = 0;
  while (a < n) {
    if (!is_hit(a)) {
      ++a;
      continue;
    }
    size_t b = a;
    while (b + 1 < n && is_hit(b + 1) && std::abs(scan.ranges[b + 1] - scan.ranges[b]) < jump) {
      ++b;
    }
    // Beams a..b form a run; at the scan's ends we cannot tell, so keep it.
    if (a > 0 && b + 1 < n) {
      const double ra = scan.ranges[a], rb = scan.ranges[b];
      const bool in_front = far_range(a - 1) > ra + jump && far_range(b + 1) > rb + jump;
      const double angle_a = scan.angle_min + static_cast<double>(a) * scan.angle_increment;
      const double angle_b = scan.angle_min + static_cast<double>(b) * scan.angle_increment;
      const double width = std::hypot(rb * std::cos(angle_b) - ra * std::cos(angle_a),
                                      rb * std::sin(angle_b) - ra * std::sin(angle_a));
      if (in_front && width < options_.max_foreground_cluster_width) {
        for (size_t i = a; i <= b; ++i) dropped_[i] = 1;
        counters_.foreground_beams += static_cast<int64_t>(b - a + 1);
      }
    }
    a = b + 1;
  }
}

void SlamProcessor::InsertIntoMap(Rigid2 pose) {
  InsertBeams(hits_robot_, no_return_robot_, pose, &map_);
  last_update_pose_ = pose;
  ++counters_.map_updates;
  if (options_.loop_closure.enabled) AddNode(pose);
}

void SlamProcessor::InsertBeams(const std::vector<Eigen::Vector2d>& hits,
                                const std::vector<Eigen::Vector2d>& no_returns, const Rigid2& pose,
                                MultiResolutionMap* map) {
  BeamsToMapFrame(hits, no_returns, pose);
  map->InsertScan(pose.translation(), hits_map_, miss_ends_map_, no_return_map_);
}

void SlamProcessor::RebuildFromNodes(int first, int last, const std::vector<Rigid2>& poses,
                                     MultiResolutionMap* map) {
  rebuild_bounds_.clear();
  for (int i = first; i <= last; ++i) {
    BeamsToMapFrame(node_scans_[i].hits, node_scans_[i].no_returns, poses[i]);
    rebuild_bounds_.push_back(
        MultiResolutionMap::BoundsOf(poses[i].translation(), hits_map_, no_return_map_));
  }
  map->ResetFor(rebuild_bounds_);
  for (int i = first; i <= last; ++i) {
    InsertBeams(node_scans_[i].hits, node_scans_[i].no_returns, poses[i], map);
  }
}

void SlamProcessor::BeamsToMapFrame(const std::vector<Eigen::Vector2d>& hits,
                                    const std::vector<Eigen::Vector2d>& no_returns,
                                    const Rigid2& pose) {
  hits_map_.clear();
  miss_ends_map_.clear();
  no_return_map_.clear();
  const PointTransform to_map(pose);
  for (const Eigen::Vector2d& p : hits) {
    const double range = p.norm();
    if (range > options_.max_insert_range) {
      no_return_map_.push_back(to_map(p * (options_.max_insert_range / range)));
      continue;
    }
    hits_map_.push_back(to_map(p));
    const double margin = options_.miss_margin_constant + options_.miss_margin_fraction * range;
    const double shortened = std::max(0.0, range - margin) / std::max(range, 1e-9);
    miss_ends_map_.push_back(to_map(shortened * p));
  }
  for (const Eigen::Vector2d& p : no_returns) no_return_map_.push_back(to_map(p));
}

void SlamProcessor::AddNode(const Rigid2& pose) {
  node_scans_.push_back({hits_robot_, no_return_robot_});
  if (options_.local_constraints.enabled)
    prepared_scans_.push_back(scan_to_scan_.Prepare(hits_robot_));
  const int node = graph_.num_nodes();
  ++counters_.nodes;
  if (node == 0) {
    graph_.AddNode(pose);
    map_node_poses_.push_back(pose);
    ObserveLines(node);
    return;
  }
  PoseConstraint sequential;
  sequential.from = node - 1;
  sequential.to = node;
  sequential.relative = map_node_poses_[node - 1].inverse() * pose;
  // The graph may have moved the previous node since the map last had it.
  graph_.AddNode(graph_.pose(node - 1) * sequential.relative);
  map_node_poses_.push_back(pose);
  const double d = sequential.relative.translation().norm();
  const double t = options_.node_translation_stddev + options_.node_translation_fraction * d;
  const double a = options_.node_rotation_stddev +
                   options_.node_rotation_fraction * std::abs(sequential.relative.angle()) +
                   options_.node_rotation_per_metre * d;
  sequential.information =
      Eigen::Vector3d(1.0 / (t * t), 1.0 / (t * t), 1.0 / (a * a)).asDiagonal();
  graph_.AddConstraint(sequential);
  // The oldest node that a new term ties this one to, directly or through a wall.
  int oldest_tied = node;
  const bool lines =
      ObserveLines(node, options_.optimization_window_nodes > 0 ? &oldest_tied : nullptr);
  const int oldest_local = options_.local_constraints.enabled ? AddLocalConstraints(node) : node;
  const bool local = oldest_local < node;
  oldest_tied = std::min(oldest_tied, oldest_local);
  const bool closed = node % options_.loop_closure.every_n_nodes == 0 && TryLoopClosure(node);
  const int first_free = FirstFreeNode(closed, oldest_tied);
  // A whole-graph optimisation is due even without a new term: the windows before it left
  // the older nodes where they were.
  const bool whole_due = options_.optimization_window_nodes > 0 && first_free == 1;
  if (local || closed || lines || whole_due) OptimizeAndRebuild(first_free);
}

int SlamProcessor::FirstFreeNode(bool closed, int oldest_tied) const {
  const int window = options_.optimization_window_nodes;
  const int newest = graph_.num_nodes() - 1;
  if (window <= 0 || closed || newest % options_.full_optimization_interval == 0) return 1;
  const int first = std::max(1, newest - window + 1);
  // A new term to a held node is a loop closure in effect: the window would absorb all of it.
  return oldest_tied < first ? 1 : first;
}

bool SlamProcessor::ObserveLines(int node, int* oldest_observer) {
  if (!options_.line_landmarks.enabled || !options_.line_smoother.enabled) return false;
  const size_t first_new = graph_.line_observations().size();
  const int continued = line_landmarks_.Observe(node, line_smoother_.segments(), &graph_);
  if (oldest_observer) {
    const std::vector<LineObservation>& observations = graph_.line_observations();
    std::vector<char> seen(graph_.num_lines(), 0);
    for (size_t k = first_new; k < observations.size(); ++k) seen[observations[k].line] = 1;
    for (size_t k = 0; k < first_new; ++k) {
      if (seen[observations[k].line])
        *oldest_observer = std::min(*oldest_observer, observations[k].node);
    }
  }
  counters_.line_observations = static_cast<int64_t>(graph_.line_observations().size());
  counters_.lines = graph_.num_lines();
  return continued > 0;
}

int SlamProcessor::AddLocalConstraints(int node) {
  const LocalConstraintOptions& o = options_.local_constraints;
  const Rigid2& at = graph_.pose(node);
  const std::vector<int> candidates =
      NodesNear(at.translation(), o.search_radius, node - o.min_node_gap);
  if (candidates.empty() || o.max_per_node <= 0) return node;
  // Spread over the candidates' ages: the oldest ties the node closest to the map origin.
  std::vector<int> chosen;
  const int count = static_cast<int>(candidates.size());
  if (count <= o.max_per_node) {
    chosen = candidates;
  } else {
    for (int k = 0; k < o.max_per_node; ++k) {
      const int index = o.max_per_node == 1 ? 0 : k * (count - 1) / (o.max_per_node - 1);
      if (chosen.empty() || chosen.back() != candidates[index]) chosen.push_back(candidates[index]);
    }
  }
  int oldest = node;
  for (const int other : chosen) {
    ++counters_.local_matches;
    const Rigid2 initial = graph_.pose(other).inverse() * at;
    const std::optional<ScanToScanMatch> match =
        scan_to_scan_.Match(prepared_scans_[other], prepared_scans_[node], initial);
    if (!match) continue;
    PoseConstraint constraint;
    constraint.from = other;
    constraint.to = node;
    constraint.relative = match->relative;
    constraint.robust = true;
    // The match's covariance is in the older node's frame; the error is in the new node's.
    constraint.information =
        o.information_scale *
        RotateCovariance(match->covariance, -match->relative.angle()).inverse();
    if (!constraint.information.allFinite()) continue;
    graph_.AddConstraint(constraint);
    ++counters_.local_constraints;
    oldest = std::min(oldest, other);
  }
  return oldest;
}

void SlamProcessor::AdaptLoopCloserToScanSpacing() {
  if (!options_.adapt_to_scan_spacing) return;
  const double ratio = scan_spacing_.RatioTo(options_.map_update_distance);
  if (ratio == loop_spacing_ratio_) return;
  loop_closer_ =
      LoopCloser(LoopClosureForScanSpacing(options_.loop_closure, ratio), options_.matcher);
  loop_spacing_ratio_ = ratio;
}

bool SlamProcessor::TryLoopClosure(int node) {
  AdaptLoopCloserToScanSpacing();
  const LoopClosureOptions& o = loop_closer_.options();
  const int newest_candidate = node - o.min_node_gap;
  if (newest_candidate < 0) return false;
  // Metres of travel from each older node to this one, through the nodes between.
  std::vector<double> path(node + 1, 0.0);
  for (int i = node - 1; i >= 0; --i) {
    path[i] =
        path[i + 1] + (graph_.pose(i + 1).translation() - graph_.pose(i).translation()).norm();
  }
  double closest_distance = 0.0;
  const int closest = ClosestLoopCandidate(node, path, &closest_distance);
  if (closest < 0) return false;
  ++counters_.loop_searches;
  const int last = std::min(newest_candidate, closest + o.submap_half_width);
  RebuildFromNodes(std::max(0, closest - o.submap_half_width), last, graph_.poses(), &loop_submap_);
  const std::optional<LoopMatch> match =
      loop_closer_.Match(loop_submap_, node_scans_[node].hits, graph_.pose(node), path[closest],
                         closest_distance <= o.search_radius);
  if (!match) return false;
  PoseConstraint loop;
  loop.from = closest;
  loop.to = node;
  loop.relative = graph_.pose(closest).inverse() * match->pose;
  loop.robust = true;
  // The constraint's error is in the frame of the matched pose: rotate the covariance there.
  loop.information =
      o.information_scale * RotateCovariance(match->covariance, -match->pose.angle()).inverse();
  graph_.AddConstraint(loop);
  ++counters_.loop_closures;
  return true;
}

int SlamProcessor::ClosestLoopCandidate(int node, const std::vector<double>& path,
                                        double* distance_out) const {
  const LoopClosureOptions& o = loop_closer_.options();
  const Eigen::Vector2d at = graph_.pose(node).translation();
  const double base_window = loop_closer_.WindowAfter(0.0).linear;
  int closest = -1;
  double closest_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= node - o.min_node_gap; ++i) {
    const double distance = (graph_.pose(i).translation() - at).norm();
    // The radius widens as the window does: the drift moves where the old scans appear.
    const double radius = o.search_radius + loop_closer_.WindowAfter(path[i]).linear - base_window;
    if (distance < radius && distance < closest_distance) {
      closest = i;
      closest_distance = distance;
    }
  }
  *distance_out = closest_distance;
  return closest;
}

void SlamProcessor::OptimizeAndRebuild(int first_free_node) {
  graph_.Optimize(first_free_node);
  // Against the poses the map was built with, so that small moves cannot add up unseen.
  bool moved = false, urgent = false;
  for (size_t i = 0; i < map_node_poses_.size() && !urgent; ++i) {
    const Rigid2 change = map_node_poses_[i].inverse() * graph_.pose(static_cast<int>(i));
    const double distance = change.translation().norm();
    const double angle = std::abs(change.angle());
    moved =
        moved || distance > options_.rebuild_min_translation || angle > options_.rebuild_min_angle;
    urgent =
        distance > options_.rebuild_urgent_translation || angle > options_.rebuild_urgent_angle;
  }
  const int newest = graph_.num_nodes() - 1;
  if (!moved || (!urgent && newest - last_rebuild_node_ < options_.rebuild_min_node_interval)) {
    return;
  }
  ++counters_.map_rebuilds;
  last_rebuild_node_ = newest;
  RebuildFromNodes(0, graph_.num_nodes() - 1, graph_.poses(), &map_);
  // The front end's frame moves with the newest node, which is where the robot is now.
  const Rigid2 correction = NewestNodeCorrection();
  pose_.pose = correction * pose_.pose;
  last_update_pose_ = correction * last_update_pose_;
  map_node_poses_ = graph_.poses();
}

Rigid2 SlamProcessor::NewestNodeCorrection() const {
  if (map_node_poses_.empty()) return Rigid2::Identity();
  return graph_.poses().back() * map_node_poses_.back().inverse();
}

std::vector<int> SlamProcessor::NodesNear(const Eigen::Vector2d& at, double radius,
                                          int newest) const {
  std::vector<int> near;
  for (int i = 0; i <= newest; ++i) {
    if ((graph_.pose(i).translation() - at).norm() <= radius) near.push_back(i);
  }
  return near;
}

ScanOutcome SlamProcessor::AddScan(const LaserScan& scan) {
  const ScanOutcome outcome = ProcessScan(scan);
  const Rigid2 correction = NewestNodeCorrection();
  published_ = pose_;
  published_.pose = correction * pose_.pose;
  published_.covariance = RotateCovariance(pose_.covariance, correction.angle());
  return outcome;
}

void SlamProcessor::InsertScanAt(const LaserScan& scan, const Rigid2& pose) {
  ++counters_.scans;
  if (!ExtractBeams(scan)) {
    ++counters_.degenerate;
    return;
  }
  InsertBeams(hits_robot_, no_return_robot_, pose, &map_);
  ++counters_.map_updates;
}

// One piece over 60 lines: each outcome's early return needs the prediction and the delta
// computed at its top, and the odometry calibration updates private state.
ScanOutcome SlamProcessor::ProcessScan(const LaserScan& scan) {
  ++counters_.scans;
  Rigid2 odometry;
  const bool have_odometry = OdometryAt(scan.time, &odometry);
  if (!have_odometry) ++counters_.without_odometry;
  // Prediction: the last pose moved by the odometry delta since the last scan.
  Rigid2 delta;
  if (have_odometry && have_last_odometry_) {
    delta = last_odometry_.inverse() * odometry;
    scan_spacing_.Add(delta.translation().norm());
  }
  const Rigid2 raw_delta = delta;
  if (options_.calibrate_odometry) {
    delta = Rigid2(translation_scale_.value() * delta.translation(),
                   rotation_scale_.value() * delta.angle());
  }
  const Rigid2 predicted = pose_.pose * delta;
  const Rigid2 previous_pose = pose_.pose;
  if (have_odometry) {
    last_odometry_ = odometry;
    have_last_odometry_ = true;
  }

  if (!ExtractBeams(scan)) {
    ++counters_.degenerate;
    if (started_) {
      pose_.pose = predicted;
      pose_.covariance += CovarianceFromOdometry(delta);
    }
    pose_.time = scan.time;
    return ScanOutcome::kDegenerate;
  }

  pose_.time = scan.time;
  if (!started_) {
    started_ = true;
    pose_.pose = Rigid2::Identity();
    pose_.covariance.setZero();
    InsertIntoMap(pose_.pose);
    return ScanOutcome::kFirstScan;
  }

  Eigen::Vector3d prior_information = Eigen::Vector3d::Zero();
  if (have_odometry) prior_information = OdometryPriorInformation(options_, delta);
  const ScanMatchResult match =
      matcher_.Match(map_, hits_robot_, predicted, predicted, prior_information);
  ++counters_.matched;
  if (IsImplausibleMatch(options_, predicted, match.pose)) {
    ++counters_.rejected_matches;
    pose_.pose = predicted;
    pose_.covariance += CovarianceFromOdometry(delta);
    return ScanOutcome::kRejected;
  }
  pose_.pose = match.pose;
  pose_.covariance = match.covariance;
  if (have_odometry && options_.calibrate_odometry) {
    const Rigid2 matched = previous_pose.inverse() * match.pose;
    translation_scale_.Add(matched.translation().dot(raw_delta.translation()),
                           raw_delta.translation().squaredNorm());
    rotation_scale_.Add(matched.angle() * raw_delta.angle(), raw_delta.angle() * raw_delta.angle());
  }

  const Rigid2 moved = last_update_pose_.inverse() * pose_.pose;
  if (moved.translation().norm() >= options_.map_update_distance ||
      std::abs(moved.angle()) >= options_.map_update_angle) {
    InsertIntoMap(pose_.pose);
  }
  return ScanOutcome::kMatched;
}

SlamState SlamProcessor::State() const {
  SlamState state;
  state.graph_poses = graph_.poses();
  state.constraints = graph_.constraints();
  for (int i = 0; i < graph_.num_lines(); ++i) state.lines.push_back(graph_.line(i));
  state.line_observations = graph_.line_observations();
  state.line_extents = line_landmarks_.extents();
  state.node_scans = node_scans_;
  state.map_node_poses = map_node_poses_;
  state.last_rebuild_node = last_rebuild_node_;
  state.translation_scale_sums = {translation_scale_.matched_times_odometry,
                                  translation_scale_.odometry_squared};
  state.rotation_scale_sums = {rotation_scale_.matched_times_odometry,
                               rotation_scale_.odometry_squared};
  state.odometry.assign(odometry_.begin(), odometry_.end());
  state.scan_steps = scan_spacing_.steps();
  state.pose = pose_;
  state.published = published_;
  state.started = started_;
  state.have_last_odometry = have_last_odometry_;
  state.last_odometry = last_odometry_;
  state.last_update_pose = last_update_pose_;
  state.counters = counters_;
  return state;
}

namespace {

void CheckRestorable(const SlamOptions& options, const SlamState& state) {
  const size_t nodes = state.graph_poses.size();
  if (state.node_scans.size() != nodes || state.map_node_poses.size() != nodes) {
    throw std::invalid_argument("the nodes' poses, scans and map poses differ in number");
  }
  if (state.line_extents.size() != state.lines.size()) {
    throw std::invalid_argument("the lines and their extents differ in number");
  }
  if (!options.loop_closure.enabled && nodes > 0) {
    throw std::invalid_argument("it has pose-graph nodes, but loop_closure is off");
  }
  if (state.started && nodes == 0) throw std::invalid_argument("a started map without nodes");
  if (state.last_rebuild_node < 0 || state.last_rebuild_node > static_cast<int>(nodes)) {
    throw std::invalid_argument("last_rebuild_node is not a node");
  }
  if (state.counters.nodes != static_cast<int64_t>(nodes)) {
    throw std::invalid_argument("counters.nodes differs from the number of nodes");
  }
}

}  // namespace

void SlamProcessor::Restore(const SlamState& state) {
  if (started_ || counters_.scans > 0) {
    throw std::invalid_argument("SlamProcessor::Restore: the processor has seen scans");
  }
  CheckRestorable(options_, state);
  // The graph checks each constraint and observation; build it apart so that a bad one
  // leaves this processor untouched.
  PoseGraph graph(options_.pose_graph);
  for (const Rigid2& pose : state.graph_poses) graph.AddNode(pose);
  for (const PoseConstraint& constraint : state.constraints) graph.AddConstraint(constraint);
  for (const GraphLine& line : state.lines) graph.AddLine(line);
  for (const LineObservation& observation : state.line_observations) {
    graph.AddLineObservation(observation);
  }
  graph_ = std::move(graph);
  line_landmarks_.Restore(state.line_extents);
  node_scans_ = state.node_scans;
  map_node_poses_ = state.map_node_poses;
  last_rebuild_node_ = state.last_rebuild_node;
  // The map is exactly its nodes' scans inserted, in order, where the map has them.
  RebuildFromNodes(0, static_cast<int>(node_scans_.size()) - 1, map_node_poses_, &map_);
  prepared_scans_.clear();
  for (size_t i = 0; i < node_scans_.size(); ++i) {
    if (options_.local_constraints.enabled) {
      prepared_scans_.push_back(scan_to_scan_.Prepare(node_scans_[i].hits));
    }
  }
  translation_scale_.matched_times_odometry = state.translation_scale_sums.x();
  translation_scale_.odometry_squared = state.translation_scale_sums.y();
  rotation_scale_.matched_times_odometry = state.rotation_scale_sums.x();
  rotation_scale_.odometry_squared = state.rotation_scale_sums.y();
  odometry_.assign(state.odometry.begin(), state.odometry.end());
  scan_spacing_.Restore(state.scan_steps);
  pose_ = state.pose;
  published_ = state.published;
  started_ = state.started;
  have_last_odometry_ = state.have_last_odometry;
  last_odometry_ = state.last_odometry;
  last_update_pose_ = state.last_update_pose;
  counters_ = state.counters;
}

}  // namespace slam
}  // namespace mrslam
