#include "launcher/run_monitor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <mrslam/exploration_status_t.hpp>
#include <mrslam/fault_t.hpp>
#include <mrslam/frontier_set_t.hpp>
#include <mrslam/laser_scan_t.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/merge_attempt_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <mrslam/odometry_t.hpp>
#include <mrslam/participant_t.hpp>
#include <mrslam/pose2d_cov_t.hpp>
#include <mrslam/robot_status_t.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/map_image.h"
#include "common/wall_clock.h"
#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "lcmio/message_counts.h"

namespace mrslam::launcher {
namespace {

nlohmann::json CountsJson(const lcmio::NodeCounters& c) {
  return {{"undecodable", c.decode_errors},
          {"foreign_run", c.foreign_run},
          {"handler_errors", c.handler_errors},
          {"wrong_robot", c.wrong_robot},
          {"undecodable_by_channel", c.decode_errors_by_channel}};
}

}  // namespace

AteResult ComputeAte(const std::map<int64_t, Rigid2>& ground_truth,
                     const std::map<int64_t, Rigid2>& estimate) {
  AteResult result;
  if (ground_truth.empty() || estimate.empty()) return result;
  // The map frame is the robot's start pose: the first ground-truth pose.
  const Rigid2 start_inverse = ground_truth.begin()->second.inverse();
  double sum_sq = 0.0;
  for (const auto& [utime, pose] : estimate) {
    const auto it = ground_truth.find(utime);
    if (it == ground_truth.end()) continue;
    const Rigid2 truth = start_inverse * it->second;
    const double error = (truth.translation() - pose.translation()).norm();
    sum_sq += error * error;
    result.max_m = std::max(result.max_m, error);
    ++result.samples;
  }
  if (result.samples > 0) result.rmse_m = std::sqrt(sum_sq / result.samples);
  return result;
}

NearStart TimeNearStart(const std::map<int64_t, Rigid2>& ground_truth, double radius_m) {
  NearStart near;
  if (ground_truth.empty()) return near;
  const auto& [first_utime, start] = *ground_truth.begin();
  for (const auto& [utime, pose] : ground_truth) {
    near.seconds = (utime - first_utime) * 1e-6;
    if ((pose.translation() - start.translation()).norm() > radius_m) {
      near.left = true;
      break;
    }
  }
  return near;
}

std::string TumTrajectory(const std::map<int64_t, Rigid2>& poses, const Rigid2& frame) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(6);
  for (const auto& [utime, pose] : poses) {
    const Rigid2 p = frame * pose;
    out << utime / 1000000 << "." << std::setw(6) << std::setfill('0') << utime % 1000000
        << std::setfill(' ') << " " << std::setprecision(9) << p.x() << " " << p.y() << " 0 0 0 "
        << std::sin(p.angle() / 2) << " " << std::cos(p.angle() / 2) << "\n";
  }
  return out.str();
}

RunMonitor::RunMonitor(const Config& config) : config_(config), robots_(config.robots) {
  lcmio::NodeOptions options;
  options.name = kParticipantName;
  options.lcm_url = config.lcm_url;
  options.run_id = config.run_id;
  options.lockstep = config.lockstep;
  node_ = std::make_unique<lcmio::Node>(options);
  if (config.floor_plan != nullptr) {
    std::vector<Eigen::Vector2d> starts;
    for (const auto& s : config.starts) starts.push_back(s.translation());
    RunEvaluatorOptions evaluator_options;
    evaluator_options.unknown_is_wall = config.unknown_is_wall;
    evaluator_options.unknown_is_unseen = config.unknown_is_unseen;
    evaluator_options.robot_radius_m = config.robot_radius_m;
    evaluator_ = std::make_unique<RunEvaluator>(*config.floor_plan, starts, evaluator_options);
    laser_coverage_ = std::make_unique<LaserCoverage>(config.floor_plan->geometry);
  }
  for (const auto& robot : robots_) tracks_[robot];
  // Every message is counted (and logged) first, then handed to its channel's handler.
  node_->SubscribeRaw(".*", [this](const std::string& channel, const void* data, int size) {
    Count(channel, data, size);
  });
  SubscribeTeamChannels();
  for (const auto& robot : robots_) SubscribeRobotChannels(robot);
  node_->OnTick([this](const mrslam::clock_tick_t& tick) {
    if (!tick_callback_) return;
    tick_callback_(tick.utime * 1e-6);
    FlushOutbox(false);  // before the ack: a killed participant is not waited for
  });
}

