// mrslam-slam: one robot's SLAM process. Subscribes <ROBOT>_SCAN and <ROBOT>_ODOM (never
// ground truth), runs SlamProcessor, publishes <ROBOT>_POSE per scan and <ROBOT>_MAP
// (zstd) every map period of simulation time, and takes part in the lockstep clock.
#include <CLI/CLI.hpp>
#include <cmath>
#include <deque>
#include <iostream>
#include <mrslam/laser_scan_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <mrslam/odometry_t.hpp>
#include <mrslam/pose2d_cov_t.hpp>
#include <sstream>
#include <string>

#include "common/checkpoint_file.h"
#include "common/errors.h"
#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "lcmio/node.h"
#include "sim/scenario/scenario.h"
#include "slam/app/slam_config.h"
#include "slam/slam_checkpoint.h"
#include "slam/slam_processor.h"

namespace mrslam {
namespace slam {
namespace {

struct Args {
  std::string robot;
  std::string scenario_path;
  double resolution = 0.0;    // 0: scenario's slam.resolution, else the library default
  double map_period_s = 0.0;  // 0: scenario's slam.map_period, else 1 s
  std::string state_dir;      // empty: no checkpoints
  lcmio::NodeOptions node;
};

class SlamNode {
 public:
  SlamNode(const Args& args, const SlamOptions& options, double map_period_s)
      : robot_(args.robot),
        frame_(args.robot + "_map"),
        map_period_us_(static_cast<int64_t>(std::llround(map_period_s * 1e6))),
        slam_(options),
        state_(args.state_dir, args.robot),
        node_(args.node) {
    RestoreState();
    node_.Subscribe<laser_scan_t>(lcmio::ScanChannel(robot_),
                                  [this](const laser_scan_t& msg) { OnScan(msg); });
    node_.Subscribe<odometry_t>(lcmio::OdomChannel(robot_),
                                [this](const odometry_t& msg) { OnOdometry(msg); });
    node_.OnTick([this](const clock_tick_t& tick) { OnTick(tick); });
  }

  int Run() {
    const int code = node_.Run();
    const SlamCounters& c = slam_.counters();
    std::cerr << "slam_" << robot_ << ": " << c.scans << " scans, " << c.matched << " matched, "
              << c.map_updates << " map updates, " << c.degenerate << " degenerate, "
              << c.rejected_matches << " rejected, " << c.loop_closures << " loop closures of "
              << c.loop_searches << " searches, " << c.map_rebuilds << " map rebuilds, "
              << maps_published_ << " maps published\n";
    return code;
  }

 private:
  void OnScan(const laser_scan_t& msg) {
    if (msg.num_ranges < 0 || static_cast<size_t>(msg.num_ranges) != msg.ranges.size()) return;
    LaserScan scan;
    scan.time = static_cast<double>(msg.utime) * 1e-6;
    scan.angle_min = msg.angle_min;
    scan.angle_increment = msg.angle_increment;
    scan.range_min = msg.range_min;
    scan.range_max = msg.range_max;
    scan.ranges = msg.ranges;
    pending_.push_back({msg.utime, std::move(scan)});
    // Odometry of the same time may arrive after the scan: wait for it (or for the tick).
    ProcessPending(latest_odometry_utime_);
  }

  void OnOdometry(const odometry_t& msg) {
    slam_.AddOdometry({static_cast<double>(msg.utime) * 1e-6, Rigid2(msg.x, msg.y, msg.theta)});
    latest_odometry_utime_ = std::max(latest_odometry_utime_, msg.utime);
    ProcessPending(latest_odometry_utime_);
  }

  void OnTick(const clock_tick_t& tick) {
    // Everything stamped <= tick.utime has arrived: no odometry is still on its way.
    ProcessPending(tick.utime);
    try {
      state_.MaybeWrite(slam_, tick.utime);
    } catch (const std::runtime_error& e) {
      write_failures_.Note(e.what(), std::cerr);
    }
    if (have_map_ && (last_map_utime_ < 0 || tick.utime - last_map_utime_ >= map_period_us_)) {
      PublishMap(tick.utime);
    }
  }

