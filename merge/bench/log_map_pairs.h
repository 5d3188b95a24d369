#ifndef MRSLAM_MERGE_BENCH_LOG_MAP_PAIRS_H_
#define MRSLAM_MERGE_BENCH_LOG_MAP_PAIRS_H_

#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"

namespace mrslam {
namespace merge {

struct LogMapPairOptions {
  int stretches = 3;  // equal stretches of each log's time, each mapped from its own start
  // Two stretches' maps form a pair when, at the true placements, this much area (m^2) is
  // known in both: the live merger's bound on maps that must merge.
  double min_shared_m2 = 10.0;
  uint64_t odometry_seed = 1;  // the offline SLAM's drifting odometry
};

// Two maps of one building made by the project's own SLAM from stretches of a real log,
// with the truth from the log's reference poses.
struct LogMapPair {
  std::string log;    // the log's name, e.g. "intel"
  std::string label;  // e.g. "log intel 1+2"
  OccupancyGrid a, b;
  Rigid2 truth;  // B's cells -> A's cells
  double shared_m2 = 0.0;
  // The two maps' residual SLAM error against the reference trajectory (the larger ATE
  // after each stretch's best rigid fit, m): how well the truth itself is known.
  double truth_uncertainty_m = 0.0;
};

// For every CARMEN log in logs_dir (sorted by name): its stretches, each run through the
// offline SLAM (`mrslam slam`'s runner) and placed in the log's frame by the rigid transform
// that best fits its trajectory to the reference, so that a stretch's heading error at its
// start does not count against the merge; then every two stretches that share enough area.
// Throws InputError on a malformed log.
std::vector<LogMapPair> MakeLogMapPairs(const std::string& logs_dir,
                                        const LogMapPairOptions& options);

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_BENCH_LOG_MAP_PAIRS_H_