RunMonitor::~RunMonitor() { Stop(); }

void RunMonitor::Start() {
  running_ = true;
  thread_ = std::thread([this] {
    double next_bye = 0.0;
    while (running_ && node_->SpinOnce(50)) {
      // BYEs are repeated once a second: the sim may not have been listening the first time.
      const double now =
          std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
              .count();
      const bool repeat = now >= next_bye;
      if (repeat) next_bye = now + 1.0;
      FlushOutbox(repeat);
      ReleaseJoinedClock(WallSeconds());
    }
  });
}

void RunMonitor::FlushOutbox(bool repeat_byes) {
  std::vector<std::string> byes;
  std::vector<OutgoingFault> faults;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (repeat_byes) gone_sent_ = 0;
    byes.assign(gone_.begin() + static_cast<std::ptrdiff_t>(std::min(gone_sent_, gone_.size())),
                gone_.end());
    gone_sent_ = gone_.size();
    faults.swap(fault_outbox_);
  }
  for (const auto& name : byes) {
    mrslam::participant_t bye{};
    bye.utime = last_utime_;
    bye.participant = name;
    bye.kind = mrslam::participant_t::KIND_BYE;
    node_->Publish(lcmio::kParticipantsChannel, &bye);
  }
  for (const auto& f : faults) {
    mrslam::fault_t msg{};
    msg.utime = last_utime_;
    msg.source = kParticipantName;
    msg.kind = f.kind;
    msg.subject = f.subject;
    msg.detail = f.detail;
    node_->Publish(lcmio::kFaultChannel, &msg);
  }
}

void RunMonitor::AwaitJoin(const std::string& participant) {
  if (!config_.lockstep) return;
  std::lock_guard<std::mutex> lock(mutex_);
  awaiting_join_.insert(participant);
  join_deadline_wall_s_ = WallSeconds() + config_.join_wait_s;
  node_->HoldAcks();
}

void RunMonitor::ReleaseJoinedClock(double wall_s) {
  std::vector<std::string> late;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!node_->acks_held()) return;
    if (!awaiting_join_.empty() && wall_s < join_deadline_wall_s_) return;
    late.assign(awaiting_join_.begin(), awaiting_join_.end());
    awaiting_join_.clear();
  }
  for (const auto& name : late) {
    std::cerr << "mrslam run: " << name << " has not joined the clock after " << config_.join_wait_s
              << " s; the run goes on without waiting for it\n";
  }
  node_->ReleaseAcks();
}

void RunMonitor::ForgetGone(const std::string& participant) {
  std::lock_guard<std::mutex> lock(mutex_);
  gone_.erase(std::remove(gone_.begin(), gone_.end(), participant), gone_.end());
  gone_sent_ = std::min(gone_sent_, gone_.size());
}

void RunMonitor::AnnounceFault(const std::string& kind, const std::string& subject,
                               const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  fault_outbox_.push_back({kind, subject, detail});
}

void RunMonitor::Stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  log_.reset();  // flushes and closes the log
}

void RunMonitor::AnnounceGone(const std::string& participant) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::find(gone_.begin(), gone_.end(), participant) == gone_.end()) {
    gone_.push_back(participant);
  }
}

void RunMonitor::RecordTo(const std::string& log_path) {
  log_ = std::make_unique<lcm::LogFile>(log_path, "w");
  if (!log_->good()) throw std::runtime_error("cannot write LCM log " + log_path);
}

void RunMonitor::Count(const std::string& channel, const void* data, int size) {
  int64_t utime = 0, run_id = 0;
  lcmio::PeekHeader(data, size, &utime, &run_id);
  std::lock_guard<std::mutex> lock(mutex_);
  if (log_) {
    lcm::LogEvent event;
    event.eventnum = static_cast<int64_t>(logged_events_);
    event.timestamp = std::chrono::duration_cast<std::chrono::microseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count();
    event.channel = channel;
    event.datalen = size;
    event.data = const_cast<void*>(data);
    if (log_->writeEvent(&event) == 0) ++logged_events_;
  }
  ChannelStats& stats = channels_[channel];
  ++stats.messages;
  stats.bytes += size;
  if (utime > last_utime_) last_utime_ = utime;
  if (channel == lcmio::kFaultChannel) return;
  const auto drop_it = drops_.find(channel);
  if (drop_it != drops_.end()) {
    // Maps and statuses are full snapshots: the next one carries what the lost one did.
    drop_it->second.recovered += drop_it->second.outstanding;
    drop_it->second.outstanding = 0;
  }
  if (channel == lcmio::kClockChannel && evaluator_ && utime * 1e-6 >= next_coverage_s_) {
    SampleCoverage(utime * 1e-6);
    next_coverage_s_ = utime * 1e-6 + config_.coverage_period_s;
  }
}

