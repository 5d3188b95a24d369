#ifndef MRSLAM_LAUNCHER_SLAM_COMMAND_H_
#define MRSLAM_LAUNCHER_SLAM_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace mrslam::launcher {

struct SlamArgs {
  std::string log_path;
  double from = 0.0;  // s since the log's first scan
  double to = -1.0;   // < 0: to the end
  uint64_t seed = 1;
  std::vector<double> odometry_noise = {0.03, 0.03, 0.05};  // x, y, theta fractions
  std::string out_dir;                                      // empty: write nothing
  std::string slam_options_path;  // a YAML file's `slam:` section; empty: the defaults
  bool json = false;
};

void AddSlamOptions(CLI::App* command, SlamArgs* args);
// `mrslam slam LOG`: the per-robot SLAM offline on a CARMEN log, scored against the log's
// reference trajectory. Exit codes: 0 done, 1 an output could not be written, 2 bad input.
int RunSlamCommand(const SlamArgs& args);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_SLAM_COMMAND_H_
