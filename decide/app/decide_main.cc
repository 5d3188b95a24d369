// mrslam-decide --robots A,B,C [--policy paper|nearest|utility] [SCENARIO]: the team's
// decision-maker. A thin shell: LCM in, decide::Decider once per period, LCM out. See
// decide/README.md.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <map>
#include <mrslam/exploration_status_t.hpp>
#include <mrslam/fault_t.hpp>
#include <mrslam/frontier_set_t.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/nav_target_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <mrslam/pose2d_cov_t.hpp>
#include <mrslam/robot_status_t.hpp>
#include <optional>
#include <regex>
#include <sstream>

#include "common/errors.h"
#include "decide/app/decide_config.h"
#include "decide/app/group_builder.h"
#include "decide/app/status_report.h"
#include "decide/decider.h"
#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "lcmio/node.h"

namespace mrslam::decide {
namespace {

std::vector<std::string> SplitRobots(const std::string& list) {
  std::vector<std::string> robots;
  std::stringstream in(list);
  std::string name;
  const std::regex valid("[A-Za-z0-9_]+");
  while (std::getline(in, name, ',')) {
    if (!std::regex_match(name, valid)) {
      throw InputError("--robots: '" + name + "' is not a robot name (letters, digits, _)");
    }
    for (const auto& other : robots) {
      if (other == name) throw InputError("--robots: '" + name + "' appears twice");
    }
    robots.push_back(name);
  }
  if (robots.empty()) throw InputError("--robots: expected at least one robot name");
  return robots;
}

class DecideProcess {
 public:
  DecideProcess(std::vector<std::string> robots, const DecideProcessOptions& options,
                lcmio::Node* node)
      : robots_(std::move(robots)),
        options_(options),
        decider_(robots_, options.decider),
        node_(node) {
    for (const std::string& r : robots_) {
      node_->Subscribe<mrslam::occupancy_grid_t>(
          lcmio::MapChannel(r), [this, r](const mrslam::occupancy_grid_t& m) {
            own_maps_[r] = lcmio::GridFromMessage(m, lcmio::MapChannel(r));
            frames_[r] = m.frame;
          });
      node_->Subscribe<mrslam::pose2d_cov_t>(
          lcmio::PoseChannel(r), [this, r](const mrslam::pose2d_cov_t& m) {
            if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.theta)) {
              throw InputError(lcmio::PoseChannel(r) + ": non-finite pose");
            }
            decider_.ReportPose(r, Rigid2(m.x, m.y, m.theta), m.utime * 1e-6);
          });
      node_->Subscribe<mrslam::robot_status_t>(
          lcmio::StatusChannel(r), [this, r](const mrslam::robot_status_t& m) {
            decider_.ReportStatus(r, ReportFromWire(m, lcmio::StatusChannel(r)), m.utime * 1e-6);
          });
    }
    node_->Subscribe<mrslam::occupancy_grid_t>(
        lcmio::kMergedMapChannel, [this](const mrslam::occupancy_grid_t& m) {
          merged_map_ = lcmio::GridFromMessage(m, lcmio::kMergedMapChannel);
          merged_owner_ = m.robot;
          merged_frame_ = m.frame;
        });
    node_->Subscribe<mrslam::map_transform_set_t>(
        lcmio::kMapTransformsChannel, [this](const mrslam::map_transform_set_t& m) {
          std::map<std::string, RobotTransform> transforms;
          for (const auto& t : m.transforms) {
            RobotTransform rt;
            rt.group = t.group;
            rt.valid =
                t.valid && std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.theta);
            if (rt.valid) rt.map_to_global = Rigid2(t.x, t.y, t.theta);
            transforms[t.robot] = rt;
          }
          transforms_ = std::move(transforms);
          global_frame_ = m.global_frame;
        });
    node_->OnTick([this](const mrslam::clock_tick_t& tick) { OnTick(tick); });
  }

 private:
  void OnTick(const mrslam::clock_tick_t& tick) {
    const double t = tick.utime * 1e-6;
    if (t - last_round_s_ < options_.period_s - 1e-9) return;
    // Ids from the time of the first round: 1 in a run's first tick, past every id a
    // predecessor could have handed out (fewer than one per ms) after a restart.
    if (last_round_s_ < -1e8) decider_.StartTargetIdsAt(1 + tick.utime / 1000);
    last_round_s_ = t;
    const std::vector<MapGroup> groups = BuildGroups(
        robots_, own_maps_, transforms_, merged_map_ ? &*merged_map_ : nullptr, merged_owner_);
    const RoundResult round = decider_.Decide(t, groups);
    AnnounceFailures(tick.utime);

    for (const TargetCommand& c : round.commands) {
      mrslam::nav_target_t msg;
      msg.utime = tick.utime;
      msg.robot = c.robot;
      msg.target_id = c.target_id;
      msg.x = c.point.x();
      msg.y = c.point.y();
      msg.cancel = c.cancel;
      node_->Publish(lcmio::TargetChannel(c.robot), &msg);
      if (!c.cancel && c.target_id != last_logged_id_[c.robot]) {
        last_logged_id_[c.robot] = c.target_id;
        std::cerr << "decide: t=" << t << " " << c.robot << " -> target " << c.target_id << " ("
                  << c.point.x() << ", " << c.point.y() << ") [" << BranchName(c.branch) << "]\n";
      }
    }
    PublishFrontiers(round, tick.utime);
    mrslam::exploration_status_t status;
    status.utime = tick.utime;
    status.finished = round.finished;
    status.reason = round.reason;
    status.num_frontiers = round.num_frontiers;
    status.num_groups = round.num_groups;
    status.known_area_m2 = round.known_area_m2;
    node_->Publish(lcmio::kExplorationStatusChannel, &status);
    if (round.finished && !reported_end_) {
      reported_end_ = true;
      std::cerr << "decide: exploration finished at t=" << t << ": " << round.reason << "\n";
    }
  }

  // FRONTIERS, one message per group: the frontiers offered, and those left and why.
  void PublishFrontiers(const RoundResult& round, int64_t utime) {
    for (const GroupFrontiers& g : round.frontiers) {
      mrslam::frontier_set_t msg;
      msg.utime = utime;
      msg.map = g.group;
      // A robot alone is its own group, in its own map frame; merged groups are global.
      msg.frame = frames_.count(g.group) ? frames_[g.group] : global_frame_;
      msg.num_frontiers = static_cast<int32_t>(g.frontiers.size());
      for (const Frontier& f : g.frontiers) {
        msg.xs.push_back(static_cast<float>(f.centroid.x()));
        msg.ys.push_back(static_cast<float>(f.centroid.y()));
        msg.sizes.push_back(static_cast<int32_t>(f.cells.size()));
      }
      msg.num_left = static_cast<int32_t>(g.left.size());
      for (const LeftFrontier& f : g.left) {
        msg.left_xs.push_back(static_cast<float>(f.frontier.centroid.x()));
        msg.left_ys.push_back(static_cast<float>(f.frontier.centroid.y()));
        msg.left_sizes.push_back(static_cast<int32_t>(f.frontier.cells.size()));
        msg.left_reasons.push_back(LeftReasonName(f.reason));
      }
      node_->Publish(lcmio::kFrontiersChannel, &msg);
    }
  }

  // robot_failed / robot_recovered on FAULTS when a robot's failure verdict changes, so that
  // the launcher's report and the monitor show who the team gave up on.
  void AnnounceFailures(int64_t utime) {
    const double t = utime * 1e-6;
    for (const std::string& r : robots_) {
      const bool failed = decider_.IsFailed(r, t);
      if (failed == failed_[r]) continue;
      failed_[r] = failed;
      mrslam::fault_t fault;
      fault.utime = utime;
      fault.source = node_->name();
      fault.kind = failed ? "robot_failed" : "robot_recovered";
      fault.subject = r;
      fault.detail = failed ? "reported failure, or no status for " +
                                  std::to_string(options_.decider.status_timeout_s) + " s"
                            : "reports again";
      node_->Publish(lcmio::kFaultChannel, &fault);
      std::cerr << "decide: t=" << t << " " << r << " " << fault.kind << " (" << fault.detail
                << ")\n";
    }
  }

  std::vector<std::string> robots_;
  std::map<std::string, bool> failed_;
  DecideProcessOptions options_;
  Decider decider_;
  lcmio::Node* node_;
  std::map<std::string, OccupancyGrid> own_maps_;
  std::map<std::string, std::string> frames_;
  std::map<std::string, RobotTransform> transforms_;
  std::optional<OccupancyGrid> merged_map_;
  std::string merged_owner_, merged_frame_, global_frame_ = "global";
  std::map<std::string, int64_t> last_logged_id_;
  double last_round_s_ = -1e9;
  bool reported_end_ = false;
};

}  // namespace
}  // namespace mrslam::decide