// The handlers take the lock themselves: each runs after Count, in a call of its own.
void RunMonitor::SubscribeTeamChannels() {
  // Unheld: while the launcher holds its acknowledgement no new tick comes to deliver them.
  node_->SubscribeUnheld<mrslam::participant_t>(lcmio::kParticipantsChannel,
                                                [this](const mrslam::participant_t& p) {
                                                  if (p.kind != mrslam::participant_t::KIND_HELLO)
                                                    return;
                                                  {
                                                    std::lock_guard<std::mutex> lock(mutex_);
                                                    awaiting_join_.erase(p.participant);
                                                  }
                                                  ReleaseJoinedClock(WallSeconds());
                                                });
  node_->SubscribeUnheld<mrslam::fault_t>(lcmio::kFaultChannel,
                                          [this](const mrslam::fault_t& fault) {
                                            std::lock_guard<std::mutex> lock(mutex_);
                                            HandleFault(fault);
                                          });
  node_->SubscribeUnheld<mrslam::occupancy_grid_t>(
      lcmio::kMergedMapChannel, [this](const mrslam::occupancy_grid_t& msg) {
        std::lock_guard<std::mutex> lock(mutex_);
        // A bad grid throws: the subscription counts it (handler_errors) and drops it.
        merged_map_ = lcmio::GridFromMessage(msg, lcmio::kMergedMapChannel);
        merged_group_ = msg.robot;
        has_merged_map_ = true;
      });
  node_->SubscribeUnheld<mrslam::map_transform_set_t>(
      lcmio::kMapTransformsChannel, [this](const mrslam::map_transform_set_t& set) {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& t : set.transforms) {
          auto it = tracks_.find(t.robot);
          if (it == tracks_.end()) continue;
          it->second.merged = t.valid;
          it->second.group = t.group;
          it->second.to_global = Rigid2(t.x, t.y, t.theta);
          it->second.similarity = t.similarity;
        }
        UpdatePlacements(set.utime * 1e-6);
      });
  node_->SubscribeUnheld<mrslam::merge_attempt_t>(lcmio::kMergeAttemptChannel,
                                                  [this](const mrslam::merge_attempt_t& attempt) {
                                                    std::lock_guard<std::mutex> lock(mutex_);
                                                    ++merge_attempts_;
                                                    merge_accepted_ += attempt.accepted ? 1 : 0;
                                                    merge_times_ms_.push_back(attempt.time_ms);
                                                  });
  node_->SubscribeUnheld<mrslam::exploration_status_t>(
      lcmio::kExplorationStatusChannel, [this](const mrslam::exploration_status_t& status) {
        if (status.finished) exploration_finished_ = true;
      });
  node_->SubscribeUnheld<mrslam::frontier_set_t>(
      lcmio::kFrontiersChannel, [this](const mrslam::frontier_set_t& msg) { KeepFrontiers(msg); });
}

void RunMonitor::KeepFrontiers(const mrslam::frontier_set_t& msg) {
  FrontierSet set;
  set.utime = msg.utime;
  set.offered = static_cast<int>(msg.xs.size());
  const size_t n = std::min(
      {msg.left_xs.size(), msg.left_ys.size(), msg.left_sizes.size(), msg.left_reasons.size()});
  for (size_t i = 0; i < n; ++i) {
    set.left.push_back(
        {Eigen::Vector2d(msg.left_xs[i], msg.left_ys[i]), msg.left_sizes[i], msg.left_reasons[i]});
  }
  std::lock_guard<std::mutex> lock(mutex_);
  frontier_sets_[msg.map] = std::move(set);
}

namespace {

// A robot moves about 0.2 m in half a second, a twentieth of its laser's reach: scans that
// far apart leave hardly a gap in what the lasers saw (the office: 99.89 % seen against
// 99.94 % known), and cost the launcher a fifth of every scan of a 10 Hz laser.
constexpr int64_t kLaserCoveragePeriodUs = 500000;

}  // namespace

