#ifndef MRSLAM_SLAM_SLAM_PROCESSOR_H_
#define MRSLAM_SLAM_SLAM_PROCESSOR_H_

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <vector>

#include "common/beam_directions.h"
#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "slam/line_landmarks.h"
#include "slam/loop_closure.h"
#include "slam/multi_resolution_map.h"
#include "slam/pose_graph.h"
#include "slam/scan_line_smoother.h"
#include "slam/scan_matcher.h"
#include "slam/scan_spacing.h"
#include "slam/scan_to_scan_matcher.h"
#include "slam/sensor_data.h"
#include "slam/slam_state.h"

namespace mrslam {
namespace slam {

// Constraints between a new node and older nodes near it, by point-to-line matching of the
// two raw scans (ScanToScanMatcher), from the graph's current estimate of their relative
// pose. The front end matches each scan against a map that already holds every earlier
// insertion's error; these constraints tie the new node to each older scan directly, so
// that the errors average out instead of adding up (Karto's "nearby chains").
struct LocalConstraintOptions {
  bool enabled = true;         // off: nodes are tied by the sequential constraint only
  double search_radius = 3.0;  // m, between the nodes' optimised poses
  int min_node_gap = 2;        // the previous node is tied by the sequential constraint
  int max_per_node = 6;        // spread evenly over the candidates' ages, oldest first
  // The information is the matcher's (from the raw range noise, and scaled down when its
  // residuals exceed it), times this; under the graph's Cauchy loss. 1 suits the graph with
  // wall landmarks; without them 2 did better (docs/decisions.md).
  double information_scale = 1.0;
  ScanToScanMatcherOptions matcher = MatcherForSmoothedScans();  // the scan-to-scan matcher

  // The line smoother (SlamOptions::line_smoother) has already put wall returns on their
  // lines; fitting the rest (corners, clutter) to local lines only bends them.
  static ScanToScanMatcherOptions MatcherForSmoothedScans() {
    ScanToScanMatcherOptions options;
    options.fit_returns_to_lines = false;
    return options;
  }
};

// Every field can be set from a scenario's `slam:` section under its own name, nested
// structs as nested mappings (slam/slam_options_reader.h).
struct SlamOptions {
  MultiResolutionMapOptions map;  // the map's resolution, levels and log-odds model
  ScanMatcherOptions matcher;     // the front end's scan-to-map matcher
  // Map updates are gated on motion since the last update (Hector: 0.4 m, 0.9 rad; its
  // launch file 0.06 rad). Each insertion adds that pose's error to the map: on the
  // benchmarks 0.3 m / 0.15 rad gave the least drift (0.1 m / 0.06 rad: 40% more).
  double map_update_distance = 0.3;  // m
  double map_update_angle = 0.15;    // rad
  // A beam without a return clears free space up to here (capped at range_max), and
  // marks no endpoint.
  double no_return_clear_distance = 4.0;  // m
  // A beam's misses stop this far short of its return (constant + fraction * range), about
  // twice the range noise (the Hokuyo's 1 cm + 1 %), so that cells the noise may put on
  // either side of a wall see hits only. Otherwise beams ending behind a wall's front cells
  // clear them, and walls drift away from the sensor by a fraction of the noise.
  double miss_margin_constant = 0.02;  // m
  double miss_margin_fraction = 0.02;
  // Returns further than this are not inserted as hits (their noise blurs walls); their
  // beams clear free space up to this range instead. They are still matched.
  double max_insert_range = 100.0;  // m
  // Other robots are moving obstacles. Seen from a robot driving in formation with them,
  // their arcs stay put in its scans; once in the map they hold the match back while the
  // robot moves (exploration runs drifted 0.4-1.8 m this way). A run of returns narrower
  // than max_foreground_cluster_width, in front of both neighbouring beams by at least
  // foreground_cluster_jump (or next to beams without return), is such an obstacle: it is
  // neither matched nor inserted. 0 disables.
  double max_foreground_cluster_width = 0.36;  // m, a robot's diameter (2 x 0.177 m)
  double foreground_cluster_jump = 0.3;        // m
  // Wall returns moved along their beams onto their wall's line, before anything else
  // sees the scan (slam/README.md, "Pipeline"). Off: the raw ranges.
  ScanLineSmootherOptions line_smoother;
  // Scans with fewer valid returns are degenerate: skipped and counted.
  int min_valid_returns = 20;
  // A match that moves the pose further than this from the odometry prediction is
  // rejected: the prediction is kept and the map is not updated.
  double max_correction_distance = 0.5;  // m
  double max_correction_angle = 0.5;     // rad
  // Odometry noise model for the matcher's prior on the motion since the last scan:
  // stddev = floor + fraction * motion (Stage's default odom_error is 3% and 5%). The
  // prior's information is scan_residual_variance / stddev^2, so it weighs against the
  // scan term sum (1 - M)^2 as if each beam's residual had that variance.
  double odometry_translation_fraction = 0.05;
  double odometry_rotation_fraction = 0.05;
  double odometry_min_translation_stddev = 0.005;  // m
  double odometry_min_rotation_stddev = 0.005;     // rad
  double scan_residual_variance = 0.1;
  // Online odometry calibration: the odometry's translation and rotation are scaled by
  // factors fitted (least squares through the origin) to the matched motion of every
  // matched scan, so that a systematic error (Stage's per-run bias, or a wheel a bit
  // larger than its nominal size) stops pulling every match the same way through the
  // prior. The fit starts at factor 1 with the weight of calibration_prior_m of
  // translation and calibration_prior_rad of rotation; the factors stay within
  // [1 / calibration_max_scale, calibration_max_scale], so that a bad fit cannot run away.
  bool calibrate_odometry = true;
  double calibration_prior_m = 0.3;    // m
  double calibration_prior_rad = 0.3;  // rad
  double calibration_max_scale = 1.2;
  // Odometry readings older than this (relative to the newest) are dropped.
  double odometry_buffer_seconds = 5.0;

