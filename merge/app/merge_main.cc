// mrslam-merge: subscribes to every robot's map, runs the paper's Algorithm 1 on a schedule
// with hysteresis, and publishes MERGED_MAP, MAP_TRANSFORMS and MERGE_ATTEMPTS. All the logic
// is merge::OnlineMerger; this file only moves messages. See merge/README.md.
#include <CLI/CLI.hpp>
#include <iostream>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/merge_attempt_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <optional>
#include <sstream>

#include "common/checkpoint_file.h"
#include "common/errors.h"
#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "lcmio/node.h"
#include "merge/app/merge_config.h"
#include "merge/map_matcher.h"
#include "merge/merger_state_file.h"
#include "merge/online_merger.h"
#include "sim/scenario/scenario.h"

namespace mrslam {
namespace {

constexpr char kGlobalFrame[] = "global";

class MergeProcess {
 public:
  MergeProcess(lcmio::Node* node, std::vector<std::string> robots,
               const merge::OnlineMergerOptions& options, double transforms_period_s,
               const std::string& state_dir)
      : node_(node),
        merger_(std::move(robots), options),
        method_(options.method),
        transforms_period_us_(static_cast<int64_t>(transforms_period_s * 1e6)),
        state_(state_dir) {
    state_.RestoreInto(&merger_, std::cerr);
    for (const std::string& robot : merger_.robots()) {
      const std::string channel = lcmio::MapChannel(robot);
      node_->Subscribe<occupancy_grid_t>(
          channel, [this, robot, channel](const occupancy_grid_t& m) {
            merger_.SetMap(robot, lcmio::GridFromMessage(m, channel));
          });
    }
    node_->OnTick([this](const clock_tick_t& tick) { OnTick(tick.utime); });
  }

 private:
  void OnTick(int64_t utime) {
    bool changed = false;
    if (merger_.Due(utime)) {
      const merge::OnlineMergeOutput out = merger_.Step(utime);
      PublishAttempts(out);
      changed = last_global_ != out.global_group || !have_output_;
      have_output_ = true;
      last_ = out;
      last_global_ = out.global_group;
      // The merged map is published after every run that merged anything.
      if (CountMerged(out) >= 2) {
        occupancy_grid_t msg =
            lcmio::GridToMessage(out.merged, out.global_group, kGlobalFrame, utime);
        node_->Publish(lcmio::kMergedMapChannel, &msg);
      }
      changed = true;
      state_.MarkChanged();
    }
    // A step may fall inside the interval of the last write: the next tick after it writes.
    try {
      state_.MaybeWrite(merger_, utime);
    } catch (const std::runtime_error& e) {
      write_failures_.Note(e.what(), std::cerr);
    }
    if (changed || last_transforms_utime_ < 0 ||
        utime - last_transforms_utime_ >= transforms_period_us_) {
      PublishTransforms(utime);
    }
  }

  static int CountMerged(const merge::OnlineMergeOutput& out) {
    int n = 0;
    for (const merge::RobotPlacement& p : out.placements) n += p.valid;
    return n;
  }

  void PublishAttempts(const merge::OnlineMergeOutput& out) {
    for (const std::string& revoked : out.revoked) {
      std::cerr << "merge: t=" << out.utime * 1e-6 << " revoked " << revoked << "\n";
      logged_.clear();  // a pair merged again later is logged again
    }
    for (const merge::PairAttempt& a : out.attempts) {
      merge_attempt_t msg{};
      msg.utime = out.utime;
      msg.map_a = a.map_a;
      msg.map_b = a.map_b;
      msg.method = method_;
      const merge::MergeResult& r = a.estimate.result;
      msg.accepted = r.accepted;
      msg.x = a.estimate.frame_b_to_a.x();
      msg.y = a.estimate.frame_b_to_a.y();
      msg.theta = a.estimate.frame_b_to_a.angle();
      msg.similarity = r.similarity;
      msg.inliers = r.inliers;
      msg.time_ms = r.time_ms;
      if (!r.accepted) {
        msg.reason = std::string(merge::RejectReasonName(r.reason)) +
                     (r.detail.empty() ? "" : ": " + r.detail);
      } else if (!a.merged) {
        msg.reason = "accepted, held back by hysteresis";
      }
      node_->Publish(lcmio::kMergeAttemptChannel, &msg);
      if (a.merged && !logged_[a.map_a + "|" + a.map_b]) {
        logged_[a.map_a + "|" + a.map_b] = true;
        std::cerr << "merge: t=" << out.utime * 1e-6 << " merged " << a.map_a << " + " << a.map_b;
        if (!a.through_pair.empty()) {
          std::cerr << " through the held transform of " << a.through_pair << "\n";
        } else {
          std::cerr << " (similarity " << r.similarity << ", walls agree " << r.wall_agreement
                    << ", " << r.inliers << " inliers, " << r.time_ms << " ms)\n";
        }
      }
    }
  }