  // A restarted SLAM continues in the map frame it had, from its last checkpoint and the
  // odometry since, so that the merger and the report keep one frame per robot.
  void RestoreState() {
    if (!state_.enabled()) return;
    if (!slam_.has_state()) {
      std::cerr << "slam_" << robot_
                << ": no checkpoints without loop_closure.enabled; a restart starts a new map\n";
      return;
    }
    std::ostringstream log;
    if (state_.RestoreInto(&slam_, log)) have_map_ = !slam_.map().empty();
    if (!log.str().empty()) std::cerr << "slam_" << robot_ << ": " << log.str();
  }

  void ProcessPending(int64_t up_to_utime) {
    while (!pending_.empty() && pending_.front().first <= up_to_utime) {
      const int64_t utime = pending_.front().first;
      slam_.AddScan(pending_.front().second);
      pending_.pop_front();
      have_map_ = have_map_ || !slam_.map().empty();
      if (slam_.map().empty()) continue;  // nothing to report before the first good scan
      PublishPose(utime);
    }
  }

  void PublishPose(int64_t utime) {
    const PoseEstimate& estimate = slam_.pose();
    pose2d_cov_t msg;
    msg.utime = utime;
    msg.robot = robot_;
    msg.frame = frame_;
    msg.x = estimate.pose.x();
    msg.y = estimate.pose.y();
    msg.theta = estimate.pose.angle();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) msg.covariance[3 * r + c] = estimate.covariance(r, c);
    }
    node_.Publish(lcmio::PoseChannel(robot_), &msg);
  }

  void PublishMap(int64_t utime) {
    occupancy_grid_t msg = lcmio::GridToMessage(slam_.Map(), robot_, frame_, utime);
    node_.Publish(lcmio::MapChannel(robot_), &msg);
    last_map_utime_ = utime;
    ++maps_published_;
  }

  std::string robot_, frame_;
  int64_t map_period_us_;
  SlamProcessor slam_;
  SlamStateFile state_;
  CheckpointWriteFailures write_failures_{"slam_" + robot_};
  lcmio::Node node_;
  std::deque<std::pair<int64_t, LaserScan>> pending_;
  int64_t latest_odometry_utime_ = -1;
  int64_t last_map_utime_ = -1;
  bool have_map_ = false;
  int64_t maps_published_ = 0;
};

int Main(int argc, char** argv) {
  CLI::App app{"mrslam-slam: per-robot scan-matching SLAM over LCM"};
  Args args;
  app.add_option("--robot", args.robot, "Robot name (channels <ROBOT>_SCAN, _ODOM, ...)")
      ->required();
  app.add_option("scenario", args.scenario_path,
                 "Scenario YAML (optional): its slam section sets the defaults below");
  app.add_option("--resolution", args.resolution, "Finest map level, m per cell (default 0.05)");
  app.add_option("--map-period", args.map_period_s,
                 "Simulation seconds between <ROBOT>_MAP messages (default 1)");
  app.add_option("--state", args.state_dir,
                 "Folder for this robot's checkpoint (slam_<ROBOT>.ckpt and .nodes): restored "
                 "on start, written at most once per simulated second");
  lcmio::AddNodeOptions(app, &args.node);
  CLI11_PARSE(app, argc, argv);

  SlamProcessOptions process;
  try {
    if (!args.scenario_path.empty()) {
      const sim::Scenario scenario = sim::LoadScenario(args.scenario_path);
      bool found = false;
      for (const auto& r : scenario.robots) found = found || r.name == args.robot;
      if (!found) {
        throw InputError(args.scenario_path + ": key 'robots': no robot named '" + args.robot +
                         "'");
      }
      Section section(scenario.path, "slam", scenario.slam);
      process = ReadSlamProcessOptions(section);
    }
    if (args.resolution != 0.0) {
      if (!(args.resolution > 0.0)) throw InputError("--resolution: expected a positive number");
      process.slam.map.resolution = args.resolution;
    }
    if (args.map_period_s != 0.0) {
      if (!(args.map_period_s > 0.0)) throw InputError("--map-period: expected a positive number");
      process.map_period_s = args.map_period_s;
    }
  } catch (const InputError& e) {
    std::cerr << "mrslam-slam: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (args.node.name.empty()) args.node.name = "slam_" + args.robot;
  try {
    SlamNode node(args, process.slam, process.map_period_s);
    return node.Run();
  } catch (const std::exception& e) {
    std::cerr << "mrslam-slam: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace
}  // namespace slam
}  // namespace mrslam

int main(int argc, char** argv) { return mrslam::slam::Main(argc, argv); }
