// mrslam-sim: the Box2D world of a scenario on LCM. It owns the clock: in lockstep (the
// default) it advances one tick only after every participant has acknowledged the last one.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <mrslam/exploration_status_t.hpp>
#include <mrslam/robot_status_t.hpp>
#include <mrslam/velocity_cmd_t.hpp>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/errors.h"
#include "lcmio/channels.h"
#include "lcmio/node.h"
#include "sim/app/clock_owner.h"
#include "sim/app/clock_server.h"
#include "sim/app/sensor_publisher.h"
#include "sim/scenario/scenario.h"
#include "sim/world/controllers.h"
#include "sim/world/world.h"

namespace mrslam::sim {
namespace {

WorldOptions WorldOptionsFrom(const Scenario& s) {
  WorldOptions o;
  o.physics_rate_hz = s.sim.physics_hz;
  o.laser.fov = s.laser.fov_deg * M_PI / 180.0;
  o.laser.angle_min = -0.5 * o.laser.fov;
  o.laser.num_beams = s.laser.beams;
  o.laser.range_min = s.laser.range_min;
  o.laser.range_max = s.laser.range_max;
  o.laser.rate_hz = s.laser.rate_hz;
  o.laser.noise = s.laser.noise;
  o.laser.sigma_constant = s.laser.noise_sigma;
  o.laser.sigma_proportional = s.laser.noise_proportional;
  o.robot.radius = s.robot.radius;
  o.robot.max_linear_velocity = s.robot.max_linear;
  o.robot.max_angular_velocity = s.robot.max_angular;
  o.robot.max_linear_acceleration = s.robot.max_linear_accel;
  o.robot.max_angular_acceleration = s.robot.max_angular_accel;
  o.odometry_noise.noise = s.odometry_noise.enabled;
  o.odometry_noise.error_x = s.odometry_noise.x;
  o.odometry_noise.error_y = s.odometry_noise.y;
  o.odometry_noise.error_angle = s.odometry_noise.theta;
  o.odometry_noise.rate_hz = s.odometry_noise.rate_hz;
  o.seed = s.seed;
  o.command_timeout_s = s.sim.command_timeout;
  o.unknown_is_wall = s.sim.unknown_is_wall;
  return o;
}

struct SimArgs : ClockOwnerArgs {
  std::string controller = "none";
};

class SimProcess {
 public:
  SimProcess(const SimArgs& args, Scenario scenario)
      : args_(args),
        scenario_(std::move(scenario)),
        world_(scenario_.floor_plan, MakeSpecs(scenario_), WorldOptionsFrom(scenario_)),
        node_(ClockOwnerNodeOptions(args)),
        clock_(ClockOwnerClockOptions(args_, scenario_, "sim"), &node_),
        publisher_(RobotNames(scenario_), &node_) {
    for (int i = 0; i < world_.num_robots(); ++i) {
      const RobotSpec& spec = world_.spec(i);
      const auto& route = scenario_.robots[i].route;
      if (!route.empty()) {
        route_followers_.emplace(i, RouteFollower(RouteFollowerOptions{}, route));
      } else if (args_.controller == "wander") {
        wanderers_.emplace(i, Wanderer(WandererOptions{}, scenario_.seed * 7919 + i));
      }
      node_.SubscribeForRobot<mrslam::velocity_cmd_t>(
          lcmio::CmdChannel(spec.name), spec.name, [this, i](const mrslam::velocity_cmd_t& cmd) {
            if (!std::isfinite(cmd.linear) || !std::isfinite(cmd.angular)) return;
            world_.SetCommandUtime(i, cmd.linear, cmd.angular, cmd.utime);
          });
    }
    node_.Subscribe<mrslam::exploration_status_t>(
        lcmio::kExplorationStatusChannel, [this](const mrslam::exploration_status_t& status) {
          if (status.finished) exploration_finished_ = true;
        });
  }

  int Run() {
    lcmio::InstallStopSignalHandlers();
    if (!clock_.WaitForExpected()) return Finish("interrupted", 130);
    const int64_t period_us = TickPeriodUs(scenario_);
    const int64_t limit_us = TimeLimitUs(args_, scenario_);
    SensorOutput output;
    for (int64_t tick = 0;; ++tick) {
      const int64_t utime = tick * period_us;
      output.clear();
      world_.AdvanceTo(utime, &output);
      publisher_.Publish(output);
      Remember(output);
      RunBuiltInControllers(output, utime);
      PublishBuiltInStatus(utime);
      if (!clock_.CompleteTick(tick, utime)) return Finish("interrupted", 130);
      ticks_ = tick + 1;
      if (exploration_finished_) return Finish("finished", 0);
      if (utime >= limit_us) return Finish("time_limit", 0);
      if (lcmio::StopSignalReceived()) return Finish("interrupted", 130);
    }
  }

 private:
  static std::vector<RobotSpec> MakeSpecs(const Scenario& s) {
    std::vector<RobotSpec> specs;
    for (const auto& r : s.robots) {
      RobotSpec spec;
      spec.name = r.name;
      spec.start = r.start;
      spec.start_delay_s = r.start_delay;
      specs.push_back(spec);
    }
    return specs;
  }
  static std::vector<std::string> RobotNames(const Scenario& s) {
    std::vector<std::string> names;
    for (const auto& r : s.robots) names.push_back(r.name);
    return names;
  }

