#include "slam/pose_graph.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mrslam {
namespace slam {
namespace {

// The error of a constraint and its Jacobians with respect to (x, y, theta) of both ends.
struct Linearisation {
  Eigen::Vector3d error;
  Eigen::Matrix3d d_from, d_to;
};

Linearisation Linearise(const Rigid2& from, const Rigid2& to, const Rigid2& relative) {
  const double c = std::cos(from.angle()), s = std::sin(from.angle());
  const Eigen::Matrix2d from_rotation_t = (Eigen::Matrix2d() << c, s, -s, c).finished();
  const Eigen::Matrix2d d_rotation_t = (Eigen::Matrix2d() << -s, c, -c, -s).finished();
  const Eigen::Matrix2d relative_rotation_t = relative.rotation().inverse().toRotationMatrix();
  const Eigen::Vector2d d = to.translation() - from.translation();
  Linearisation l;
  l.error.head<2>() = relative_rotation_t * (from_rotation_t * d - relative.translation());
  l.error.z() = NormalizeAngle(to.angle() - from.angle() - relative.angle());
  const Eigen::Matrix2d a = relative_rotation_t * from_rotation_t;
  l.d_from.setZero();
  l.d_to.setZero();
  l.d_from.topLeftCorner<2, 2>() = -a;
  l.d_from.block<2, 1>(0, 2) = relative_rotation_t * d_rotation_t * d;
  l.d_from(2, 2) = -1.0;
  l.d_to.topLeftCorner<2, 2>() = a;
  l.d_to(2, 2) = 1.0;
  return l;
}

// The error (predicted - observed) of a line observation and its Jacobians with respect to
// (x, y, theta) of the node and (phi, c) of the line.
struct LineLinearisation {
  Eigen::Vector2d error;
  Eigen::Matrix<double, 2, 3> d_pose;
  Eigen::Matrix2d d_line;
};

LineLinearisation LineariseLine(const Rigid2& pose, const GraphLine& line,
                                const LineObservation& observation) {
  const double c = std::cos(line.phi), s = std::sin(line.phi);
  LineLinearisation l;
  l.error.x() = NormalizeAngle(line.phi - pose.angle() - observation.phi);
  l.error.y() = line.c - c * pose.x() - s * pose.y() - observation.c;
  l.d_pose << 0.0, 0.0, -1.0, -c, -s, 0.0;
  l.d_line << 1.0, 0.0, s * pose.x() - c * pose.y(), 1.0;
  return l;
}

double CauchyWeight(double squared, double scale) {
  return 1.0 / (1.0 + squared / (scale * scale));
}

// The Cauchy weight of a residual `error` with its information.
template <int N>
double CauchyWeightOf(const Eigen::Matrix<double, N, 1>& error,
                      const Eigen::Matrix<double, N, N>& information, double scale) {
  return CauchyWeight(std::max(0.0, error.dot(information * error)), scale);
}

// The first variable of a node or a line, or -1 when the optimisation holds it.
int NodeVariable(const OptimizationProblem& problem, int node) {
  return node >= problem.first_free_node ? 3 * (node - problem.first_free_node) : -1;
}

// Sums the terms into the Hessian's values, in the pattern HessianPattern made. The first
// iteration of an optimisation looks each entry up (a binary search in its column) and
// records where it went; the later ones add the same terms, in the same order, at the
// recorded places, so that the sums are the same to the bit.
class HessianAccumulator {
 public:
  explicit HessianAccumulator(std::vector<int>* slots) : slots_(*slots) { slots_.clear(); }

  // Zeroes the values and starts an iteration; after the first, it replays the slots.
  void Begin(Eigen::SparseMatrix<double>* hessian) {
    hessian_ = hessian;
    values_ = hessian->valuePtr();
    std::fill_n(values_, hessian->nonZeros(), 0.0);
    replaying_ = recorded_;
    recorded_ = true;
    next_ = 0;
  }

  void Add(int row, int col, double value) {
    if (!replaying_) {
      const int* rows = hessian_->innerIndexPtr();
      const int* first = rows + hessian_->outerIndexPtr()[col];
      const int* last = rows + hessian_->outerIndexPtr()[col + 1];
      const int* entry = std::lower_bound(first, last, row);
      assert(entry != last && *entry == row);  // HessianPattern holds every term's entry
      slots_.push_back(static_cast<int>(entry - rows));
    }
    assert(next_ < slots_.size());  // a replay adds the terms the first iteration recorded
    values_[slots_[next_++]] += value;
  }

