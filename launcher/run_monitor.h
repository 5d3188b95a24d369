#ifndef MRSLAM_LAUNCHER_RUN_MONITOR_H_
#define MRSLAM_LAUNCHER_RUN_MONITOR_H_

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mrslam/fault_t.hpp>
#include <mrslam/frontier_set_t.hpp>
#include <mrslam/laser_scan_t.hpp>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "launcher/laser_coverage.h"
#include "launcher/run_evaluator.h"
#include "lcmio/node.h"

namespace mrslam::launcher {

// What the launcher learns by listening to a run: bytes per channel, the robots' states, and
// the trajectories that ATE is computed from. In lockstep it takes part in the clock as
// "launcher", so that the report misses no message however fast the sim runs.
class RunMonitor {
 public:
  struct Config {
    std::string lcm_url;
    int64_t run_id = 0;
    bool lockstep = true;
    std::vector<std::string> robots;
    std::vector<Rigid2> starts;  // true start poses: each robot's map frame in the world
    const OccupancyGrid* floor_plan = nullptr;  // for coverage and reconstruction error
    bool unknown_is_wall = true;
    bool unknown_is_unseen = false;  // RunEvaluatorOptions': log robots' runs
    double robot_radius_m = 0.177;   // the robots', for the reachable area
    double coverage_period_s = 1.0;  // sim seconds between coverage samples
    // A robot placed in the global map farther than this from its true pose, beyond the SLAM
    // drift of it and of the global frame's robot, is a wrong merge.
    double wrong_placement_m = 0.5;
    double wrong_placement_deg = 5.0;
    // A robot that stays within near_start_m of its start for longer than stuck_near_start_s
    // is counted as stuck there (robots_stuck_near_start).
    double near_start_m = 2.0;
    double stuck_near_start_s = 30.0;
    // How long the clock waits for a restarted participant to join (wall s): less than the
    // sim's participant timeout, after which it would drop the launcher itself.
    double join_wait_s = 5.0;
  };
  explicit RunMonitor(const Config& config);
  static constexpr const char* kParticipantName = "launcher";
  // Records every message of the run into an LCM event log (readable by lcm-logplayer).
  // Throws std::runtime_error when the file cannot be opened.
  void RecordTo(const std::string& log_path);
  uint64_t logged_events() const { return logged_events_; }
  ~RunMonitor();
  RunMonitor(const RunMonitor&) = delete;
  RunMonitor& operator=(const RunMonitor&) = delete;

  void Start();
  void Stop();

  struct ChannelStats {
    uint64_t messages = 0;
    uint64_t bytes = 0;
  };
  struct RobotTrack {
    std::map<int64_t, Rigid2> ground_truth;  // by utime
    std::map<int64_t, Rigid2> slam_pose;     // in the robot's own map frame
    int last_state = -1;
    std::string last_state_name;
    double dtrav = 0.0;
    OccupancyGrid map;  // latest own map, in its map frame
    bool has_map = false;
    bool merged = false;  // placed in the global map
    std::string group;    // its group in the latest transforms
    Rigid2 to_global;
    double similarity = 0.0;
    PlacementError placement;             // now; negative while not merged
    double max_placement_error_m = -1.0;  // the worst while merged
    double max_placement_error_deg = -1.0;
    bool wrong_now = false;   // placed wrong by the latest transforms
    bool ever_wrong = false;  // was placed wrong at some time
    double first_wrong_time_s = -1.0;
    int64_t last_laser_utime = -1;  // the last scan LaserCoverage took
  };
  struct CoverageSample {
    double time_s = 0.0;
    double team = 0.0;
    double team_connected_free = 0.0;  // RunEvaluator::ConnectedFreeCoverage
    std::vector<double> per_robot;
  };

