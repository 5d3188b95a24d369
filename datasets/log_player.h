#ifndef MRSLAM_DATASETS_LOG_PLAYER_H_
#define MRSLAM_DATASETS_LOG_PLAYER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/log_team.h"
#include "sim/world/sensor_data.h"

namespace mrslam {
namespace datasets {

struct LogPlayerOptions {
  // Sim seconds the run goes on after the last scan of every stretch, so that the SLAM
  // publishes its last map and the merger gets to merge it.
  double settle_time_s = 20.0;
};

// Reads the scenario's `logplay:` section (settle_time), refusing unknown keys. Throws
// InputError "FILE: key 'logplay.K': ...".
LogPlayerOptions ReadLogPlayerOptions(const YAML::Node& section, const std::string& file);

// Plays log robots on the run's clock: at each robot's scan time (its start delay plus the
// time since its stretch's first scan) it gives the robot's odometry, reference pose (as
// ground truth) and scan, as the simulator gives its robots'. No LCM here.
class LogPlayer {
 public:
  LogPlayer(std::vector<LogRobot> team, const LogPlayerOptions& options);

  // Appends everything stamped in (last call's utime, utime] to output, by time then robot.
  void AdvanceTo(int64_t utime, sim::SensorOutput* output);
  // Every stretch has been played and the settle time has passed.
  bool Finished(int64_t utime) const { return utime >= end_utime_; }
  int64_t end_utime() const { return end_utime_; }

  int num_robots() const { return static_cast<int>(team_.size()); }
  const LogRobot& robot(int i) const { return team_[i]; }
  // Scans of robot i given out so far.
  size_t played(int i) const { return next_[i]; }
  // Distance along the reference trajectory of robot i so far (m).
  double distance(int i) const { return distance_[i]; }
  // The last reference pose given out for robot i (its start before the first scan).
  Rigid2 last_pose(int i) const;

 private:
  int64_t ScanUtime(int robot, size_t scan) const;
  void Emit(int robot, size_t scan, sim::SensorOutput* output);

  std::vector<LogRobot> team_;
  std::vector<size_t> next_;
  std::vector<double> distance_;
  int64_t end_utime_ = 0;
};

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_LOG_PLAYER_H_
