#include "datasets/drifting_odometry.h"

#include "sim/world/random.h"

namespace mrslam {
namespace datasets {

std::vector<Rigid2> MakeOdometry(const std::vector<LogScan>& scans, bool has_real_odometry,
                                 const DriftingOdometryOptions& options) {
  std::vector<Rigid2> odometry;
  odometry.reserve(scans.size());
  if (has_real_odometry && options.keep_real_odometry) {
    for (const LogScan& s : scans) odometry.push_back(s.odometry_pose);
    return odometry;
  }
  if (scans.empty()) return odometry;
  // Stream 1 of the seed is the odometry stream of the simulator's robot 0 (sim::World).
  sim::OdometryIntegrator integrator(options.noise, sim::MixSeed(options.seed, 1));
  const Rigid2 start = scans.front().reference_pose;
  odometry.push_back(start);
  for (size_t i = 1; i < scans.size(); ++i) {
    integrator.AddMotion(scans[i - 1].reference_pose, scans[i].reference_pose);
    odometry.push_back(start * integrator.pose());
  }
  return odometry;
}

}  // namespace datasets
}  // namespace mrslam