  // The built-in controllers drive from the latest scan and true pose.
  void Remember(const SensorOutput& output) {
    for (const auto& truth : output.ground_truth) last_truth_[truth.robot] = truth.pose;
    for (const auto& scan : output.scans) last_scan_[scan.robot] = scan;
  }

  void RunBuiltInControllers(const SensorOutput&, int64_t utime) {
    for (auto& [robot, wanderer] : wanderers_) {
      const auto scan = last_scan_.find(robot);
      if (scan == last_scan_.end() || !world_.IsActive(robot)) continue;
      const VelocityCommand cmd = wanderer.Update(scan->second);
      world_.SetCommandUtime(robot, cmd.linear, cmd.angular, utime);
    }
    for (auto& [robot, follower] : route_followers_) {
      const auto truth = last_truth_.find(robot);
      if (truth == last_truth_.end() || !world_.IsActive(robot)) continue;
      const VelocityCommand cmd = follower.Update(truth->second);
      world_.SetCommandUtime(robot, cmd.linear, cmd.angular, utime);
    }
  }

  // A robot the sim drives itself (wanderer, scripted route) reports its status as its
  // navigation would, so that monitors and reports see every robot's state.
  void PublishBuiltInStatus(int64_t utime) {
    for (int i = 0; i < world_.num_robots(); ++i) {
      const bool wandering = wanderers_.count(i) > 0;
      const auto follower = route_followers_.find(i);
      if (!wandering && follower == route_followers_.end()) continue;
      mrslam::robot_status_t status{};
      status.utime = utime;
      status.robot = world_.spec(i).name;
      status.dtrav = world_.stats(i).distance_travelled;
      status.mapkno = 0.0;
      if (!world_.IsActive(i)) {
        status.state = mrslam::robot_status_t::STATE_PAUSE;
        status.detail = "waiting for its start delay";
      } else if (follower != route_followers_.end() && follower->second.done()) {
        status.state = mrslam::robot_status_t::STATE_STOPPED;
        status.detail = "route done";
      } else {
        status.state = mrslam::robot_status_t::STATE_OPERATION;
        status.detail = wandering ? "wandering (built-in)" : "following its route (built-in)";
      }
      node_.Publish(lcmio::StatusChannel(status.robot), &status);
    }
  }

  int Finish(const std::string& reason, int code) {
    const double sim_time = world_.time_s();
    std::cerr << "sim: run ended (" << reason << ") at t=" << sim_time << " s after " << ticks_
              << " ticks\n";
    if (args_.summary_path.empty()) return code;
    nlohmann::json summary = ClockOwnerSummary(reason, sim_time, ticks_, clock_, node_);
    summary["rays_cast"] = world_.rays_cast();
    nlohmann::json robots = nlohmann::json::array();
    for (int i = 0; i < world_.num_robots(); ++i) {
      const Rigid2 pose = world_.TruePose(i);
      const Rigid2& start = world_.spec(i).start;
      robots.push_back({{"name", world_.spec(i).name},
                        {"distance_m", world_.stats(i).distance_travelled},
                        {"collisions", world_.stats(i).collisions},
                        {"active", world_.IsActive(i)},
                        {"start", {start.x(), start.y(), start.angle()}},
                        {"final_pose", {pose.x(), pose.y(), pose.angle()}}});
    }
    summary["robots"] = robots;
    WriteSummary(args_.summary_path, summary);
    return code;
  }

  SimArgs args_;
  Scenario scenario_;
  World world_;
  lcmio::Node node_;
  ClockServer clock_;
  SensorPublisher publisher_;
  std::map<int, Wanderer> wanderers_;
  std::map<int, RouteFollower> route_followers_;
  std::map<int, LaserScan> last_scan_;
  std::map<int, Rigid2> last_truth_;
  bool exploration_finished_ = false;
  int64_t ticks_ = 0;
};

}  // namespace
}  // namespace mrslam::sim

int main(int argc, char** argv) {
  using namespace mrslam;
  sim::SimArgs args;
  CLI::App app{"mrslam-sim: the simulated world of a scenario, on LCM"};
  sim::AddClockOwnerOptions("Override the scenario's seed", &app, &args);
  app.add_option("--controller", args.controller,
                 "Built-in controller for robots without a route: none or wander")
      ->check(CLI::IsMember({"none", "wander"}));
  CLI11_PARSE(app, argc, argv);

  return sim::RunClockOwner("mrslam-sim", [&args] {
    sim::Scenario scenario = sim::LoadScenario(args.scenario_path);
    if (scenario.log_robots()) {
      throw InputError(args.scenario_path +
                       ": key 'robots': log robots are played by mrslam-logplay, not simulated");
    }
    if (args.seed) scenario.seed = *args.seed;
    sim::SimProcess process(args, std::move(scenario));
    return process.Run();
  });
}
