#ifndef MRSLAM_DATASETS_DRIFTING_ODOMETRY_H_
#define MRSLAM_DATASETS_DRIFTING_ODOMETRY_H_

#include <cstdint>
#include <vector>

#include "common/rigid2.h"
#include "datasets/carmen_log.h"
#include "sim/world/odometry.h"

namespace mrslam {
namespace datasets {

// Odometry for logs whose odometry fields are the reference trajectory: the reference motion
// between consecutive scans goes through the simulator's odometry-noise model
// (sim::OdometryIntegrator: one Stage-like bias per run, a fraction of x, y and angle
// motion), so that it drifts as wheel odometry does.
struct DriftingOdometryOptions {
  // The scenario default (Stage's odom_error 0.03, 0.03, 0.05); rate_hz is not used.
  sim::OdometryNoiseOptions noise;
  uint64_t seed = 1;
  // A log with real odometry (CarmenLog::has_real_odometry) keeps it as it is.
  bool keep_real_odometry = true;
};

// Per scan, the odometry pose to publish (in the frame of the first scan's reference pose,
// so that without noise the odometry is the reference trajectory). The same seed gives the
// same bias as the simulator's first robot with that seed.
std::vector<Rigid2> MakeOdometry(const std::vector<LogScan>& scans, bool has_real_odometry,
                                 const DriftingOdometryOptions& options);

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_DRIFTING_ODOMETRY_H_