  void PublishTransforms(int64_t utime) {
    map_transform_set_t set{};
    set.utime = utime;
    set.global_frame = kGlobalFrame;
    const bool merged = have_output_ && CountMerged(last_) >= 2;
    for (const std::string& robot : merger_.robots()) {
      map_transform_t t{};
      t.utime = utime;
      t.robot = robot;
      t.group = robot;
      t.valid = false;
      if (have_output_) {
        for (const merge::RobotPlacement& p : last_.placements) {
          if (p.robot != robot) continue;
          t.group = p.group.empty() ? robot : p.group;
          t.valid = merged && p.valid;
          t.x = p.to_global.x();
          t.y = p.to_global.y();
          t.theta = p.to_global.angle();
          t.similarity = p.similarity;
          t.inliers = p.inliers;
          t.accepted_utime = p.accepted_utime;
        }
      }
      t.run_id = node_->run_id();
      set.transforms.push_back(t);
    }
    set.num_transforms = static_cast<int32_t>(set.transforms.size());
    node_->Publish(lcmio::kMapTransformsChannel, &set);
    last_transforms_utime_ = utime;
  }

  lcmio::Node* node_;
  merge::OnlineMerger merger_;
  std::string method_;
  int64_t transforms_period_us_;
  int64_t last_transforms_utime_ = -1;
  bool have_output_ = false;
  merge::OnlineMergeOutput last_;
  std::string last_global_;
  std::map<std::string, bool> logged_;
  merge::MergerStateFile state_;
  CheckpointWriteFailures write_failures_{"merge"};
};

// The scenario's `merge:` section, then the flags over it. Returns false on bad input (said).
bool ReadOptions(const std::string& scenario_path, const std::optional<std::string>& method,
                 const std::optional<double>& period,
                 const std::optional<double>& transforms_period,
                 merge::MergeProcessOptions* options) {
  try {
    if (!scenario_path.empty()) {
      const sim::Scenario scenario = sim::LoadScenario(scenario_path);
      Section section(scenario.path, "merge", scenario.merge);
      *options = merge::ReadMergeOptions(section);
    }
  } catch (const InputError& e) {
    std::cerr << "mrslam-merge: " << e.what() << "\n";
    return false;
  }
  if (method) options->merger.method = *method;
  if (period) options->merger.period_s = *period;
  if (transforms_period) options->transforms_period_s = *transforms_period;
  return true;
}

std::vector<std::string> SplitRobots(const std::string& robots_arg) {
  std::vector<std::string> robots;
  std::stringstream ss(robots_arg);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (!name.empty()) robots.push_back(name);
  }
  return robots;
}

}  // namespace
}  // namespace mrslam

int main(int argc, char** argv) {
  using namespace mrslam;
  CLI::App app{"mrslam-merge: online map merging (the paper's Algorithm 1)"};
  std::string robots_arg;
  std::optional<std::string> method;
  std::optional<double> period, transforms_period;
  lcmio::NodeOptions node_options;
  node_options.name = "merge";
  app.add_option("--robots", robots_arg, "robot names, comma-separated")->required();
  app.add_option("--method", method, "paper, paper-first, paper-exact, akaze or orb")
      ->check(CLI::IsMember(merge::MatcherMethods()));
  app.add_option("--period", period,
                 "re-estimate at most every this many seconds of sim time (when a map changed)");
  app.add_option("--transforms-period", transforms_period,
                 "publish MAP_TRANSFORMS at least this often (sim s)");
  app.add_option("--name", node_options.name, "lockstep participant name");
  // The launcher passes the scenario to every process: its `merge:` section sets the defaults.
  std::string state_dir;
  app.add_option("--state", state_dir,
                 "folder of the merger's checkpoint (merge.ckpt): restored on start, kept "
                 "up to date, so that a restarted merger keeps every map it had");
  std::string scenario_path;
  app.add_option("scenario", scenario_path, "scenario YAML (its merge: section; flags override)");
  lcmio::AddNodeOptions(app, &node_options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  merge::MergeProcessOptions options;
  if (!ReadOptions(scenario_path, method, period, transforms_period, &options)) {
    return kExitBadInput;
  }
  const std::vector<std::string> robots = SplitRobots(robots_arg);
  if (robots.empty()) {
    std::cerr << "mrslam-merge: --robots names no robot\n";
    return kExitBadInput;
  }
  try {
    lcmio::Node node(node_options);
    MergeProcess process(&node, robots, options.merger, options.transforms_period_s, state_dir);
    return node.Run();
  } catch (const std::exception& e) {
    std::cerr << "mrslam-merge: " << e.what() << "\n";
    return 1;
  }
}