  // Global SLAM (when loop_closure.enabled): every map insertion becomes a node of a pose
  // graph, holding its scan; consecutive nodes are tied by the front end's relative motion,
  // and loop closures (LoopCloser against scans of older nodes) add robust constraints.
  // After an optimisation that moves a node by more than rebuild_min_translation or
  // rebuild_min_angle, the map is rebuilt from every node at its optimised pose and the
  // current pose follows the newest node's correction. Node 0 stays the map origin.
  LoopClosureOptions loop_closure;  // its `enabled` turns the pose graph off
  // The loop search follows the scans' spacing (ScanSpacing, LoopClosureForScanSpacing):
  // where the odometry's median step between scans exceeds map_update_distance (a sparse
  // log), the candidates' node gap shrinks and the windows grow. A 10 Hz laser never gets
  // there, so the simulator's runs see loop_closure as it is.
  bool adapt_to_scan_spacing = true;
  LocalConstraintOptions local_constraints;  // constraints to nearby older nodes
  // Wall landmarks from the line smoother's pieces (needs line_smoother.enabled and
  // loop_closure.enabled, which holds the pose graph).
  LineLandmarkOptions line_landmarks;
  PoseGraphOptions pose_graph;  // the optimiser's iterations and robust loss
  // Standard deviations of a sequential constraint over the front end's motion between two
  // nodes: translation constant + fraction * distance, rotation constant + fraction * angle
  // turned + per_metre * distance. The front end is locally better than any loop closure
  // (RPE about 1.2 cm per metre); with looser values (1 cm + 2 %, 2 mm·rad + 2 % + 5 mm·rad
  // per m) closures bent the trajectory between them and the office ATE rose by a third.
  double node_translation_stddev = 0.002;  // m
  double node_translation_fraction = 0.01;
  double node_rotation_stddev = 0.001;  // rad
  double node_rotation_fraction = 0.01;
  double node_rotation_per_metre = 0.003;  // rad per m
  double rebuild_min_translation = 0.01;   // m
  double rebuild_min_angle = 0.002;        // rad
  // Between two rebuilds at least this many nodes are inserted, unless a node moved by more
  // than rebuild_urgent_translation / rebuild_urgent_angle. Until then the front end keeps
  // matching in the map it has, and the published pose carries the newest node's
  // correction.
  int rebuild_min_node_interval = 10;
  double rebuild_urgent_translation = 0.05;  // m
  double rebuild_urgent_angle = 0.01;        // rad
  // With optimization_window_nodes > 0, a node whose new constraints and walls tie it only
  // to the newest optimization_window_nodes nodes optimises just those (and the walls they
  // see), older ones held where they are; the whole graph is optimised after a loop closure,
  // a tie to an older node, and at every node whose index is a multiple of
  // full_optimization_interval. Off by default: with 40 and 20 it halved the pose graph's
  // cost but cost accuracy on intel_lab and the Intel log (docs/decisions.md).
  int optimization_window_nodes = 0;
  int full_optimization_interval = 10;
};

enum class ScanOutcome {
  kFirstScan,   // started the map
  kMatched,     // matched, and maybe inserted
  kRejected,    // the match was implausible; the odometry prediction is kept
  kDegenerate,  // skipped; the pose follows odometry
};

// Per-robot SLAM: takes odometry and laser scans, keeps the pose in the map frame and
// the map. No LCM, no threads: feed it in time order.
class SlamProcessor {
 public:
  explicit SlamProcessor(const SlamOptions& options = SlamOptions());