void RunMonitor::AddToLaserCoverage(RobotTrack* track, const mrslam::laser_scan_t& scan) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (track->last_laser_utime >= 0 &&
      scan.utime - track->last_laser_utime < kLaserCoveragePeriodUs) {
    return;
  }
  // The truth nearest the scan, within half a scan period of 10 Hz; none yet: a later scan.
  const auto& truths = track->ground_truth;
  auto truth = truths.lower_bound(scan.utime);
  if (truth == truths.end() || (truth != truths.begin() &&
                                scan.utime - std::prev(truth)->first < truth->first - scan.utime)) {
    if (truth == truths.begin()) return;
    truth = std::prev(truth);
  }
  if (std::abs(truth->first - scan.utime) > 50000) return;
  track->last_laser_utime = scan.utime;
  laser_coverage_->AddScan(truth->second, scan.angle_min, scan.angle_increment, scan.range_max,
                           scan.ranges);
}

void RunMonitor::SubscribeRobotChannels(const std::string& robot) {
  RobotTrack* track = &tracks_.at(robot);
  if (laser_coverage_) {
    node_->SubscribeUnheld<mrslam::laser_scan_t>(
        lcmio::ScanChannel(robot),
        [this, track](const mrslam::laser_scan_t& scan) { AddToLaserCoverage(track, scan); });
  }
  node_->SubscribeUnheld<mrslam::odometry_t>(
      lcmio::GroundTruthChannel(robot), [this, track](const mrslam::odometry_t& truth) {
        std::lock_guard<std::mutex> lock(mutex_);
        track->ground_truth[truth.utime] = Rigid2(truth.x, truth.y, truth.theta);
      });
  node_->SubscribeUnheld<mrslam::pose2d_cov_t>(
      lcmio::PoseChannel(robot), [this, track](const mrslam::pose2d_cov_t& pose) {
        std::lock_guard<std::mutex> lock(mutex_);
        track->slam_pose[pose.utime] = Rigid2(pose.x, pose.y, pose.theta);
      });
  const std::string map_channel = lcmio::MapChannel(robot);
  node_->SubscribeUnheld<mrslam::occupancy_grid_t>(
      map_channel, [this, track, map_channel](const mrslam::occupancy_grid_t& msg) {
        std::lock_guard<std::mutex> lock(mutex_);
        // A bad grid throws: the subscription counts it (handler_errors) and drops it.
        track->map = lcmio::GridFromMessage(msg, map_channel);
        track->has_map = true;
      });
  node_->SubscribeUnheld<mrslam::robot_status_t>(
      lcmio::StatusChannel(robot), [this, track](const mrslam::robot_status_t& status) {
        std::lock_guard<std::mutex> lock(mutex_);
        track->last_state = status.state;
        track->last_state_name = lcmio::RobotStateName(status.state);
        track->dtrav = status.dtrav;
      });
}

void RunMonitor::HandleFault(const mrslam::fault_t& fault) {
  if (fault.kind == lcmio::kMessageCountsFault) {
    // A process's running totals, not an event: the last report replaces the one before.
    // A bad report throws: the subscription counts it (handler_errors) and drops it.
    process_counts_[fault.source] = lcmio::CountsFromJson(fault.detail, lcmio::kFaultChannel);
    return;
  }
  if (fault.kind == "message_dropped") {
    DropStats& d = drops_[fault.subject];
    ++d.dropped;
    ++d.outstanding;
    return;
  }
  if (fault.kind == "robot_failed") {
    // The decision-maker's verdict (reported failure, or silent past its timeout) outlives
    // the robot's last status, which a dead robot never updates.
    const auto it = tracks_.find(fault.subject);
    if (it != tracks_.end()) it->second.last_state_name = "failure";
  }
  fault_events_.push_back({{"t", fault.utime * 1e-6},
                           {"source", fault.source},
                           {"kind", fault.kind},
                           {"subject", fault.subject},
                           {"detail", fault.detail}});
}

std::vector<PlacedGrid> RunMonitor::TeamMaps() const {
  std::vector<PlacedGrid> maps;
  // The global map's frame is the map frame of its first merged robot (name order).
  bool placed_global = false;
  if (has_merged_map_) {
    for (size_t i = 0; i < robots_.size(); ++i) {
      const RobotTrack& t = tracks_.at(robots_[i]);
      if (!t.merged) continue;
      // world <- robot map (its start pose) <- global (inverse of robot -> global).
      maps.push_back({&merged_map_, config_.starts[i] * t.to_global.inverse()});
      placed_global = true;
      break;
    }
  }
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotTrack& t = tracks_.at(robots_[i]);
    if (!t.has_map || (placed_global && t.merged)) continue;
    maps.push_back({&t.map, config_.starts[i]});
  }
  return maps;
}

