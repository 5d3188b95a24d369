#include "slam/scan_matcher.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace mrslam {
namespace slam {
namespace {

struct NormalEquations {
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  // J^T r, pointing downhill
  double squared_residual = 0.0;
  int points = 0;
};

// Accumulates the scan part of the normal equations at `pose` on one level, in metres and
// radians. Explicit loop on plain data: this is the hot path.
void Accumulate(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                double range_weight_scale, double x, double y, double theta, NormalEquations* out) {
  const double inv = 1.0 / grid.resolution();
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  double h00 = 0, h01 = 0, h02 = 0, h11 = 0, h12 = 0, h22 = 0;
  double g0 = 0, g1 = 0, g2 = 0, sum_r2 = 0;
  int used = 0;
  for (const Eigen::Vector2d& p : points) {
    const double rx = c * p.x() - s * p.y();
    const double ry = s * p.x() + c * p.y();
    double value, du, dv;
    if (!grid.Interpolate((x + rx) * inv - 0.5, (y + ry) * inv - 0.5, &value, &du, &dv)) {
      continue;
    }
    const double r = 1.0 - value;
    const double falloff = 1.0 + range_weight_scale * std::sqrt(p.x() * p.x() + p.y() * p.y());
    const double w = 1.0 / (falloff * falloff);
    const double gx = du * inv;  // dM/dx per metre
    const double gy = dv * inv;
    const double gt = -gx * ry + gy * rx;  // dM/dtheta
    h00 += w * gx * gx;
    h01 += w * gx * gy;
    h02 += w * gx * gt;
    h11 += w * gy * gy;
    h12 += w * gy * gt;
    h22 += w * gt * gt;
    g0 += w * gx * r;
    g1 += w * gy * r;
    g2 += w * gt * r;
    sum_r2 += w * r * r;
    ++used;
  }
  out->hessian << h00, h01, h02, h01, h11, h12, h02, h12, h22;
  out->gradient << g0, g1, g2;
  out->squared_residual = sum_r2;
  out->points = used;
}

double Objective(const NormalEquations& equations, const Eigen::Vector3d& prior_information,
                 const Eigen::Vector3d& to_prior) {
  return equations.squared_residual + to_prior.dot(prior_information.cwiseProduct(to_prior));
}

Eigen::Vector3d ToPrior(const Eigen::Vector3d& prior, const Eigen::Vector3d& pose) {
  return Eigen::Vector3d(prior.x() - pose.x(), prior.y() - pose.y(),
                         NormalizeAngle(prior.z() - pose.z()));
}

// Gauss-Newton on one level with the prior, until the step is below the minimum steps.
void GaussNewtonOnLevel(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                        const ScanMatcherOptions& o, int iterations,
                        const Eigen::Vector3d& prior_vector,
                        const Eigen::Vector3d& prior_information, Eigen::Vector3d* pose,
                        NormalEquations* equations) {
  for (int it = 0; it < iterations; ++it) {
    Accumulate(grid, points, o.range_weight_scale, pose->x(), pose->y(), pose->z(), equations);
    Eigen::Matrix3d hessian = equations->hessian;
    Eigen::Vector3d gradient = equations->gradient;
    // Prior: information * (prior - pose), with the angle difference wrapped.
    hessian.diagonal() += prior_information;
    gradient += prior_information.cwiseProduct(ToPrior(prior_vector, *pose));
    // A little damping keeps a scan without structure (and no prior) solvable.
    hessian.diagonal().array() += 1e-6 * (1.0 + hessian.diagonal().array());
    const Eigen::Vector3d step = hessian.ldlt().solve(gradient);
    if (!step.allFinite()) break;
    *pose += step;
    pose->z() = NormalizeAngle(pose->z());
    if (std::hypot(step.x(), step.y()) < o.min_translation_step &&
        std::abs(step.z()) < o.min_angle_step) {
      break;
    }
  }
}

// The result at the final pose, with the covariance from the finest level's Hessian scaled
// by the residual and floored at the minimum standard deviations.
ScanMatchResult ResultAt(const LogOddsGrid& finest, const std::vector<Eigen::Vector2d>& points,
                         const ScanMatcherOptions& o, const Eigen::Vector3d& prior_information,
                         const Eigen::Vector3d& pose, NormalEquations* equations) {
  const double x = pose.x(), y = pose.y(), theta = pose.z();
  Accumulate(finest, points, o.range_weight_scale, x, y, theta, equations);
  ScanMatchResult result;
  result.pose = Rigid2(x, y, theta);
  result.points_used = equations->points;
  result.mean_squared_residual =
      equations->points > 0 ? equations->squared_residual / equations->points : 1.0;
  Eigen::Matrix3d information = equations->hessian;
  const double dof = std::max(1, equations->points - 3);
  const double residual_variance = std::max(equations->squared_residual / dof, 0.01);
  information /= residual_variance;
  information.diagonal() += prior_information;
  information.diagonal().array() += 1e-9;
  result.covariance = information.ldlt().solve(Eigen::Matrix3d::Identity());
  const double min_t2 = o.min_translation_stddev * o.min_translation_stddev;
  const double min_a2 = o.min_angle_stddev * o.min_angle_stddev;
  result.covariance(0, 0) = std::max(result.covariance(0, 0), min_t2);
  result.covariance(1, 1) = std::max(result.covariance(1, 1), min_t2);
  result.covariance(2, 2) = std::max(result.covariance(2, 2), min_a2);
  return result;
}

}  // namespace

ScanMatchResult ScanMatcher::Match(const MultiResolutionMap& map,
                                   const std::vector<Eigen::Vector2d>& points,
                                   const Rigid2& initial, const Rigid2& prior) const {
  return Match(map, points, initial, prior,
               Eigen::Vector3d(options_.translation_prior_weight, options_.translation_prior_weight,
                               options_.rotation_prior_weight));
}

ScanMatchResult ScanMatcher::Match(const MultiResolutionMap& map,
                                   const std::vector<Eigen::Vector2d>& points,
                                   const Rigid2& initial, const Rigid2& prior,
                                   const Eigen::Vector3d& prior_information) const {
  const Eigen::Vector3d start(initial.x(), initial.y(), initial.angle());
  const Eigen::Vector3d prior_vector(prior.x(), prior.y(), prior.angle());
  Eigen::Vector3d pose = start;
  NormalEquations equations;
  for (int k = map.num_levels() - 1; k >= 0; --k) {
    const LogOddsGrid& grid = map.level(k);
    const int iterations = k == 0 ? options_.finest_iterations : options_.coarse_iterations;
    if (k != map.num_levels() - 1 && pose != start) {
      // A coarse cell places a wall anywhere within it, so a coarse estimate can be off by
      // half a coarse cell: a whole cell of this level, the edge of its basin. When the
      // start fits this level better than the coarse estimate does, start from there.
      NormalEquations at_start;
      Accumulate(grid, points, options_.range_weight_scale, start.x(), start.y(), start.z(),
                 &at_start);
      Accumulate(grid, points, options_.range_weight_scale, pose.x(), pose.y(), pose.z(),
                 &equations);
      if (at_start.points >= equations.points &&
          Objective(at_start, prior_information, ToPrior(prior_vector, start)) <
              Objective(equations, prior_information, ToPrior(prior_vector, pose))) {
        pose = start;
      }
    }
    GaussNewtonOnLevel(grid, points, options_, iterations, prior_vector, prior_information, &pose,
                       &equations);
  }
  return ResultAt(map.level(0), points, options_, prior_information, pose, &equations);
}

}  // namespace slam
}  // namespace mrslam
