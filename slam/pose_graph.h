#ifndef MRSLAM_SLAM_POSE_GRAPH_H_
#define MRSLAM_SLAM_POSE_GRAPH_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "common/rigid2.h"

namespace mrslam {
namespace slam {

struct PoseGraphOptions {
  // Gauss-Newton iterations per Optimize(); it stops earlier once a step moves no pose by
  // more than the thresholds, which lie far below what the scans resolve, so tighter ones
  // only cost iterations (docs/decisions.md).
  int max_iterations = 15;
  double min_translation_step = 1e-4;  // m
  double min_angle_step = 1e-5;        // rad
  // Cauchy loss on robust constraints, on the whitened residual s = e^T I e: cost
  // c^2 / 2 * ln(1 + s / c^2), weight 1 / (1 + s / c^2). A loop closure that disagrees with
  // the rest of the graph by many standard deviations is all but ignored. Huber (linear
  // beyond the scale) was tried first: it let a closure 1.5 m off bend a loose chain as
  // much as a trusted one would (tests/slam/pose_graph_test.cc).
  double robust_scale = 2.0;
  // Each line observation's Cauchy weight is re-evaluated at every iteration. Off, it is
  // evaluated once per Optimize(), at the estimate the call starts from, and held (the next
  // call weighs again from where this one ended): re-evaluated weights make Gauss-Newton
  // converge linearly, 8 iterations per call on the Intel log against about 3 held, with the
  // logs' accuracy unchanged, but the simulated intel_lab's ATE rose from 5.3 to 6.8 cm
  // (docs/decisions.md), so it stays on. Pose constraints are re-weighed at every iteration
  // either way.
  bool line_weights_per_iteration = true;
};

// A relative-pose measurement: pose(from)^-1 * pose(to) == relative, with its information
// (inverse covariance) over the error (x, y, theta) in the frame of `relative`'s target.
struct PoseConstraint {
  int from = 0;
  int to = 0;
  Rigid2 relative;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  bool robust = false;  // Cauchy loss (loop closures); sequential constraints are trusted
};

// A wall's line in the map frame: n . p = c with n = (cos phi, sin phi), pointing from the
// side its observers see it from towards the wall.
struct GraphLine {
  double phi = 0.0;
  double c = 0.0;
};

// Node `node` saw line `line` as (phi, c) in its own frame, with that fit's information.
struct LineObservation {
  int node = 0;
  int line = 0;
  double phi = 0.0;
  double c = 0.0;
  Eigen::Matrix2d information = Eigen::Matrix2d::Identity();
};

struct PoseGraphSummary {
  int iterations = 0;
  // 0.5 * sum of (robustified) squared whitened residuals, over the terms optimised: those
  // that reach a free node or line.
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

// What one Optimize() moves: the nodes from first_free_node on, and the lines they see (every
// line when all nodes but node 0 are free); the rest is held where it is.
struct OptimizationProblem {
  int first_free_node = 1;
  std::vector<int> line_variables;  // per line: its first variable, or -1 when held
  std::vector<int> constraints;     // indices of the constraints that reach a free node
  std::vector<int> observations;    // indices of the observations of free lines
  int size = 0;                     // variables
};

// A 2-D pose graph solved by Gauss-Newton with a sparse Cholesky factorisation
// (Eigen::SimplicialLDLT). Node 0 is fixed: it is the map frame.
class PoseGraph {
 public:
  // Throws std::invalid_argument for max_iterations < 1 or a negative or NaN minimum step.
  explicit PoseGraph(const PoseGraphOptions& options = PoseGraphOptions());

  int AddNode(const Rigid2& initial_pose);
  // Throws std::invalid_argument for an unknown node or a constraint of a node to itself.
  void AddConstraint(const PoseConstraint& constraint);

  int num_nodes() const { return static_cast<int>(poses_.size()); }
  const std::vector<Rigid2>& poses() const { return poses_; }
  const Rigid2& pose(int node) const { return poses_[node]; }
  const std::vector<PoseConstraint>& constraints() const { return constraints_; }
  // Line landmarks: optimised with the poses; every observation is robust (Cauchy).
  int AddLine(const GraphLine& initial_line);
  // Throws std::invalid_argument for an unknown node or line.
  void AddLineObservation(const LineObservation& observation);
  int num_lines() const { return static_cast<int>(lines_.size()); }
  const GraphLine& line(int index) const { return lines_[index]; }
  const std::vector<LineObservation>& line_observations() const { return line_observations_; }
  // The weight the robust loss gives a constraint at the current poses (1 when not robust).
  double RobustWeight(const PoseConstraint& constraint) const;

  // Optimises nodes first_free_node.. (at least 1: node 0 is the map frame) and the lines
  // they see; older nodes are held fixed, their constraints to free nodes kept as terms with
  // one fixed end. The default optimises the whole graph.
  PoseGraphSummary Optimize(int first_free_node = 1);

 private:
  OptimizationProblem Problem(int first_free_node) const;
  double Cost(const OptimizationProblem& problem) const;

  PoseGraphOptions options_;
  std::vector<Rigid2> poses_;
  std::vector<PoseConstraint> constraints_;
  std::vector<GraphLine> lines_;
  std::vector<LineObservation> line_observations_;
  // Scratch kept between optimisations, so that each one does not allocate (and fault in)
  // megabytes afresh.
  std::vector<Eigen::Triplet<double>> hessian_entries_;
  Eigen::SparseMatrix<double> hessian_;
  std::vector<int> hessian_slots_;  // where each Hessian term goes in hessian_'s values
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_POSE_GRAPH_H_
