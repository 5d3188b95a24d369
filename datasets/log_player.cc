#include "datasets/log_player.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "common/options_section.h"

namespace mrslam {
namespace datasets {

LogPlayerOptions ReadLogPlayerOptions(const YAML::Node& section, const std::string& file) {
  LogPlayerOptions options;
  Section s(file, "logplay", section);
  s.Optional("settle_time", &options.settle_time_s, "a number of seconds");
  s.RejectUnknownKeys();
  CheckNonNegative(s, "settle_time", options.settle_time_s);
  return options;
}

LogPlayer::LogPlayer(std::vector<LogRobot> team, const LogPlayerOptions& options)
    : team_(std::move(team)), next_(team_.size(), 0), distance_(team_.size(), 0.0) {
  int64_t last = 0;
  for (int i = 0; i < num_robots(); ++i) {
    if (!team_[i].scans.empty()) last = std::max(last, ScanUtime(i, team_[i].scans.size() - 1));
  }
  end_utime_ = last + static_cast<int64_t>(std::llround(options.settle_time_s * 1e6));
}

int64_t LogPlayer::ScanUtime(int robot, size_t scan) const {
  const LogRobot& r = team_[robot];
  const double t = r.start_delay_s + (r.scans[scan].time - r.scans.front().time);
  return static_cast<int64_t>(std::llround(t * 1e6));
}

Rigid2 LogPlayer::last_pose(int i) const {
  const LogRobot& r = team_[i];
  return r.scans[next_[i] == 0 ? 0 : next_[i] - 1].reference_pose;
}

void LogPlayer::AdvanceTo(int64_t utime, sim::SensorOutput* output) {
  // (time, robot, scan) of every scan now due, so that the output is ordered as the sim's.
  std::vector<std::tuple<int64_t, int, size_t>> due;
  for (int i = 0; i < num_robots(); ++i) {
    for (size_t k = next_[i]; k < team_[i].scans.size() && ScanUtime(i, k) <= utime; ++k) {
      due.emplace_back(ScanUtime(i, k), i, k);
    }
  }
  std::sort(due.begin(), due.end());
  for (const auto& [t, robot, scan] : due) Emit(robot, scan, output);
}

void LogPlayer::Emit(int robot, size_t scan, sim::SensorOutput* output) {
  const LogRobot& r = team_[robot];
  const int64_t utime = ScanUtime(robot, scan);
  const LogScan& s = r.scans[scan];
  double linear = 0.0, angular = 0.0;
  if (scan > 0) {
    const Rigid2 step = r.scans[scan - 1].reference_pose.inverse() * s.reference_pose;
    const double dt = (utime - ScanUtime(robot, scan - 1)) * 1e-6;
    distance_[robot] += step.translation().norm();
    if (dt > 0.0) {
      linear = step.x() / dt;
      angular = step.angle() / dt;
    }
  }
  sim::OdometryReading odom;
  odom.robot = robot;
  odom.utime = utime;
  odom.time_s = utime * 1e-6;
  odom.pose = r.odometry[scan];
  odom.linear_velocity = linear;
  odom.angular_velocity = angular;
  output->odometry.push_back(odom);
  sim::GroundTruth truth;
  truth.robot = robot;
  truth.utime = utime;
  truth.time_s = odom.time_s;
  truth.pose = s.reference_pose;
  truth.linear_velocity = linear;
  truth.angular_velocity = angular;
  output->ground_truth.push_back(truth);
  sim::LaserScan laser;
  laser.robot = robot;
  laser.utime = utime;
  laser.time_s = odom.time_s;
  laser.angle_min = s.scan.angle_min;
  laser.angle_increment = s.scan.angle_increment;
  laser.range_min = s.scan.range_min;
  laser.range_max = s.scan.range_max;
  laser.ranges = s.scan.ranges;
  output->scans.push_back(std::move(laser));
  next_[robot] = scan + 1;
}

}  // namespace datasets
}  // namespace mrslam
