#ifndef MRSLAM_DATASETS_OFFLINE_SLAM_H_
#define MRSLAM_DATASETS_OFFLINE_SLAM_H_

#include <cstdint>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "datasets/carmen_log.h"
#include "datasets/drifting_odometry.h"
#include "slam/bench/trajectory_metrics.h"
#include "slam/slam_processor.h"

namespace mrslam {
namespace datasets {

struct OfflineSlamOptions {
  slam::SlamOptions slam;  // its loop search follows the log's scan spacing itself
  DriftingOdometryOptions odometry;
  double wall_tolerance = 0.10;  // m: a SLAM wall cell this near a reference wall agrees
};

// One offline SLAM run over a log's scans, everything per scan in the log's order.
struct OfflineSlamRun {
  std::vector<double> times;
  std::vector<Rigid2> reference;  // the log's poses (its frame)
  // The trajectory as known at the end (each scan's pose relative to the newest node at its
  // time, carried by that node's final pose), taken into the log's frame at the first pose.
  std::vector<Rigid2> estimate;
  std::vector<Rigid2> online_estimate;  // as published after each scan, log frame
  OccupancyGrid map;                    // the SLAM's map, in its own frame
  Rigid2 map_to_log;                    // takes the SLAM's map frame into the log's
  OccupancyGrid reference_map;          // the scans inserted at the reference poses
  std::vector<double> scan_ms;          // CPU time of each AddOdometry + AddScan
  slam::SlamCounters counters;
};

// Runs SlamProcessor on the scans with odometry from MakeOdometry, as fast as it goes.
OfflineSlamRun RunOfflineSlam(const std::vector<LogScan>& scans, bool has_real_odometry,
                              const OfflineSlamOptions& options);

struct OfflineSlamFigures {
  int scans = 0;
  slam::AbsoluteError ate;         // final trajectory against the reference
  slam::AbsoluteError online_ate;  // the poses as published
  slam::RelativeError rpe_1m, rpe_10m;
  double rpe_10m_percent = 0.0;  // rpe_10m.translation over 10 m
  double ms_median = 0.0, ms_p95 = 0.0;
  double wall_agreement = 0.0;  // share of the SLAM map's wall cells near a reference wall
  // The same after the rigid transform that best fits the trajectory to the reference (least
  // squares over every position): a heading error of a fraction of a degree at the first
  // scan turns a good map by that much, and 50 m away its walls miss by most of a metre.
  double wall_agreement_aligned = 0.0;
  Rigid2 best_fit;  // that transform, in the log's frame: reference ~ best_fit * estimate
  int64_t loop_closures = 0, map_updates = 0, rejected = 0;
};

OfflineSlamFigures EvaluateOfflineSlam(const OfflineSlamRun& run,
                                       const OfflineSlamOptions& options);

// The rigid transform T minimising the sum of |T * estimate[i] - reference[i]|^2 over the
// positions (Umeyama's closed form in 2-D, no scale); the identity for fewer than 2 poses.
Rigid2 BestRigidFit(const std::vector<Rigid2>& estimate, const std::vector<Rigid2>& reference);

// The share of map's occupied cells whose centre, taken into the reference's frame by
// map_to_reference, lies within tolerance of an occupied cell of reference (0 without any).
double WallAgreement(const OccupancyGrid& map, const Rigid2& map_to_reference,
                     const OccupancyGrid& reference, double tolerance);

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_OFFLINE_SLAM_H_