namespace {

// How far a robot's latest SLAM pose is from the truth (its map frame placed at its true
// start): the drift that a correct merge of its map inherits.
PlacementError LatestSlamDrift(const RunMonitor::RobotTrack& track, const Rigid2& start) {
  PlacementError drift{0.0, 0.0};
  if (track.slam_pose.empty() || track.ground_truth.empty()) return drift;
  const auto& [utime, pose] = *track.slam_pose.rbegin();
  auto truth = track.ground_truth.lower_bound(utime);
  if (truth == track.ground_truth.end()) truth = std::prev(truth);
  const Rigid2 error = truth->second.inverse() * (start * pose);
  drift.distance_m = error.translation().norm();
  drift.angle_deg = std::abs(NormalizeAngle(error.angle())) * 180.0 / M_PI;
  return drift;
}

}  // namespace

void RunMonitor::UpdatePlacements(double time_s) {
  std::vector<Rigid2> to_global;
  std::vector<bool> merged;
  size_t reference = robots_.size();
  for (size_t i = 0; i < robots_.size(); ++i) {
    to_global.push_back(tracks_.at(robots_[i]).to_global);
    merged.push_back(tracks_.at(robots_[i]).merged);
    if (merged.back() && reference == robots_.size()) reference = i;
  }
  const std::vector<PlacementError> errors =
      ComputePlacementErrors(config_.starts, to_global, merged);
  const PlacementError reference_drift =
      reference < robots_.size()
          ? LatestSlamDrift(tracks_.at(robots_[reference]), config_.starts[reference])
          : PlacementError{0.0, 0.0};
  for (size_t i = 0; i < robots_.size() && i < errors.size(); ++i) {
    RobotTrack& t = tracks_.at(robots_[i]);
    t.placement = errors[i];
    t.wrong_now = false;
    if (errors[i].distance_m < 0) continue;
    t.max_placement_error_m = std::max(t.max_placement_error_m, errors[i].distance_m);
    t.max_placement_error_deg = std::max(t.max_placement_error_deg, errors[i].angle_deg);
    // A merge is wrong when the placement is off by more than what the two robots' own SLAM
    // drift explains (the merger aligns the maps as they are, drift included).
    const PlacementError drift = LatestSlamDrift(t, config_.starts[i]);
    t.wrong_now = errors[i].distance_m >
                      config_.wrong_placement_m + drift.distance_m + reference_drift.distance_m ||
                  errors[i].angle_deg >
                      config_.wrong_placement_deg + drift.angle_deg + reference_drift.angle_deg;
    if (!t.ever_wrong && t.wrong_now) {
      t.ever_wrong = true;
      t.first_wrong_time_s = time_s;
    }
  }
}

void RunMonitor::SampleCoverage(double time_s) {
  CoverageSample sample;
  sample.time_s = time_s;
  const std::vector<PlacedGrid> team_maps = TeamMaps();
  sample.team = evaluator_->Coverage(team_maps);
  sample.team_connected_free = evaluator_->ConnectedFreeCoverage(team_maps);
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotTrack& t = tracks_.at(robots_[i]);
    sample.per_robot.push_back(t.has_map ? evaluator_->Coverage({{&t.map, config_.starts[i]}})
                                         : 0.0);
  }
  coverage_.push_back(sample);
}

bool RunMonitor::WriteTrajectories(const std::string& dir) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  for (const auto& robot : robots_) {
    const RobotTrack& t = tracks_.at(robot);
    // As ComputeAte: the map frame is the robot's start pose, its first ground-truth pose.
    const Rigid2 map_from_world =
        t.ground_truth.empty() ? Rigid2() : t.ground_truth.begin()->second.inverse();
    std::ofstream estimate(dir + "/" + robot + ".tum");
    estimate << TumTrajectory(t.slam_pose, Rigid2());
    std::ofstream truth(dir + "/" + robot + ".truth.tum");
    truth << TumTrajectory(t.ground_truth, map_from_world);
    if (!estimate.flush() || !truth.flush()) return false;
  }
  return true;
}