  void AddOdometry(const OdometryReading& reading);
  ScanOutcome AddScan(const LaserScan& scan);
  // Inserts scan into the map at pose (map frame), without matching, odometry or pose
  // graph: a map from known poses (a reference map) built by the same insertion code.
  void InsertScanAt(const LaserScan& scan, const Rigid2& pose);

  // In the map frame, with the pose graph's latest correction.
  const PoseEstimate& pose() const { return published_; }
  const SlamCounters& counters() const { return counters_; }
  const MultiResolutionMap& map() const { return map_; }
  OccupancyGrid Map() const { return map_.ToOccupancyGrid(); }
  const SlamOptions& options() const { return options_; }
  // The odometry calibration's factors (translation, rotation); 1 without calibration.
  Eigen::Vector2d odometry_scale() const;
  // The pose graph (empty without loop closure): node i is the i-th map insertion, at its
  // optimised pose in the map frame.
  const PoseGraph& pose_graph() const { return graph_; }

  // What the processor needs to continue in the same map frame after a restart. Nodes are
  // kept only with loop closure on, so only then is the state complete (has_state()).
  bool has_state() const { return options_.loop_closure.enabled; }
  SlamState State() const;
  // Continues from `state` on a processor that has seen no scan: rebuilds the map from the
  // nodes' scans. Throws std::invalid_argument when the state is inconsistent or does not fit
  // these options, leaving the processor as it was.
  void Restore(const SlamState& state);

