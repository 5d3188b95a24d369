#ifndef MRSLAM_SLAM_LINE_LANDMARKS_H_
#define MRSLAM_SLAM_LINE_LANDMARKS_H_

#include <vector>

#include "common/rigid2.h"
#include "slam/pose_graph.h"
#include "slam/scan_line_smoother.h"
#include "slam/slam_state.h"

namespace mrslam {
namespace slam {

struct LineLandmarkOptions {
  bool enabled = true;  // off: the pose graph holds no wall landmarks
  // Shorter pieces, or pieces of fewer returns, are not observed; doubling both minimums
  // did worse on the benchmark (docs/decisions.md).
  double min_length = 0.5;  // m
  int min_points = 15;
  // A piece continues a landmark when its line is within max_angle of the landmark's, its
  // middle within max_offset of the landmark's line, and it reaches within max_gap of the
  // landmark's extent along the line (a doorway apart). Otherwise it starts a new one.
  double max_angle = 0.05;   // rad
  double max_offset = 0.08;  // m
  double max_gap = 0.5;      // m
  // The fit's information (from the laser's range noise) times this, with its standard
  // deviations raised by these floors (added in quadrature): walls are not quite straight,
  // and a long wall's fit claims a fraction of a millimetre, so that a pose a centimetre off
  // would take it for an outlier.
  double information_scale = 1.0;
  double min_angle_stddev = 0.0;   // rad
  double min_offset_stddev = 0.0;  // m
};

// Wall landmarks for the pose graph: each straight wall's line is estimated once, from every
// node whose scan saw it, so that a node's heading is tied to the wall itself rather than
// to the noise of each other scan of it. Associates each node's line pieces with the
// graph's lines, adding a line for each piece that continues none.
class LineLandmarkAssociator {
 public:
  explicit LineLandmarkAssociator(const LineLandmarkOptions& options = LineLandmarkOptions())
      : options_(options) {}

  // The node's pieces, seen from its current pose in the graph, become observations of the
  // graph's lines. Returns how many continued an existing line (and so constrain the node).
  int Observe(int node, const std::vector<LineSegment>& segments, PoseGraph* graph);

  const LineLandmarkOptions& options() const { return options_; }
  // Per graph line, for a checkpoint; Restore takes them back with the graph's lines.
  const std::vector<LineExtent>& extents() const { return extents_; }
  void Restore(std::vector<LineExtent> extents) { extents_ = std::move(extents); }

 private:
  // The graph line that a piece from `first` to `last` (map frame, normal angle phi)
  // continues: the closest one within the association limits, or -1.
  int FindContinuedLine(const Eigen::Vector2d& first, const Eigen::Vector2d& last, double phi,
                        const PoseGraph& graph) const;

  LineLandmarkOptions options_;
  std::vector<LineExtent> extents_;  // per graph line
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_LINE_LANDMARKS_H_
