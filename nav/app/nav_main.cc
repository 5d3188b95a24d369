// mrslam-nav --robot NAME [SCENARIO]: one robot's navigation on its own map. A thin shell:
// LCM in, Navigator (nav/navigator.h) once per clock tick, LCM out. See nav/README.md.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <mrslam/laser_scan_t.hpp>
#include <mrslam/nav_target_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <mrslam/path2d_t.hpp>
#include <mrslam/pose2d_cov_t.hpp>
#include <mrslam/robot_status_t.hpp>
#include <mrslam/velocity_cmd_t.hpp>
#include <optional>

#include "common/errors.h"
#include "decide/decider.h"
#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "lcmio/node.h"
#include "nav/app/nav_config.h"
#include "nav/navigator.h"

namespace mrslam::nav {
namespace {

constexpr int64_t kFirstOwnTargetId = 1000000000;  // decide's ids count from 1

// robot_status_t carries a TargetOutcome as its number: the two numberings must agree.
constexpr int8_t Wire(TargetOutcome outcome) { return static_cast<int8_t>(outcome); }
static_assert(Wire(TargetOutcome::kNone) == mrslam::robot_status_t::OUTCOME_NONE);
static_assert(Wire(TargetOutcome::kActive) == mrslam::robot_status_t::OUTCOME_ACTIVE);
static_assert(Wire(TargetOutcome::kReached) == mrslam::robot_status_t::OUTCOME_REACHED);
static_assert(Wire(TargetOutcome::kGaveUpNoPath) ==
              mrslam::robot_status_t::OUTCOME_GAVE_UP_NO_PATH);
static_assert(Wire(TargetOutcome::kGaveUpNoProgress) ==
              mrslam::robot_status_t::OUTCOME_GAVE_UP_NO_PROGRESS);
static_assert(Wire(TargetOutcome::kCancelled) == mrslam::robot_status_t::OUTCOME_CANCELLED);

class NavProcess {
 public:
  NavProcess(std::string robot, const NavProcessOptions& options, lcmio::Node* node)
      : robot_(std::move(robot)), options_(options), navigator_(options.navigator), node_(node) {
    node_->Subscribe<mrslam::pose2d_cov_t>(
        lcmio::PoseChannel(robot_), [this](const mrslam::pose2d_cov_t& m) {
          if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.theta)) {
            throw InputError(lcmio::PoseChannel(robot_) + ": non-finite pose");
          }
          navigator_.UpdatePose(Rigid2(m.x, m.y, m.theta), m.utime * 1e-6);
          frame_ = m.frame;
        });
    node_->Subscribe<mrslam::occupancy_grid_t>(
        lcmio::MapChannel(robot_), [this](const mrslam::occupancy_grid_t& m) {
          navigator_.UpdateMap(lcmio::GridFromMessage(m, lcmio::MapChannel(robot_)));
          if (frame_.empty()) frame_ = m.frame;
        });
    node_->Subscribe<mrslam::laser_scan_t>(lcmio::ScanChannel(robot_),
                                           [this](const mrslam::laser_scan_t& m) { OnScan(m); });
    node_->SubscribeForRobot<mrslam::nav_target_t>(
        lcmio::TargetChannel(robot_), robot_, [this](const mrslam::nav_target_t& m) {
          heard_decide_ = true;
          const double t = m.utime * 1e-6;
          if (m.cancel) {
            navigator_.CancelTarget(m.target_id);
          } else if (std::isfinite(m.x) && std::isfinite(m.y)) {
            navigator_.SetTarget(m.target_id, {m.x, m.y}, t);
          } else {
            throw InputError(lcmio::TargetChannel(robot_) + ": non-finite target");
          }
        });
    node_->OnTick([this](const mrslam::clock_tick_t& tick) { OnTick(tick); });
  }

