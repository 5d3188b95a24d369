#include "datasets/offline_slam.h"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "slam/bench/route_planner.h"

namespace mrslam {
namespace datasets {
namespace {

// This thread's CPU time in ms: immune to the preemption of a loaded machine.
double ThreadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

OccupancyGrid BuildReferenceMap(const std::vector<LogScan>& scans, const slam::SlamOptions& o) {
  slam::SlamProcessor builder(o);
  for (const LogScan& s : scans) builder.InsertScanAt(s.scan, s.reference_pose);
  return builder.Map();
}

}  // namespace

OfflineSlamRun RunOfflineSlam(const std::vector<LogScan>& scans, bool has_real_odometry,
                              const OfflineSlamOptions& options) {
  OfflineSlamRun run;
  if (scans.empty()) return run;
  const std::vector<Rigid2> odometry = MakeOdometry(scans, has_real_odometry, options.odometry);
  slam::SlamProcessor slam(options.slam);
  std::vector<std::pair<int, Rigid2>> from_node;  // newest node, pose relative to it
  int first = -1;                                 // the scan that started the map
  for (size_t i = 0; i < scans.size(); ++i) {
    const double begin = ThreadCpuMs();
    slam.AddOdometry({scans[i].time, odometry[i]});
    const slam::ScanOutcome outcome = slam.AddScan(scans[i].scan);
    run.scan_ms.push_back(ThreadCpuMs() - begin);
    if (outcome == slam::ScanOutcome::kFirstScan && first < 0) first = static_cast<int>(i);
    const Rigid2 pose = slam.pose().pose;
    const int node = slam.pose_graph().num_nodes() - 1;
    from_node.emplace_back(node, node < 0 ? pose : slam.pose_graph().pose(node).inverse() * pose);
    run.times.push_back(scans[i].time);
    run.reference.push_back(scans[i].reference_pose);
    run.online_estimate.push_back(pose);
  }
  run.map_to_log = run.reference[std::max(first, 0)];
  for (size_t i = 0; i < scans.size(); ++i) {
    const auto& [node, relative] = from_node[i];
    const Rigid2 final_pose = node < 0 ? relative : slam.pose_graph().pose(node) * relative;
    run.estimate.push_back(run.map_to_log * final_pose);
    run.online_estimate[i] = run.map_to_log * run.online_estimate[i];
  }
  run.map = slam.Map();
  run.counters = slam.counters();
  run.reference_map = BuildReferenceMap(scans, options.slam);
  return run;
}

double WallAgreement(const OccupancyGrid& map, const Rigid2& map_to_reference,
                     const OccupancyGrid& reference, double tolerance) {
  // WallDistanceField takes every non-free cell for a wall, and the grid's border too: keep
  // only the occupied cells, in a grid grown by free cells beyond the tolerance.
  const int pad = static_cast<int>(std::ceil(tolerance / reference.geometry.resolution)) + 2;
  GridGeometry padded = reference.geometry;
  padded.width += 2 * pad;
  padded.height += 2 * pad;
  padded.origin -= Eigen::Vector2d::Constant(pad * padded.resolution);
  OccupancyGrid walls(padded, kCellFree);
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      if (reference.at(x, y) == kCellOccupied) walls.at(x + pad, y + pad) = kCellOccupied;
    }
  }
  const std::vector<float> distance = slam::WallDistanceField(walls);
  size_t occupied = 0, agreeing = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.at(x, y) != kCellOccupied) continue;
      ++occupied;
      const Eigen::Vector2i cell =
          walls.geometry.CellOf(map_to_reference * map.geometry.CellCenter(x, y));
      if (!walls.geometry.Contains(cell.x(), cell.y())) continue;
      agreeing += distance[walls.geometry.Index(cell.x(), cell.y())] <= tolerance;
    }
  }
  return occupied ? static_cast<double>(agreeing) / occupied : 0.0;
}

Rigid2 BestRigidFit(const std::vector<Rigid2>& estimate, const std::vector<Rigid2>& reference) {
  const size_t n = std::min(estimate.size(), reference.size());
  if (n < 2) return Rigid2();
  Eigen::Vector2d mean_e = Eigen::Vector2d::Zero(), mean_r = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < n; ++i) {
    mean_e += estimate[i].translation();
    mean_r += reference[i].translation();
  }
  mean_e /= static_cast<double>(n);
  mean_r /= static_cast<double>(n);
  double dot = 0.0, cross = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = estimate[i].translation() - mean_e;
    const Eigen::Vector2d r = reference[i].translation() - mean_r;
    dot += e.dot(r);
    cross += e.x() * r.y() - e.y() * r.x();
  }
  const double angle = std::atan2(cross, dot);
  const Eigen::Vector2d shift = mean_r - Eigen::Rotation2Dd(angle) * mean_e;
  return Rigid2(shift.x(), shift.y(), angle);
}

OfflineSlamFigures EvaluateOfflineSlam(const OfflineSlamRun& run,
                                       const OfflineSlamOptions& options) {
  OfflineSlamFigures f;
  f.scans = static_cast<int>(run.times.size());
  f.ate = slam::AbsoluteTrajectoryError(run.reference, run.estimate, Rigid2());
  f.online_ate = slam::AbsoluteTrajectoryError(run.reference, run.online_estimate, Rigid2());
  f.rpe_1m = slam::RelativePoseError(run.reference, run.estimate, 1.0);
  f.rpe_10m = slam::RelativePoseError(run.reference, run.estimate, 10.0);
  f.rpe_10m_percent = 100.0 * f.rpe_10m.translation / 10.0;
  f.ms_median = slam::Percentile(run.scan_ms, 0.5);
  f.ms_p95 = slam::Percentile(run.scan_ms, 0.95);
  f.wall_agreement =
      WallAgreement(run.map, run.map_to_log, run.reference_map, options.wall_tolerance);
  f.best_fit = BestRigidFit(run.estimate, run.reference);
  f.wall_agreement_aligned = WallAgreement(run.map, f.best_fit * run.map_to_log, run.reference_map,
                                           options.wall_tolerance);
  f.loop_closures = run.counters.loop_closures;
  f.map_updates = run.counters.map_updates;
  f.rejected = run.counters.rejected_matches;
  return f;
}

}  // namespace datasets
}  // namespace mrslam
