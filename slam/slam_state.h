#ifndef MRSLAM_SLAM_SLAM_STATE_H_
#define MRSLAM_SLAM_SLAM_STATE_H_

// Everything SlamProcessor needs to continue in the same map frame (slam/README.md,
// "Checkpoint"): the pose graph, each node's scan, the front end's pose and odometry. The map
// itself is not part of it: it is the nodes' scans inserted at their poses, and rebuilt so.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/rigid2.h"
#include "slam/pose_graph.h"
#include "slam/sensor_data.h"

namespace mrslam {
namespace slam {

// What a node needs to insert its scan again at another pose.
struct NodeScan {
  std::vector<Eigen::Vector2d> hits, no_returns;  // robot frame
};

struct PoseEstimate {
  double time = 0.0;
  Rigid2 pose;  // in the map frame, whose origin is the robot's pose at its first scan
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // over (x, y, theta)
};

struct SlamCounters {
  int64_t scans = 0;              // every AddScan call
  int64_t matched = 0;            // scans matched against the map
  int64_t map_updates = 0;        // scans inserted into the map
  int64_t degenerate = 0;         // skipped: empty, no valid returns, malformed
  int64_t rejected_matches = 0;   // matches that jumped too far from odometry
  int64_t without_odometry = 0;   // scans that had no odometry to predict from
  int64_t foreground_beams = 0;   // returns dropped as small foreground clusters (robots)
  int64_t smoothed_beams = 0;     // returns moved onto their wall's line
  int64_t nodes = 0;              // pose-graph nodes (map insertions, with loop closure on)
  int64_t loop_searches = 0;      // loop-closure searches (a candidate was near)
  int64_t loop_closures = 0;      // accepted loop closures (constraints added)
  int64_t map_rebuilds = 0;       // maps rebuilt after an optimisation moved nodes
  int64_t local_matches = 0;      // scan-to-scan matches tried against nearby older nodes
  int64_t local_constraints = 0;  // accepted ones (constraints added)
  int64_t line_observations = 0;  // wall pieces observed by nodes
  int64_t lines = 0;              // wall landmarks in the graph
};

// A wall landmark's extent along its line, as far as its observers saw it.
struct LineExtent {
  double low = 0.0, high = 0.0;  // along the line's direction (-sin phi, cos phi)
};

struct SlamState {
  // The pose graph, node i being the i-th map insertion.
  std::vector<Rigid2> graph_poses;
  std::vector<PoseConstraint> constraints;
  std::vector<GraphLine> lines;
  std::vector<LineObservation> line_observations;
  std::vector<LineExtent> line_extents;  // per line
  std::vector<NodeScan> node_scans;      // per node
  std::vector<Rigid2> map_node_poses;    // per node: where the map has its scan
  int last_rebuild_node = 0;
  // The odometry calibration's sums: (matched * odometry, odometry^2), per component.
  Eigen::Vector2d translation_scale_sums = Eigen::Vector2d::Zero();
  Eigen::Vector2d rotation_scale_sums = Eigen::Vector2d::Zero();
  std::vector<OdometryReading> odometry;  // the buffered readings
  std::vector<double> scan_steps;         // ScanSpacing's, oldest first
  PoseEstimate pose;                      // the front end's
  PoseEstimate published;
  bool started = false;
  bool have_last_odometry = false;
  Rigid2 last_odometry;
  Rigid2 last_update_pose;
  SlamCounters counters;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SLAM_STATE_H_