 private:
  void OnScan(const mrslam::laser_scan_t& m) {
    if (m.num_ranges != static_cast<int>(m.ranges.size()) || !std::isfinite(m.angle_min) ||
        !std::isfinite(m.angle_increment)) {
      throw InputError(lcmio::ScanChannel(robot_) + ": field 'ranges': inconsistent scan");
    }
    std::vector<Eigen::Vector2d> points;
    points.reserve(m.ranges.size());
    for (int i = 0; i < m.num_ranges; ++i) {
      const double r = m.ranges[i];
      // No-hit beams carry range_max + 1: not an obstacle.
      if (!std::isfinite(r) || r < m.range_min || r > m.range_max) continue;
      const double a = m.angle_min + i * m.angle_increment;
      points.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    navigator_.UpdateScan(points, m.utime * 1e-6);
  }

  void MaybeExploreAlone(double t) {
    if (heard_decide_ || t - first_tick_s_ < options_.self_explore_after_s) return;
    if (navigator_.has_target() || navigator_.map() == nullptr || !navigator_.pose()) return;
    const CostMap cost_map = BuildCostMap(*navigator_.map(), options_.navigator.cost_map);
    for (int attempt = 0; attempt < 5; ++attempt) {
      const auto target =
          explorer_.Choose(*navigator_.map(), cost_map, navigator_.pose()->translation());
      if (!target) return;
      // A frontier that stays where a target was just reached cannot be seen from there.
      if (last_reached_ && (*target - *last_reached_).norm() < 0.6) {
        explorer_.Blacklist(*target);
        continue;
      }
      navigator_.SetTarget(next_own_id_++, *target, t);
      return;
    }
  }

  // An injected failure: the robot stands still and says so, every tick, from then on.
  bool InjectedFailure(const mrslam::clock_tick_t& tick) {
    const auto fail = options_.fail_at_s.find(robot_);
    if (fail == options_.fail_at_s.end() || tick.utime * 1e-6 < fail->second) return false;
    if (!reported_failure_) {
      reported_failure_ = true;
      std::cerr << "nav: t=" << tick.utime * 1e-6 << " " << robot_
                << " fails (injected by the scenario's faults.events)\n";
    }
    mrslam::velocity_cmd_t cmd{};
    cmd.utime = tick.utime;
    cmd.robot = robot_;
    node_->Publish(lcmio::CmdChannel(robot_), &cmd);
    mrslam::robot_status_t status{};
    status.utime = tick.utime;
    status.robot = robot_;
    status.state = mrslam::robot_status_t::STATE_FAILURE;
    status.detail = "failure injected (faults.events)";
    node_->Publish(lcmio::StatusChannel(robot_), &status);
    return true;
  }

  void OnTick(const mrslam::clock_tick_t& tick) {
    if (InjectedFailure(tick)) return;
    const double t = tick.utime * 1e-6;
    if (first_tick_s_ < 0.0) first_tick_s_ = t;
    MaybeExploreAlone(t);
    const NavOutput out = navigator_.Step(t);
    NoteOwnTargetOutcome(out.status);
    PublishCommand(tick, out.command);
    PublishStatus(tick, out.status);
    PublishPathIfChanged(tick);
  }

  // Once per target this process chose itself: a give-up blacklists it, and a reach is kept
  // because a frontier that stays at a reached target cannot be seen from there.
  void NoteOwnTargetOutcome(const NavStatus& status) {
    if (status.target_id >= kFirstOwnTargetId && !status.has_target &&
        status.target_id != last_outcome_id_) {
      last_outcome_id_ = status.target_id;
      if (GaveUp(status.outcome)) explorer_.Blacklist(status.target);
      if (status.outcome == TargetOutcome::kReached) last_reached_ = status.target;
    }
  }

  void PublishCommand(const mrslam::clock_tick_t& tick, const VelocityCommand& command) {
    mrslam::velocity_cmd_t cmd;
    cmd.utime = tick.utime;
    cmd.robot = robot_;
    cmd.linear = command.linear;
    cmd.angular = command.angular;
    node_->Publish(lcmio::CmdChannel(robot_), &cmd);
  }

  void PublishStatus(const mrslam::clock_tick_t& tick, const NavStatus& nav_status) {
    mrslam::robot_status_t status;
    status.utime = tick.utime;
    status.robot = robot_;
    status.state = static_cast<int8_t>(nav_status.state);
    status.drest = nav_status.drest;
    status.mapkno = nav_status.mapkno;
    status.dtrav = nav_status.dtrav;
    status.has_target = nav_status.has_target;
    status.target_id = nav_status.target_id;
    status.target_x = nav_status.target.x();
    status.target_y = nav_status.target.y();
    status.detail = nav_status.detail;
    status.outcome = Wire(nav_status.outcome);
    node_->Publish(lcmio::StatusChannel(robot_), &status);
    // Each change of state, detail or target, for reading a run afterwards
    // (logs/nav_<ROBOT>.log).
    if (status.state != last_logged_state_ || status.detail != last_logged_detail_ ||
        status.target_id != last_logged_target_id_) {
      last_logged_state_ = status.state;
      last_logged_detail_ = status.detail;
      last_logged_target_id_ = status.target_id;
      std::cerr << "nav: t=" << tick.utime * 1e-6 << " " << robot_ << " "
                << NavStateName(nav_status.state) << ": " << status.detail << " (target "
                << status.target_id << ")\n";
    }
  }

  // The plan, when it changed or once a second.
  void PublishPathIfChanged(const mrslam::clock_tick_t& tick) {
    const double t = tick.utime * 1e-6;
    const auto& path = navigator_.path();
    const bool changed = path.size() != last_path_size_ ||
                         (!path.empty() && (path.back() - last_path_end_).norm() > 1e-9);
    if (changed || t - last_path_publish_s_ >= 1.0) {
      mrslam::path2d_t msg;
      msg.utime = tick.utime;
      msg.robot = robot_;
      msg.frame = frame_;
      msg.num_points = static_cast<int32_t>(path.size());
      for (const auto& p : path) {
        msg.xs.push_back(static_cast<float>(p.x()));
        msg.ys.push_back(static_cast<float>(p.y()));
      }
      node_->Publish(lcmio::PathChannel(robot_), &msg);
      last_path_size_ = path.size();
      if (!path.empty()) last_path_end_ = path.back();
      last_path_publish_s_ = t;
    }
  }

  std::string robot_;
  NavProcessOptions options_;
  Navigator navigator_;
  lcmio::Node* node_;
  decide::SoloExplorer explorer_;
  std::string frame_;
  bool heard_decide_ = false;
  bool reported_failure_ = false;
  double first_tick_s_ = -1.0;
  int64_t next_own_id_ = kFirstOwnTargetId;
  int64_t last_outcome_id_ = -1;
  std::optional<Eigen::Vector2d> last_reached_;
  size_t last_path_size_ = 0;
  int8_t last_logged_state_ = -1;
  std::string last_logged_detail_;
  int64_t last_logged_target_id_ = -1;
  Eigen::Vector2d last_path_end_ = Eigen::Vector2d::Zero();
  double last_path_publish_s_ = -1e9;
};

}  // namespace
}  // namespace mrslam::nav