 private:
  // Fills hits_robot_ and no_return_robot_; returns false for a degenerate scan.
  bool ExtractBeams(const LaserScan& scan);
  // Fills dropped_: small runs of returns in front of both neighbours (other robots).
  void MarkForegroundClusters(const LaserScan& scan);
  bool OdometryAt(double time, Rigid2* pose) const;
  // Inserts the current scan at `pose`, and makes it a node when loop closure is on.
  void InsertIntoMap(Rigid2 pose);  // by value: it may move pose_
  // Inserts robot-frame returns and no-return ends, seen from `pose`, into `map`.
  void InsertBeams(const std::vector<Eigen::Vector2d>& hits,
                   const std::vector<Eigen::Vector2d>& no_returns, const Rigid2& pose,
                   MultiResolutionMap* map);
  // Fills hits_map_, miss_ends_map_ and no_return_map_ from robot-frame beams seen at `pose`.
  void BeamsToMapFrame(const std::vector<Eigen::Vector2d>& hits,
                       const std::vector<Eigen::Vector2d>& no_returns, const Rigid2& pose);
  // Makes `map` the scans of nodes first..last inserted in order at `poses`, sized once.
  void RebuildFromNodes(int first, int last, const std::vector<Rigid2>& poses,
                        MultiResolutionMap* map);
  void AddNode(const Rigid2& pose);
  // The current scan's wall pieces as observations of node `node`; returns true when one
  // continued an existing wall. Lowers *oldest_observer to the oldest node that saw one of
  // those walls before.
  bool ObserveLines(int node, int* oldest_observer = nullptr);
  // Returns true when a closure was added.
  bool TryLoopClosure(int node);
  // Rebuilds loop_closer_ for the scans' current spacing, when that changed.
  void AdaptLoopCloserToScanSpacing();
  // The older node (at least min_node_gap back) nearest to `node` within the loop search
  // radius grown with its path (path[i]: travel from node i), or -1; sets its distance.
  int ClosestLoopCandidate(int node, const std::vector<double>& path, double* distance) const;
  // Returns the oldest node a new local constraint ties `node` to; `node` when none.
  int AddLocalConstraints(int node);
  // Nodes 0..newest whose optimised poses lie within radius of `at`, in index order.
  std::vector<int> NodesNear(const Eigen::Vector2d& at, double radius, int newest) const;
  // The newest node's optimised pose against where the map has it (identity without nodes):
  // it carries the front end's pose into the graph's frame.
  Rigid2 NewestNodeCorrection() const;
  // AddScan without publishing: updates pose_ (and the map and graph).
  ScanOutcome ProcessScan(const LaserScan& scan);
  // The first node the next optimisation frees: 1 (the whole graph) or the window's first.
  // oldest_tied: the oldest node the newest one gained a constraint or a wall with.
  int FirstFreeNode(bool closed, int oldest_tied) const;
  // Optimises the graph from first_free_node on; when nodes moved, rebuilds the map and
  // moves the current pose.
  void OptimizeAndRebuild(int first_free_node);

  // sum(matched * odometry) / sum(odometry^2), clamped.
  struct ScaleEstimate {
    double matched_times_odometry, odometry_squared, max_deviation;
    void Add(double product, double square) {
      matched_times_odometry += product;
      odometry_squared += square;
    }
    double value() const;
  };

  SlamOptions options_;
  MultiResolutionMap map_;
  ScanMatcher matcher_;
  // With options_.loop_closure adapted to the spacing ratio it was last built for.
  LoopCloser loop_closer_;
  double loop_spacing_ratio_ = 1.0;
  ScanSpacing scan_spacing_;
  PoseGraph graph_;
  std::vector<NodeScan> node_scans_;
  ScanToScanMatcher scan_to_scan_;
  ScanLineSmoother line_smoother_;
  LineLandmarkAssociator line_landmarks_;
  std::vector<PreparedScan> prepared_scans_;  // per node, for local constraints
  int last_rebuild_node_ = 0;
  std::vector<Rigid2> map_node_poses_;  // where each node's scan is in map_
  ScaleEstimate translation_scale_, rotation_scale_;
  std::deque<OdometryReading> odometry_;

  PoseEstimate pose_;  // the front end's, in the frame of map_
  PoseEstimate published_;
  bool started_ = false;
  bool have_last_odometry_ = false;
  Rigid2 last_odometry_;     // odometry at the last processed scan
  Rigid2 last_update_pose_;  // pose at the last map update

  // Reused buffers: no allocations per scan once warmed up.
  BeamDirections directions_;
  std::vector<Eigen::Vector2d> hits_robot_, no_return_robot_;
  std::vector<char> dropped_;  // per beam: part of a small foreground cluster
  std::vector<float> ranges_;  // the scan's ranges after line smoothing
  std::vector<Eigen::Vector2d> hits_map_, miss_ends_map_, no_return_map_;
  std::vector<MultiResolutionMap::ScanBounds> rebuild_bounds_;
  MultiResolutionMap loop_submap_;  // the loop closer's, rebuilt in place per search
  SlamCounters counters_;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SLAM_PROCESSOR_H_
