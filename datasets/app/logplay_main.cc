// mrslam-logplay: plays the log robots of a scenario on LCM in place of mrslam-sim. It owns
// the run's clock as the sim does, and publishes each robot's scans, odometry and reference
// pose (as ground truth) at the log's own times.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/errors.h"
#include "datasets/log_player.h"
#include "datasets/log_team.h"
#include "lcmio/node.h"
#include "sim/app/clock_owner.h"
#include "sim/app/clock_server.h"
#include "sim/app/sensor_publisher.h"
#include "sim/scenario/scenario.h"

namespace mrslam::datasets {
namespace {

using LogPlayArgs = sim::ClockOwnerArgs;

std::vector<std::string> RobotNames(const std::vector<LogRobot>& team) {
  std::vector<std::string> names;
  for (const auto& r : team) names.push_back(r.name);
  return names;
}

class LogPlayProcess {
 public:
  LogPlayProcess(const LogPlayArgs& args, const sim::Scenario& scenario, std::vector<LogRobot> team)
      : args_(args),
        scenario_(scenario),
        node_(sim::ClockOwnerNodeOptions(args)),
        clock_(sim::ClockOwnerClockOptions(args, scenario, "logplay"), &node_),
        publisher_(RobotNames(team), &node_),
        player_(std::move(team), ReadLogPlayerOptions(scenario.logplay, scenario.path)) {}

  int Run() {
    lcmio::InstallStopSignalHandlers();
    if (!clock_.WaitForExpected()) return Finish("interrupted", 130);
    const int64_t period_us = sim::TickPeriodUs(scenario_);
    const int64_t limit_us = sim::TimeLimitUs(args_, scenario_);
    sim::SensorOutput output;
    for (int64_t tick = 0;; ++tick) {
      utime_ = tick * period_us;
      output.clear();
      player_.AdvanceTo(utime_, &output);
      publisher_.Publish(output);
      if (!clock_.CompleteTick(tick, utime_)) return Finish("interrupted", 130);
      ticks_ = tick + 1;
      // Every stretch played (and settled): the log run has finished on its own.
      if (player_.Finished(utime_)) return Finish("finished", 0);
      if (utime_ >= limit_us) return Finish("time_limit", 0);
      if (lcmio::StopSignalReceived()) return Finish("interrupted", 130);
    }
  }

 private:
  nlohmann::json RobotSummary(int i) const {
    const LogRobot& r = player_.robot(i);
    const Rigid2 start = r.scans.front().reference_pose;
    const Rigid2 pose = player_.last_pose(i);
    return {{"name", r.name},
            {"distance_m", player_.distance(i)},
            {"collisions", 0},
            {"active", player_.played(i) > 0},
            {"scans_played", player_.played(i)},
            {"scans", r.scans.size()},
            {"start", {start.x(), start.y(), start.angle()}},
            {"final_pose", {pose.x(), pose.y(), pose.angle()}}};
  }

  // Writes the same summary as mrslam-sim's, so that the launcher's report reads it alike.
  int Finish(const std::string& reason, int code) {
    std::cerr << "logplay: run ended (" << reason << ") at t=" << utime_ * 1e-6 << " s after "
              << ticks_ << " ticks\n";
    if (args_.summary_path.empty()) return code;
    nlohmann::json summary = sim::ClockOwnerSummary(reason, utime_ * 1e-6, ticks_, clock_, node_);
    nlohmann::json robots = nlohmann::json::array();
    for (int i = 0; i < player_.num_robots(); ++i) robots.push_back(RobotSummary(i));
    summary["robots"] = robots;
    sim::WriteSummary(args_.summary_path, summary);
    return code;
  }

  LogPlayArgs args_;
  const sim::Scenario& scenario_;
  lcmio::Node node_;
  sim::ClockServer clock_;
  sim::SensorPublisher publisher_;
  LogPlayer player_;
  int64_t utime_ = 0;
  int64_t ticks_ = 0;
};

}  // namespace
}  // namespace mrslam::datasets

int main(int argc, char** argv) {
  using namespace mrslam;
  datasets::LogPlayArgs args;
  CLI::App app{"mrslam-logplay: a scenario's log robots played on LCM, in place of mrslam-sim"};
  sim::AddClockOwnerOptions("Override the scenario's seed (drifting odometry)", &app, &args);
  CLI11_PARSE(app, argc, argv);

  return sim::RunClockOwner("mrslam-logplay", [&args] {
    sim::Scenario scenario = sim::LoadScenario(args.scenario_path);
    if (!scenario.log_robots()) {
      throw InputError(args.scenario_path +
                       ": key 'robots': expected log robots ({name, log, from, to}); simulated "
                       "robots are mrslam-sim's");
    }
    if (args.seed) scenario.seed = *args.seed;
    std::vector<datasets::LogRobot> team = datasets::LoadLogTeam(scenario, scenario.seed);
    datasets::LogPlayProcess process(args, scenario, std::move(team));
    return process.Run();
  });
}
