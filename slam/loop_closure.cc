#include "slam/loop_closure.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mrslam {
namespace slam {
namespace {

struct Candidate {
  double score = -1.0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  double angle = 0.0;
};

// Every candidate's score, per (angle, cell offset) over the windows around `initial`, so
// that the runner-up far from the best can be found afterwards.
std::vector<Candidate> ScoreCandidates(const LogOddsGrid& grid,
                                       const std::vector<Eigen::Vector2d>& sparse,
                                       const Rigid2& initial, const LoopClosureOptions& options) {
  const double inv = 1.0 / grid.resolution();
  const int linear_steps = static_cast<int>(std::ceil(options.linear_window * inv));
  const int angular_steps =
      static_cast<int>(std::ceil(options.angular_window / options.angular_step));
  std::vector<Candidate> candidates;
  std::vector<Eigen::Vector2i> cells(sparse.size());
  std::vector<ptrdiff_t> flat(sparse.size());
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double angle = initial.angle() + a * options.angular_step;
    const Rigid2 rotated(initial.translation(), angle);
    Eigen::Vector2i low(std::numeric_limits<int>::max(), std::numeric_limits<int>::max());
    Eigen::Vector2i high(std::numeric_limits<int>::min(), std::numeric_limits<int>::min());
    for (size_t i = 0; i < sparse.size(); ++i) {
      const Eigen::Vector2d p = rotated * sparse[i];
      cells[i] = Eigen::Vector2i(static_cast<int>(std::floor(p.x() * inv)),
                                 static_cast<int>(std::floor(p.y() * inv)));
      low = low.cwiseMin(cells[i]);
      high = high.cwiseMax(cells[i]);
      flat[i] = static_cast<ptrdiff_t>(cells[i].y() - grid.min_y()) * grid.width() +
                (cells[i].x() - grid.min_x());
    }
    for (int dy = -linear_steps; dy <= linear_steps; ++dy) {
      for (int dx = -linear_steps; dx <= linear_steps; ++dx) {
        double sum = 0.0;
        if (grid.Contains(low.x() + dx, low.y() + dy) &&
            grid.Contains(high.x() + dx, high.y() + dy)) {
          // Every cell is inside: one offset into the window, in the same order of sums.
          const float* shifted =
              grid.probabilities() + static_cast<ptrdiff_t>(dy) * grid.width() + dx;
          for (const ptrdiff_t index : flat) sum += shifted[index];
        } else {
          for (const Eigen::Vector2i& c : cells) sum += grid.Probability(c.x() + dx, c.y() + dy);
        }
        Candidate candidate;
        candidate.score = sum / static_cast<double>(cells.size());
        candidate.offset = Eigen::Vector2d(dx, dy) * grid.resolution();
        candidate.angle = angle;
        candidates.push_back(candidate);
      }
    }
  }
  return candidates;
}

// The best score among the candidates further than ambiguity_distance from `best`.
double RunnerUpScore(const std::vector<Candidate>& candidates, const Candidate& best,
                     double ambiguity_distance) {
  double runner_up = 0.0;
  for (const Candidate& c : candidates) {
    if ((c.offset - best.offset).norm() > ambiguity_distance) {
      runner_up = std::max(runner_up, c.score);
    }
  }
  return runner_up;
}

// Unweighted mean probability at the returns that fall on known cells of the finest level
// (the matcher's residual weighs near returns more; new ground is no evidence either way);
// sets match's score and inside_fraction.
void ScoreOnFinestLevel(const MultiResolutionMap& submap,
                        const std::vector<Eigen::Vector2d>& points, const Rigid2& pose,
                        LoopMatch* match) {
  const LogOddsGrid& finest = submap.level(0);
  const double finest_inv = 1.0 / finest.resolution();
  double sum = 0.0;
  int inside = 0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q = pose * p;
    double value, du, dv;
    const int cx = static_cast<int>(std::floor(q.x() * finest_inv));
    const int cy = static_cast<int>(std::floor(q.y() * finest_inv));
    if (finest.Known(cx, cy) &&
        finest.Interpolate(q.x() * finest_inv - 0.5, q.y() * finest_inv - 0.5, &value, &du, &dv)) {
      sum += value;
      ++inside;
    }
  }
  match->inside_fraction = static_cast<double>(inside) / points.size();
  match->score = inside > 0 ? sum / inside : 0.0;
}

}  // namespace

LoopCloser::LoopCloser(const LoopClosureOptions& options, const ScanMatcherOptions& matcher_options)
    : options_(options), refiner_(matcher_options) {
  if (!(options.linear_window >= 0.0) || !(options.angular_window >= 0.0) ||
      !(options.angular_step > 0.0) || options.max_search_points < 1 || options.every_n_nodes < 1 ||
      options.min_node_gap < 1 || options.search_level < 0) {
    throw std::invalid_argument("LoopClosureOptions: windows >= 0, steps and counts > 0");
  }
}

std::optional<LoopMatch> LoopCloser::Match(const MultiResolutionMap& submap,
                                           const std::vector<Eigen::Vector2d>& points,
                                           const Rigid2& initial) const {
  if (points.empty() || submap.empty()) return std::nullopt;
  const LogOddsGrid& grid = submap.level(std::min(options_.search_level, submap.num_levels() - 1));
  const size_t stride =
      std::max<size_t>(1, points.size() / static_cast<size_t>(options_.max_search_points));
  std::vector<Eigen::Vector2d> sparse;
  for (size_t i = 0; i < points.size(); i += stride) sparse.push_back(points[i]);

  const std::vector<Candidate> candidates = ScoreCandidates(grid, sparse, initial, options_);
  const auto best =
      std::max_element(candidates.begin(), candidates.end(),
                       [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  const double runner_up = RunnerUpScore(candidates, *best, options_.ambiguity_distance);
  if (best->score < options_.min_ambiguity_ratio * runner_up) return std::nullopt;

  const Rigid2 start(initial.translation() + best->offset, best->angle);
  const ScanMatchResult refined =
      refiner_.Match(submap, points, start, start, Eigen::Vector3d::Zero());
  LoopMatch match;
  match.pose = refined.pose;
  match.covariance = refined.covariance;
  match.search_score = best->score;
  ScoreOnFinestLevel(submap, points, refined.pose, &match);
  const Rigid2 shift = start.inverse() * refined.pose;
  if (!refined.pose.translation().allFinite() ||
      shift.translation().norm() > 2.0 * grid.resolution() ||
      std::abs(shift.angle()) > 2.0 * options_.angular_step ||
      match.inside_fraction < options_.min_inside_fraction || match.score < options_.min_score) {
    return std::nullopt;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> translation(
      refined.covariance.topLeftCorner<2, 2>());
  if (std::sqrt(translation.eigenvalues().maxCoeff()) > options_.max_translation_stddev ||
      std::sqrt(refined.covariance(2, 2)) > options_.max_angle_stddev) {
    return std::nullopt;
  }
  return match;
}

}  // namespace slam
}  // namespace mrslam