  int64_t last_utime() const { return last_utime_; }
  bool exploration_finished() const { return exploration_finished_; }
  // A JSON snapshot: channels, per-robot fields, ATE, coverage, merge figures, and the
  // messages every process dropped (its own count, as it last reported it on FAULTS; the
  // launcher's from its node). sim_seconds scales kB/s.
  nlohmann::json Summary(double sim_seconds);
  // Writes each robot's last map and the global map as map_server pairs, plus
  // transforms.json, into dir. Throws (naming the file) when one cannot be written.
  void WriteMaps(const std::string& dir) const;
  // Writes the floor plan with the reachable area the team's maps know and the area they do
  // not (RunEvaluator::CoverageImage), the frontiers left ringed in blue, as a PNG. Returns
  // false when the run has no floor plan; throws (naming the file) when it cannot be written.
  bool WriteCoverageMap(const std::string& png_path) const;
  // Writes dir/NAME.tum (the SLAM estimate) and dir/NAME.truth.tum (ground truth) of every
  // robot, TUM format, both in the robot's map frame (its true start pose), the frame of the
  // report's ATE. Returns false when a file cannot be written.
  bool WriteTrajectories(const std::string& dir) const;
  // Says BYE on behalf of a participant whose process ended, so that the sim neither waits
  // for it at start-up nor for its acknowledgements. Repeated until ForgetGone (a restart).
  void AnnounceGone(const std::string& participant);
  void ForgetGone(const std::string& participant);
  // Holds the clock (the launcher's acknowledgements) until `participant`, about to be
  // restarted, has said hello, or join_wait_s passed: a restart then happens at the same
  // simulated time however long the process takes to start. Call before starting it; safe
  // from any thread.
  void AwaitJoin(const std::string& participant);
  // Publishes a fault_t on FAULTS (source "launcher") from the monitor's thread, soon.
  void AnnounceFault(const std::string& kind, const std::string& subject,
                     const std::string& detail);
  // Called on the monitor's thread for every clock tick with its simulation time, before the
  // launcher acknowledges the tick: what it does happens at that tick. Set before Start().
  void SetTickCallback(std::function<void(double time_s)> callback) {
    tick_callback_ = std::move(callback);
  }

  // One line for the terminal: sim time, coverage, merge state, speed factor.
  std::string ProgressLine(double wall_elapsed_s) const;

 private:
  // Every message of the run: bytes per channel, the log, the coverage samples at clock ticks.
  void Count(const std::string& channel, const void* data, int size);
  void SubscribeTeamChannels();
  void SubscribeRobotChannels(const std::string& robot);
  // Casts a robot's scan from its true pose into laser_coverage_, at most once per
  // kLaserCoveragePeriodUs of its scans; the truth must have arrived. Takes the lock.
  void AddToLaserCoverage(RobotTrack* track, const mrslam::laser_scan_t& scan);
  // FAULTS: drops are counted per channel; everything else is kept as an event. Caller holds
  // mutex_.
  void HandleFault(const mrslam::fault_t& fault);
  // Sends queued BYEs and faults; on the monitor's thread only (the Node is not thread-safe).
  void FlushOutbox(bool repeat_byes);
  // Releases the clock once every awaited participant has joined or the wait timed out; on
  // the monitor's thread only.
  void ReleaseJoinedClock(double wall_s);
  // The team's knowledge placed in the world: the global map through its reference robot,
  // and every robot's own map that is not in it. Caller holds mutex_.
  std::vector<PlacedGrid> TeamMaps() const;
  void SampleCoverage(double time_s);
  // Scores every robot's placement against ground truth. Caller holds mutex_.
  void UpdatePlacements(double time_s);
  // The parts of Summary; the caller holds mutex_.
  nlohmann::json ChannelsJson(double seconds) const;
  nlohmann::json RobotsJson(double seconds) const;
  void AddCoverage(nlohmann::json* summary) const;  // needs a coverage sample
  // Adds each robot's placement errors to summary and returns the merge figures.
  nlohmann::json AddPlacementsAndMerge(nlohmann::json* summary) const;
  nlohmann::json MessagesJson() const;
  // The frontiers of decide's latest round: how many are still offered, and every one left
  // (no robot sent there) with its reason, in its map's frame and in the world.
  nlohmann::json FrontiersJson() const;
  void KeepFrontiers(const mrslam::frontier_set_t& msg);  // takes the lock
  Rigid2 WorldFromMap(const std::string& map) const;      // a robot's map, or a group's