void RunMonitor::WriteMaps(const std::string& dir) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::filesystem::create_directories(dir);
  nlohmann::json transforms = nlohmann::json::object();
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotTrack& t = tracks_.at(robots_[i]);
    if (t.has_map) SaveMapServerPair(t.map, dir + "/" + robots_[i]);
    transforms[robots_[i]] = {
        {"map_to_global",
         t.merged ? nlohmann::json({t.to_global.x(), t.to_global.y(), t.to_global.angle()})
                  : nlohmann::json(nullptr)},
        {"similarity", t.similarity},
        {"true_start_pose",
         {config_.starts[i].x(), config_.starts[i].y(), config_.starts[i].angle()}}};
  }
  if (has_merged_map_) SaveMapServerPair(merged_map_, dir + "/merged");
  nlohmann::json out = {{"global_frame", "the map frame of the first merged robot, by name"},
                        {"global_group", has_merged_map_ ? merged_group_ : ""},
                        {"robots", transforms}};
  std::ofstream transforms_file(dir + "/transforms.json");
  transforms_file << out.dump(2) << "\n";
  if (!transforms_file.flush())
    throw std::runtime_error("cannot write " + dir + "/transforms.json");
}

bool RunMonitor::WriteCoverageMap(const std::string& png_path) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!evaluator_) return false;
  cv::Mat image = evaluator_->CoverageImage(TeamMaps());
  const GridGeometry& g = evaluator_->geometry();
  for (const auto& [map, set] : LatestFrontierSets()) {
    const Rigid2 world = WorldFromMap(map);
    for (const LeftFrontier& f : set->left) {
      const Eigen::Vector2i cell = g.CellOf(world * f.position);
      const cv::Point centre(cell.x(), g.height - 1 - cell.y());
      cv::circle(image, centre, std::max(3, g.width / 200), cv::Scalar(200, 90, 0), 1, cv::LINE_AA);
    }
  }
  bool written = false;
  try {
    written = cv::imwrite(png_path, image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw std::runtime_error("cannot write " + png_path);
  return true;
}

std::string RunMonitor::ProgressLine(double wall_elapsed_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = last_utime_ * 1e-6;
  int merged = 0;
  for (const auto& [name, track] : tracks_) merged += track.merged ? 1 : 0;
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << "t=" << t << " s  coverage ";
  if (coverage_.empty()) {
    out << "–";
  } else {
    out << coverage_.back().team * 100.0 << "%";
  }
  out << "  merged " << merged << "/" << robots_.size() << "  speed "
      << (wall_elapsed_s > 0 ? t / wall_elapsed_s : 0.0) << "x";
  return out.str();
}

nlohmann::json RunMonitor::ChannelsJson(double seconds) const {
  nlohmann::json channels = nlohmann::json::object();
  for (const auto& [name, stats] : channels_) {
    channels[name] = {{"messages", stats.messages},
                      {"bytes", stats.bytes},
                      {"kbps", stats.bytes / 1000.0 / seconds}};
  }
  return channels;
}

nlohmann::json RunMonitor::RobotsJson(double seconds) const {
  nlohmann::json robots = nlohmann::json::object();
  for (const auto& robot : robots_) {
    const RobotTrack& track = tracks_.at(robot);
    nlohmann::json r;
    const AteResult ate = ComputeAte(track.ground_truth, track.slam_pose);
    r["ate_rmse_m"] = ate.samples > 0 ? nlohmann::json(ate.rmse_m) : nlohmann::json(nullptr);
    r["ate_max_m"] = ate.samples > 0 ? nlohmann::json(ate.max_m) : nlohmann::json(nullptr);
    r["ate_samples"] = ate.samples;
    const NearStart near = TimeNearStart(track.ground_truth, config_.near_start_m);
    r["near_start_s"] = near.seconds;
    r["left_start"] = near.left;
    const auto map_it = channels_.find(lcmio::MapChannel(robot));
    r["map_kbps"] = map_it == channels_.end() ? 0.0 : map_it->second.bytes / 1000.0 / seconds;
    r["state"] = track.last_state_name.empty() ? nlohmann::json(nullptr)
                                               : nlohmann::json(track.last_state_name);
    robots[robot] = r;
  }
  return robots;
}

namespace {

// The reachable area no map knows at the end: its total, and its largest pieces.
nlohmann::json MissedJson(const std::vector<MissedRegion>& regions) {
  const size_t kListed = 10;
  double total_m2 = 0.0;
  nlohmann::json largest = nlohmann::json::array();
  for (const MissedRegion& r : regions) {
    total_m2 += r.area_m2;
    if (largest.size() == kListed) continue;
    largest.push_back({{"area_m2", r.area_m2},
                       {"world_x", r.centroid.x()},
                       {"world_y", r.centroid.y()},
                       {"min", {r.min_corner.x(), r.min_corner.y()}},
                       {"max", {r.max_corner.x(), r.max_corner.y()}}});
  }
  return {{"area_m2", total_m2}, {"regions", regions.size()}, {"largest", largest}};
}

}  // namespace

void RunMonitor::AddCoverage(nlohmann::json* json) const {
  (*json)["coverage"] = coverage_.back().team;
  (*json)["coverage_connected_free"] = coverage_.back().team_connected_free;
  (*json)["t90_s"] = nullptr;
  for (const auto& sample : coverage_) {
    if (sample.team >= 0.9) {
      (*json)["t90_s"] = sample.time_s;
      break;
    }
  }
  (*json)["coverage_missed"] = MissedJson(evaluator_->MissedRegions(TeamMaps()));
  (*json)["coverage_seen"] = evaluator_->SeenShare(*laser_coverage_);
  const double error = evaluator_->ReconstructionError(TeamMaps());
  (*json)["reconstruction_error_m"] = error >= 0 ? nlohmann::json(error) : nlohmann::json(nullptr);
  nlohmann::json series = nlohmann::json::array();
  for (const auto& sample : coverage_) {
    series.push_back({{"t", sample.time_s},
                      {"team", sample.team},
                      {"team_connected_free", sample.team_connected_free},
                      {"robots", sample.per_robot}});
  }
  (*json)["coverage_series"] = series;
  // Own maps at their true placements: what each robot's map shares with its teammates'.
  std::vector<PlacedGrid> own_maps;
  std::vector<size_t> owner;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotTrack& t = tracks_.at(robots_[i]);
    if (!t.has_map) continue;
    own_maps.push_back({&t.map, config_.starts[i]});
    owner.push_back(i);
  }
  const std::vector<double> overlap_m2 = evaluator_->OverlapWithOthers(own_maps);
  for (size_t i = 0; i < robots_.size(); ++i) {
    nlohmann::json& r = (*json)["robots"][robots_[i]];
    r["coverage"] = coverage_.back().per_robot[i];
    r["merged"] = tracks_.at(robots_[i]).merged;
    r["overlap_with_team_m2"] = 0.0;
  }
  for (size_t k = 0; k < owner.size(); ++k) {
    (*json)["robots"][robots_[owner[k]]]["overlap_with_team_m2"] = overlap_m2[k];
  }
}