 private:
  std::vector<int>& slots_;
  Eigen::SparseMatrix<double>* hessian_ = nullptr;
  double* values_ = nullptr;
  bool recorded_ = false;
  bool replaying_ = false;
  size_t next_ = 0;
};

// The Hessian is symmetric and SimplicialLDLT reads its lower triangle only: blocks are
// added there.
template <int Rows, int Cols>
void AddLowerBlock(int row, int col, const Eigen::Matrix<double, Rows, Cols>& block,
                   HessianAccumulator* hessian) {
  for (int c = 0; c < Cols; ++c) {
    for (int r = 0; r < Rows; ++r) {
      if (row + r >= col + c) hessian->Add(row + r, col + c, block(r, c));
    }
  }
}

void AddLowerPattern(int row, int col, int rows, int cols,
                     std::vector<Eigen::Triplet<double>>* entries) {
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      if (row + r >= col + c) entries->emplace_back(row + r, col + c, 0.0);
    }
  }
}

// The lower triangle's entries that the problem's terms reach, and the diagonal: the same
// for every iteration of one optimisation.
void HessianPattern(const std::vector<PoseConstraint>& constraints,
                    const std::vector<LineObservation>& observations,
                    const OptimizationProblem& problem,
                    std::vector<Eigen::Triplet<double>>* entries_buffer,
                    Eigen::SparseMatrix<double>* hessian) {
  std::vector<Eigen::Triplet<double>>& entries = *entries_buffer;
  entries.clear();
  for (const int k : problem.constraints) {
    const int a = NodeVariable(problem, constraints[k].from);
    const int b = NodeVariable(problem, constraints[k].to);
    if (a >= 0) AddLowerPattern(a, a, 3, 3, &entries);
    if (b >= 0) AddLowerPattern(b, b, 3, 3, &entries);
    if (a >= 0 && b >= 0) AddLowerPattern(std::max(a, b), std::min(a, b), 3, 3, &entries);
  }
  for (const int k : problem.observations) {
    const int line = problem.line_variables[observations[k].line];
    const int pose = NodeVariable(problem, observations[k].node);
    AddLowerPattern(line, line, 2, 2, &entries);
    if (pose < 0) continue;
    AddLowerPattern(pose, pose, 3, 3, &entries);
    AddLowerPattern(line, pose, 2, 3, &entries);  // lines' variables follow the nodes'
  }
  for (int i = 0; i < problem.size; ++i) entries.emplace_back(i, i, 0.0);
  hessian->resize(problem.size, problem.size);
  hessian->setFromTriplets(entries.begin(), entries.end());
  hessian->makeCompressed();
}

// Adds the Gauss-Newton terms of the problem's pose constraints to the gradient and the
// Hessian.
void AddConstraintTerms(const std::vector<PoseConstraint>& constraints,
                        const std::vector<Rigid2>& poses, const OptimizationProblem& problem,
                        double robust_scale, Eigen::VectorXd* gradient,
                        HessianAccumulator* hessian) {
  for (const int k : problem.constraints) {
    const PoseConstraint& c = constraints[k];
    const Linearisation l = Linearise(poses[c.from], poses[c.to], c.relative);
    double weight = 1.0;
    if (c.robust) {
      weight = CauchyWeightOf(l.error, c.information, robust_scale);
    }
    const Eigen::Matrix3d information = weight * c.information;
    const int index[2] = {NodeVariable(problem, c.from), NodeVariable(problem, c.to)};
    const Eigen::Matrix3d* jacobian[2] = {&l.d_from, &l.d_to};
    for (int a = 0; a < 2; ++a) {
      if (index[a] < 0) continue;
      gradient->segment<3>(index[a]) += jacobian[a]->transpose() * information * l.error;
      for (int b = 0; b < 2; ++b) {
        if (index[b] < 0 || index[b] > index[a]) continue;  // upper triangle
        const Eigen::Matrix3d block = jacobian[a]->transpose() * information * *jacobian[b];
        AddLowerBlock(index[a], index[b], block, hessian);
      }
    }
  }
}

// The Cauchy weight of each of the problem's line observations (in its order) at `poses` and
// `lines`.
std::vector<double> LineObservationWeights(const std::vector<LineObservation>& observations,
                                           const std::vector<Rigid2>& poses,
                                           const std::vector<GraphLine>& lines,
                                           const OptimizationProblem& problem,
                                           double robust_scale) {
  std::vector<double> weights;
  weights.reserve(problem.observations.size());
  for (const int k : problem.observations) {
    const LineObservation& o = observations[k];
    const Eigen::Vector2d e = LineariseLine(poses[o.node], lines[o.line], o).error;
    weights.push_back(CauchyWeightOf(e, o.information, robust_scale));
  }
  return weights;
}

