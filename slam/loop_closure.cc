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
  const PointTransform to_submap(pose);
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q = to_submap(p);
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

constexpr double kLinearGrowthPerRatio = 0.01;    // m per m of path
constexpr double kAngularGrowthPerMetre = 0.001;  // rad per m of path

}  // namespace

LoopClosureOptions LoopClosureForScanSpacing(const LoopClosureOptions& base, double ratio) {
  if (!(ratio > 1.0)) return base;
  LoopClosureOptions options = base;
  options.min_node_gap = std::max(1, static_cast<int>(std::lround(base.min_node_gap / ratio)));
  options.linear_window = base.linear_window * ratio;
  options.angular_window = base.angular_window * ratio;
  if (base.linear_growth_per_metre == 0.0 && base.angular_growth_per_metre == 0.0) {
    options.linear_growth_per_metre = kLinearGrowthPerRatio * ratio;
    options.angular_growth_per_metre = kAngularGrowthPerMetre;
  }
  return options;
}

LoopCloser::LoopCloser(const LoopClosureOptions& options, const ScanMatcherOptions& matcher_options)
    : options_(options), refiner_(matcher_options) {
  if (!(options.linear_window >= 0.0) || !(options.angular_window >= 0.0) ||
      !(options.linear_growth_per_metre >= 0.0) || !(options.angular_growth_per_metre >= 0.0) ||
      !(options.max_linear_window >= 0.0) || !(options.max_angular_window >= 0.0) ||
      !(options.angular_step > 0.0) || options.max_search_points < 1 || options.every_n_nodes < 1 ||
      options.min_node_gap < 1 || options.search_level < 0) {
    throw std::invalid_argument("LoopClosureOptions: windows >= 0, steps and counts > 0");
  }
}

std::vector<Eigen::Vector2d> LoopCloser::Subsampled(
    const std::vector<Eigen::Vector2d>& points) const {
  const size_t stride =
      std::max<size_t>(1, points.size() / static_cast<size_t>(options_.max_search_points));
  std::vector<Eigen::Vector2d> sparse;
  for (size_t i = 0; i < points.size(); i += stride) sparse.push_back(points[i]);
  return sparse;
}

SearchWindow LoopCloser::WindowAfter(double path_length) const {
  SearchWindow window;
  const double length = std::max(0.0, path_length);
  window.linear = std::min(std::max(options_.max_linear_window, options_.linear_window),
                           options_.linear_window + options_.linear_growth_per_metre * length);
  window.angular = std::min(std::max(options_.max_angular_window, options_.angular_window),
                            options_.angular_window + options_.angular_growth_per_metre * length);
  window.angular_step = options_.angular_step;
  return window;
}

std::optional<LoopMatch> LoopCloser::Match(const MultiResolutionMap& submap,
                                           const std::vector<Eigen::Vector2d>& points,
                                           const Rigid2& initial, double path_length,
                                           bool near) const {
  if (points.empty() || submap.empty()) return std::nullopt;
  const std::vector<Eigen::Vector2d> sparse = Subsampled(points);
  // The tight window first: where it finds the closure, a wider one could only add rivals.
  const SearchWindow tight = WindowAfter(0.0);
  double tight_best = 0.0;
  std::optional<LoopMatch> match;
  if (near) match = MatchInWindow(submap, points, sparse, initial, tight, &tight_best);
  const SearchWindow grown = WindowAfter(path_length);
  if (!match && (grown.linear > tight.linear || grown.angular > tight.angular)) {
    // The wider window holds the tight one: its best scores at least as well.
    match = MatchInWindow(submap, points, sparse, initial, grown, &tight_best);
  }
  return match;
}

std::optional<LoopMatch> LoopCloser::MatchInWindow(const MultiResolutionMap& submap,
                                                   const std::vector<Eigen::Vector2d>& points,
                                                   const std::vector<Eigen::Vector2d>& sparse,
                                                   const Rigid2& initial,
                                                   const SearchWindow& window,
                                                   double* best_score) const {
  const LogOddsGrid& grid = submap.level(std::min(options_.search_level, submap.num_levels() - 1));
  search_.Prepare(grid, sparse, initial, window);
  const SearchCandidate best = search_.Best(*best_score);
  if (!best.found()) return std::nullopt;
  *best_score = best.score;
  if (search_.HasRival(best, options_.ambiguity_distance, options_.min_ambiguity_ratio)) {
    return std::nullopt;
  }
  const Rigid2 start(initial.translation() + best.offset, best.angle);
  const ScanMatchResult refined =
      refiner_.Match(submap, points, start, start, Eigen::Vector3d::Zero());
  LoopMatch match;
  match.pose = refined.pose;
  match.covariance = refined.covariance;
  match.search_score = best.score;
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