  std::unique_ptr<lcmio::Node> node_;
  std::unique_ptr<lcm::LogFile> log_;
  uint64_t logged_events_ = 0;
  Config config_;
  std::vector<std::string> robots_;
  std::unique_ptr<RunEvaluator> evaluator_;
  std::unique_ptr<LaserCoverage> laser_coverage_;  // with the evaluator
  OccupancyGrid merged_map_;
  bool has_merged_map_ = false;
  std::string merged_group_;
  // decide's frontier sets (FRONTIERS) of its latest round, by map; guarded by mutex_.
  struct LeftFrontier {
    Eigen::Vector2d position;  // in the map's frame
    int cells = 0;
    std::string reason;
  };
  struct FrontierSet {
    int64_t utime = 0;
    int offered = 0;
    std::vector<LeftFrontier> left;
  };
  std::map<std::string, FrontierSet> frontier_sets_;
  // The sets of decide's latest round, by map: a robot alone before it merged holds an older
  // one. The caller holds mutex_.
  std::vector<std::pair<std::string, const FrontierSet*>> LatestFrontierSets() const;
  std::vector<CoverageSample> coverage_;
  double next_coverage_s_ = 0.0;
  std::vector<double> merge_times_ms_;
  int merge_attempts_ = 0;
  int merge_accepted_ = 0;
  mutable std::mutex mutex_;
  std::map<std::string, ChannelStats> channels_;
  std::map<std::string, RobotTrack> tracks_;
  std::atomic<int64_t> last_utime_{0};
  std::atomic<bool> exploration_finished_{false};
  std::atomic<bool> running_{false};
  std::vector<std::string> gone_;  // guarded by mutex_
  // Each process's last report of the messages it dropped (FAULTS, kind message_counts).
  std::map<std::string, lcmio::NodeCounters> process_counts_;
  size_t gone_sent_ = 0;                 // how many of gone_ had a BYE already
  std::set<std::string> awaiting_join_;  // restarted, not heard yet; guarded by mutex_
  double join_deadline_wall_s_ = 0.0;
  struct OutgoingFault {
    std::string kind, subject, detail;
  };
  std::vector<OutgoingFault> fault_outbox_;  // guarded by mutex_
  std::function<void(double)> tick_callback_;
  // Messages dropped by their senders (FAULTS "message_dropped"), per channel, and how many
  // of them a later message on the same channel superseded.
  struct DropStats {
    uint64_t dropped = 0;
    uint64_t recovered = 0;
    uint64_t outstanding = 0;  // dropped since the channel's last message
  };
  std::map<std::string, DropStats> drops_;
  nlohmann::json fault_events_ = nlohmann::json::array();
  std::thread thread_;
};

// Absolute trajectory error of a SLAM trajectory (in the robot's map frame, which is its
// start pose) against ground truth, aligned at the start pose. Returns {rmse, max, samples}.
struct AteResult {
  double rmse_m = 0.0;
  double max_m = 0.0;
  size_t samples = 0;
};
AteResult ComputeAte(const std::map<int64_t, Rigid2>& ground_truth,
                     const std::map<int64_t, Rigid2>& estimate);

// How long a robot stayed near where it started: from its first ground-truth pose until it
// was first farther than `radius_m` from it, or until its last pose when it never was.
struct NearStart {
  double seconds = 0.0;
  bool left = false;
};
NearStart TimeNearStart(const std::map<int64_t, Rigid2>& ground_truth, double radius_m);

// TUM trajectory text, a line "t x y z qx qy qz qw" per pose (t in s, z 0, the heading as a
// rotation about z), each pose taken into a frame: frame * pose.
std::string TumTrajectory(const std::map<int64_t, Rigid2>& poses, const Rigid2& frame);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_RUN_MONITOR_H_
