#ifndef MRSLAM_SLAM_BENCH_TRAJECTORY_METRICS_H_
#define MRSLAM_SLAM_BENCH_TRAJECTORY_METRICS_H_

#include <vector>

#include "common/rigid2.h"

namespace mrslam {
namespace slam {

// The benchmark's trajectory errors, shared with the offline runs on real logs: truth[i] and
// estimate[i] are the poses of the same scan.

struct AbsoluteError {
  double rmse = 0.0;  // m
  double max = 0.0;   // m
};

// ATE of estimate, taken into the truth's frame by `align` (the benchmark aligns at the
// first pose, where both trajectories start; no best fit).
AbsoluteError AbsoluteTrajectoryError(const std::vector<Rigid2>& truth,
                                      const std::vector<Rigid2>& estimate, const Rigid2& align);

struct RelativeError {
  double translation = 0.0;  // m, mean over the pairs
  double rotation = 0.0;     // rad, mean over the pairs
  int pairs = 0;
};

// Relative pose error (Kümmerle et al. 2009) over pairs of poses `distance` metres of true
// path apart: from each pose i, the first pose j at least that far along the path.
RelativeError RelativePoseError(const std::vector<Rigid2>& truth,
                                const std::vector<Rigid2>& estimate, double distance);

// The q-quantile (0..1) of values, by the nearest rank; 0 for none.
double Percentile(std::vector<double> values, double q);

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_BENCH_TRAJECTORY_METRICS_H_
