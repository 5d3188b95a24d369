#ifndef MRSLAM_SLAM_BENCH_LOG_CASES_H_
#define MRSLAM_SLAM_BENCH_LOG_CASES_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "slam/slam_processor.h"

namespace mrslam {
namespace slam {

// The benchmark's real-log cases: every CARMEN log in one folder, each run whole through the
// offline SLAM (`mrslam slam`'s runner) with the default odometry drift, once per seed.
struct LogCaseOptions {
  std::string logs_dir;           // *.log, *.log.gz, *.clf (and .gz) files in it, by name
  std::vector<std::string> only;  // log names to run (file names up to the first '.'); all if empty
  std::vector<uint64_t> seeds = {1};
  bool print = true;  // one table row per run on stdout
  SlamOptions slam;   // the loop search adapts itself to each log's scan spacing
};

// Runs the cases; returns one JSON object per run (OfflineFiguresJson plus name and seed).
// Throws InputError when the folder holds no log or a log is malformed.
nlohmann::json RunLogCases(const LogCaseOptions& options);

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_BENCH_LOG_CASES_H_