// Adds the Cauchy-robust terms of the problem's line observations, weighed by
// `held_weights` (per observation of the problem) or, without them, at the current estimate.
void AddLineObservationTerms(const std::vector<LineObservation>& observations,
                             const std::vector<Rigid2>& poses, const std::vector<GraphLine>& lines,
                             const OptimizationProblem& problem, double robust_scale,
                             const std::vector<double>* held_weights, Eigen::VectorXd* gradient,
                             HessianAccumulator* hessian) {
  for (size_t n = 0; n < problem.observations.size(); ++n) {
    const LineObservation& o = observations[problem.observations[n]];
    const LineLinearisation l = LineariseLine(poses[o.node], lines[o.line], o);
    const double weight =
        held_weights ? (*held_weights)[n] : CauchyWeightOf(l.error, o.information, robust_scale);
    const Eigen::Matrix2d information = weight * o.information;
    const int pose_index = NodeVariable(problem, o.node);
    const int line_index = problem.line_variables[o.line];
    const Eigen::Matrix<double, 3, 2> pose_t_information = l.d_pose.transpose() * information;
    const Eigen::Matrix2d line_t_information = l.d_line.transpose() * information;
    gradient->segment<2>(line_index) += line_t_information * l.error;
    const Eigen::Matrix2d line_line = line_t_information * l.d_line;
    AddLowerBlock(line_index, line_index, line_line, hessian);
    if (pose_index < 0) continue;
    gradient->segment<3>(pose_index) += pose_t_information * l.error;
    const Eigen::Matrix3d pose_pose = pose_t_information * l.d_pose;
    const Eigen::Matrix<double, 2, 3> line_pose = (pose_t_information * l.d_line).transpose();
    AddLowerBlock(pose_index, pose_index, pose_pose, hessian);
    AddLowerBlock(line_index, pose_index, line_pose, hessian);
  }
}

// Moves the free nodes and lines by the step; returns the largest (translation, angle)
// moved, which decide convergence.
std::pair<double, double> ApplyStep(const Eigen::VectorXd& step, const OptimizationProblem& problem,
                                    std::vector<Rigid2>* poses, std::vector<GraphLine>* lines) {
  double max_translation = 0.0, max_angle = 0.0;
  const int num_nodes = static_cast<int>(poses->size());
  for (int node = problem.first_free_node; node < num_nodes; ++node) {
    const Eigen::Vector3d s = step.segment<3>(NodeVariable(problem, node));
    Rigid2& pose = (*poses)[node];
    pose = Rigid2(pose.translation() + s.head<2>(), pose.angle() + s.z());
    max_translation = std::max(max_translation, s.head<2>().norm());
    max_angle = std::max(max_angle, std::abs(s.z()));
  }
  const int num_lines = static_cast<int>(lines->size());
  for (int k = 0; k < num_lines; ++k) {
    const int index = problem.line_variables[k];
    if (index < 0) continue;
    const Eigen::Vector2d s = step.segment<2>(index);
    (*lines)[k].phi = NormalizeAngle((*lines)[k].phi + s.x());
    (*lines)[k].c += s.y();
  }
  return {max_translation, max_angle};
}

}  // namespace

PoseGraph::PoseGraph(const PoseGraphOptions& options) : options_(options) {
  if (options.max_iterations < 1 || !(options.min_translation_step >= 0.0) ||
      !(options.min_angle_step >= 0.0)) {
    throw std::invalid_argument(
        "PoseGraphOptions: max_iterations must be >= 1 and the minimum steps >= 0");
  }
}

int PoseGraph::AddNode(const Rigid2& initial_pose) {
  poses_.push_back(initial_pose);
  return num_nodes() - 1;
}

void PoseGraph::AddConstraint(const PoseConstraint& constraint) {
  if (constraint.from < 0 || constraint.to < 0 || constraint.from >= num_nodes() ||
      constraint.to >= num_nodes() || constraint.from == constraint.to) {
    throw std::invalid_argument("PoseGraph::AddConstraint: bad node index");
  }
  constraints_.push_back(constraint);
}

int PoseGraph::AddLine(const GraphLine& initial_line) {
  lines_.push_back(initial_line);
  return num_lines() - 1;
}

void PoseGraph::AddLineObservation(const LineObservation& observation) {
  if (observation.node < 0 || observation.node >= num_nodes() || observation.line < 0 ||
      observation.line >= num_lines()) {
    throw std::invalid_argument("PoseGraph::AddLineObservation: bad node or line index");
  }
  line_observations_.push_back(observation);
}