int main(int argc, char** argv) {
  CLI::App app{"mrslam-nav: one robot's navigation (plans on its own map, follows with the scan)"};
  std::string robot;
  std::string scenario_path;
  std::optional<double> self_explore_after;
  mrslam::lcmio::NodeOptions node_options;
  app.add_option("--robot", robot, "robot name (channels <ROBOT>_*)")->required();
  app.add_option("scenario", scenario_path, "scenario YAML (robot size, limits, nav: section)");
  app.add_option("--self-explore-after", self_explore_after,
                 "explore alone after this many simulated seconds without any target message");
  mrslam::lcmio::AddNodeOptions(app, &node_options);
  CLI11_PARSE(app, argc, argv);
  try {
    mrslam::nav::NavProcessOptions options = mrslam::nav::NavOptionsFromScenario(scenario_path);
    if (self_explore_after) options.self_explore_after_s = *self_explore_after;
    if (node_options.name.empty()) node_options.name = "nav_" + robot;
    mrslam::lcmio::Node node(node_options);
    mrslam::nav::NavProcess process(robot, options, &node);
    return node.Run();
  } catch (const mrslam::InputError& e) {
    std::cerr << "mrslam-nav: " << e.what() << "\n";
    return mrslam::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mrslam-nav: " << e.what() << "\n";
    return 1;
  }
}