nlohmann::json RunMonitor::AddPlacementsAndMerge(nlohmann::json* json) const {
  int wrong_ever = 0, wrong_now = 0;
  for (const auto& robot : robots_) {
    const RobotTrack& t = tracks_.at(robot);
    const auto or_null = [](double v) { return v >= 0 ? nlohmann::json(v) : nlohmann::json(); };
    nlohmann::json& r = (*json)["robots"][robot];
    r["placement_error_m"] = or_null(t.placement.distance_m);
    r["placement_error_deg"] = or_null(t.placement.angle_deg);
    r["placement_error_max_m"] = or_null(t.max_placement_error_m);
    r["placement_error_max_deg"] = or_null(t.max_placement_error_deg);
    r["wrong_merge_time_s"] = or_null(t.first_wrong_time_s);
    wrong_ever += t.ever_wrong ? 1 : 0;
    wrong_now += t.wrong_now ? 1 : 0;
  }
  std::vector<double> times = merge_times_ms_;
  std::sort(times.begin(), times.end());
  return {{"attempts", merge_attempts_},
          {"accepted", merge_accepted_},
          {"median_ms",
           times.empty() ? nlohmann::json(nullptr) : nlohmann::json(times[times.size() / 2])},
          {"max_ms", times.empty() ? nlohmann::json(nullptr) : nlohmann::json(times.back())},
          {"global_group", merged_group_},
          {"wrong_merges", wrong_ever},
          {"wrong_at_end", wrong_now}};
}

// A group's global frame is the map frame of the member placed with the identity (the
// merger's reference); failing that, of the member placed closest to it.
Rigid2 RunMonitor::WorldFromMap(const std::string& map) const {
  const auto robot = std::find(robots_.begin(), robots_.end(), map);
  if (robot != robots_.end()) return config_.starts[robot - robots_.begin()];
  double best = 1e300;
  Rigid2 world = Rigid2::Identity();
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotTrack& t = tracks_.at(robots_[i]);
    if (!t.merged || t.group != map) continue;
    const double offset = t.to_global.translation().norm() + std::abs(t.to_global.angle());
    if (offset < best) {
      best = offset;
      world = config_.starts[i] * t.to_global.inverse();
    }
  }
  return world;
}