double PoseGraph::RobustWeight(const PoseConstraint& constraint) const {
  if (!constraint.robust) return 1.0;
  const Eigen::Vector3d e =
      Linearise(poses_[constraint.from], poses_[constraint.to], constraint.relative).error;
  return CauchyWeightOf(e, constraint.information, options_.robust_scale);
}

OptimizationProblem PoseGraph::Problem(int first_free_node) const {
  OptimizationProblem problem;
  problem.first_free_node = std::clamp(first_free_node, 1, std::max(1, num_nodes()));
  const int first = problem.first_free_node;
  const int num_constraints = static_cast<int>(constraints_.size());
  for (int k = 0; k < num_constraints; ++k) {
    if (std::max(constraints_[k].from, constraints_[k].to) >= first) {
      problem.constraints.push_back(k);
    }
  }
  // Variables: (x, y, theta) of the free nodes, then (phi, c) of each free line. Over the
  // whole graph every line is free; in a window, the lines a free node sees.
  const int num_observations = static_cast<int>(line_observations_.size());
  std::vector<char> line_free(lines_.size(), first == 1 ? 1 : 0);
  for (const LineObservation& o : line_observations_) {
    if (o.node >= first) line_free[o.line] = 1;
  }
  problem.size = 3 * (num_nodes() - first);
  problem.line_variables.assign(lines_.size(), -1);
  for (int k = 0; k < num_lines(); ++k) {
    if (!line_free[k]) continue;
    problem.line_variables[k] = problem.size;
    problem.size += 2;
  }
  for (int k = 0; k < num_observations; ++k) {
    if (line_free[line_observations_[k].line]) problem.observations.push_back(k);
  }
  return problem;
}

double PoseGraph::Cost(const OptimizationProblem& problem) const {
  const double k2 = options_.robust_scale * options_.robust_scale;
  double cost = 0.0;
  for (const int k : problem.constraints) {
    const PoseConstraint& c = constraints_[k];
    const Eigen::Vector3d e = Linearise(poses_[c.from], poses_[c.to], c.relative).error;
    const double squared = std::max(0.0, e.dot(c.information * e));
    cost += c.robust ? 0.5 * k2 * std::log1p(squared / k2) : 0.5 * squared;
  }
  for (const int k : problem.observations) {
    const LineObservation& o = line_observations_[k];
    const Eigen::Vector2d e = LineariseLine(poses_[o.node], lines_[o.line], o).error;
    cost += 0.5 * k2 * std::log1p(std::max(0.0, e.dot(o.information * e)) / k2);
  }
  return cost;
}

PoseGraphSummary PoseGraph::Optimize(int first_free_node) {
  const OptimizationProblem problem = Problem(first_free_node);
  PoseGraphSummary summary;
  summary.initial_cost = summary.final_cost = Cost(problem);
  if (problem.size == 0 || (problem.constraints.empty() && problem.observations.empty())) {
    return summary;
  }
  const int size = problem.size;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  Eigen::SparseMatrix<double>& hessian = hessian_;
  HessianPattern(constraints_, line_observations_, problem, &hessian_entries_, &hessian);
  std::vector<double> held_line_weights;
  if (!options_.line_weights_per_iteration) {
    held_line_weights =
        LineObservationWeights(line_observations_, poses_, lines_, problem, options_.robust_scale);
  }
  const std::vector<double>* line_weights =
      options_.line_weights_per_iteration ? nullptr : &held_line_weights;
  HessianAccumulator terms(&hessian_slots_);
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    terms.Begin(&hessian);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(size);
    AddConstraintTerms(constraints_, poses_, problem, options_.robust_scale, &gradient, &terms);
    AddLineObservationTerms(line_observations_, poses_, lines_, problem, options_.robust_scale,
                            line_weights, &gradient, &terms);
    // A tiny damping keeps a node that no constraint reaches solvable.
    for (int i = 0; i < size; ++i) terms.Add(i, i, 1e-9);
    if (iteration == 0) solver.analyzePattern(hessian);
    solver.factorize(hessian);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd step = solver.solve(-gradient);
    if (!step.allFinite()) break;
    const auto [max_translation, max_angle] = ApplyStep(step, problem, &poses_, &lines_);
    summary.iterations = iteration + 1;
    if (max_translation < options_.min_translation_step && max_angle < options_.min_angle_step) {
      break;
    }
  }
  summary.final_cost = Cost(problem);
  return summary;
}

}  // namespace slam
}  // namespace mrslam