int main(int argc, char** argv) {
  CLI::App app{"mrslam-decide: frontiers and the paper's decision-making for the whole team"};
  std::string robots;
  std::string scenario_path;
  std::optional<std::string> policy;
  std::optional<double> period;
  mrslam::lcmio::NodeOptions node_options;
  app.add_option("--robots", robots, "comma-separated robot names")->required();
  app.add_option("--policy", policy, "paper (default), nearest or utility");
  app.add_option("--period", period, "simulated seconds between decision rounds (default 1)");
  app.add_option("scenario", scenario_path, "scenario YAML (robot size, decide: section)");
  mrslam::lcmio::AddNodeOptions(app, &node_options);
  CLI11_PARSE(app, argc, argv);
  try {
    mrslam::decide::DecideProcessOptions options =
        mrslam::decide::DecideOptionsFromScenario(scenario_path);
    if (policy) options.decider.policy = mrslam::decide::ParsePolicy(*policy);
    if (period) {
      if (!(*period > 0.0)) throw mrslam::InputError("--period: expected a value > 0");
      options.period_s = *period;
    }
    const std::vector<std::string> names = mrslam::decide::SplitRobots(robots);
    if (node_options.name.empty()) node_options.name = "decide";
    mrslam::lcmio::Node node(node_options);
    mrslam::decide::DecideProcess process(names, options, &node);
    std::cerr << "mrslam-decide: policy " << mrslam::decide::PolicyName(options.decider.policy)
              << ", robots " << robots << "\n";
    return node.Run();
  } catch (const mrslam::InputError& e) {
    std::cerr << "mrslam-decide: " << e.what() << "\n";
    return mrslam::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mrslam-decide: " << e.what() << "\n";
    return 1;
  }
}