std::vector<std::pair<std::string, const RunMonitor::FrontierSet*>> RunMonitor::LatestFrontierSets()
    const {
  int64_t newest = 0;
  for (const auto& [map, set] : frontier_sets_) newest = std::max(newest, set.utime);
  std::vector<std::pair<std::string, const FrontierSet*>> latest;
  for (const auto& [map, set] : frontier_sets_) {
    if (set.utime == newest) latest.emplace_back(map, &set);
  }
  return latest;
}

nlohmann::json RunMonitor::FrontiersJson() const {
  if (frontier_sets_.empty()) return nullptr;  // no decide in this run (wander, log robots)
  const auto latest = LatestFrontierSets();
  int offered = 0;
  nlohmann::json by_reason = nlohmann::json::object();
  nlohmann::json items = nlohmann::json::array();
  double resolution = 0.0;  // the maps' (the robots' SLAM maps share one resolution)
  for (const auto& [robot, track] : tracks_) {
    if (track.has_map) resolution = track.map.resolution();
  }
  for (const auto& [map, set] : latest) {
    offered += set->offered;
    const Rigid2 world = WorldFromMap(map);
    for (const LeftFrontier& f : set->left) {
      const Eigen::Vector2d w = world * f.position;
      by_reason[f.reason] = by_reason.value(f.reason, 0) + 1;
      items.push_back({{"map", map},
                       {"reason", f.reason},
                       {"cells", f.cells},
                       {"size_m", f.cells * resolution},
                       {"x", f.position.x()},
                       {"y", f.position.y()},
                       {"world_x", w.x()},
                       {"world_y", w.y()}});
    }
  }
  return {{"offered", offered},
          {"left", items.size()},
          {"left_by_reason", by_reason},
          {"left_items", items},
          {"time_s", latest.front().second->utime * 1e-6}};
}

nlohmann::json RunMonitor::MessagesJson() const {
  uint64_t dropped = 0, recovered = 0;
  nlohmann::json by_channel = nlohmann::json::object();
  for (const auto& [channel, d] : drops_) {
    dropped += d.dropped;
    recovered += d.recovered;
    by_channel[channel] = {{"dropped", d.dropped}, {"recovered", d.recovered}};
  }
  // What receivers refused (undecodable, another run's, ...), as each process last reported.
  std::map<std::string, lcmio::NodeCounters> counts = process_counts_;
  counts[kParticipantName] = node_->counters();
  lcmio::NodeCounters total;
  nlohmann::json by_process = nlohmann::json::object();
  for (const auto& [name, c] : counts) {
    by_process[name] = CountsJson(c);
    total.decode_errors += c.decode_errors;
    total.foreign_run += c.foreign_run;
    total.handler_errors += c.handler_errors;
    total.wrong_robot += c.wrong_robot;
  }
  return {{"dropped", dropped},
          {"recovered", recovered},
          {"by_channel", by_channel},
          {"undecodable", total.decode_errors},
          {"foreign_run", total.foreign_run},
          {"handler_errors", total.handler_errors},
          {"wrong_robot", total.wrong_robot},
          {"by_process", by_process}};
}

nlohmann::json RunMonitor::Summary(double sim_seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (evaluator_) SampleCoverage(sim_seconds);
  nlohmann::json json;
  const double seconds = std::max(sim_seconds, 1e-9);
  json["channels"] = ChannelsJson(seconds);
  json["robots"] = RobotsJson(seconds);
  int stuck = 0;
  for (const auto& r : json["robots"]) {
    if (r.value("near_start_s", 0.0) > config_.stuck_near_start_s) ++stuck;
  }
  json["stuck_near_start"] = {{"robots", stuck},
                              {"radius_m", config_.near_start_m},
                              {"after_s", config_.stuck_near_start_s}};
  // Coverage, T90 and reconstruction error, from the final sample and the series.
  if (evaluator_ && !coverage_.empty()) AddCoverage(&json);
  json["merge"] = AddPlacementsAndMerge(&json);
  json["frontiers_at_end"] = FrontiersJson();
  json["foreign_messages"] = node_->counters().foreign_run;
  json["messages"] = MessagesJson();
  json["faults"] = fault_events_;
  return json;
}

}  // namespace mrslam::launcher
