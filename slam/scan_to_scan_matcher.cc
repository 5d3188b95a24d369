#include "slam/scan_to_scan_matcher.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mrslam {
namespace slam {

namespace {

// Sets return i's normal (and its fitted position) when the returns near it along the beams
// form a line; lines carry the point-to-line residuals that the matcher minimises.
void FitReturnNormal(const ScanToScanMatcherOptions& o, int i, PreparedScan* scan) {
  const std::vector<Eigen::Vector2d>& points = scan->points;
  const int n = static_cast<int>(points.size());
  const double radius2 = o.normal_radius * o.normal_radius;
  const double step2 = o.normal_max_step * o.normal_max_step;
  const Eigen::Vector2d& p = points[i];
  const double sigma = o.range_noise_constant + o.range_noise_fraction * p.norm();
  scan->range_stddev[i] = static_cast<float>(sigma);
  Eigen::Vector2d sum = p;
  Eigen::Matrix2d outer = p * p.transpose();
  int count = 1;
  for (const int direction : {-1, 1}) {
    for (int k = 1; k <= o.normal_max_beams; ++k) {
      const int j = i + direction * k;
      if (j < 0 || j >= n) break;
      if ((points[j] - points[j - direction]).squaredNorm() > step2) break;
      if ((points[j] - p).squaredNorm() > radius2) break;
      sum += points[j];
      outer += points[j] * points[j].transpose();
      ++count;
    }
  }
  if (count < o.min_normal_points) return;
  const Eigen::Vector2d mean = sum / count;
  const Eigen::Matrix2d spread = outer / count - mean * mean.transpose();
  // Closed-form eigen decomposition of the symmetric 2 x 2 spread.
  const double a = spread(0, 0), b = spread(0, 1), c = spread(1, 1);
  const double half_trace = 0.5 * (a + c);
  const double root = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  const double smallest = half_trace - root;
  const double largest = half_trace + root;
  const double thickness = std::sqrt(std::max(0.0, smallest));
  if (thickness > o.line_thickness_constant + o.line_thickness_noise * sigma ||
      largest < o.min_line_length * o.min_line_length) {
    return;
  }
  // The eigenvector of the smallest eigenvalue.
  Eigen::Vector2d normal = std::abs(b) > 1e-15
                               ? Eigen::Vector2d(b, smallest - a)
                               : (a < c ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1));
  normal.normalize();
  if (normal.dot(p) > 0.0) normal = -normal;  // towards the sensor
  scan->normals[i] = normal;
  if (o.fit_returns_to_lines) scan->fitted[i] = p - normal * normal.dot(p - mean);
  ++scan->line_points;
}

// Bucket grid (CSR) over the returns with a normal, for the nearest-neighbour search.
void BuildBuckets(double bucket_size, PreparedScan* scan) {
  const int n = static_cast<int>(scan->points.size());
  scan->bucket_size = bucket_size;
  const double inv = 1.0 / scan->bucket_size;
  std::vector<Eigen::Vector2i> cell(n);
  Eigen::Vector2i low = Eigen::Vector2i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector2i high = Eigen::Vector2i::Constant(std::numeric_limits<int>::min());
  for (int i = 0; i < n; ++i) {
    if (scan->normals[i].isZero()) continue;
    cell[i] = (scan->points[i] * inv).array().floor().cast<int>();
    low = low.cwiseMin(cell[i]);
    high = high.cwiseMax(cell[i]);
  }
  scan->bucket_min_x = low.x();
  scan->bucket_min_y = low.y();
  scan->bucket_width = high.x() - low.x() + 1;
  scan->bucket_height = high.y() - low.y() + 1;
  const int buckets = scan->bucket_width * scan->bucket_height;
  scan->bucket_start.assign(buckets + 1, 0);
  std::vector<int> bucket_of(n, -1);
  for (int i = 0; i < n; ++i) {
    if (scan->normals[i].isZero()) continue;
    bucket_of[i] = (cell[i].y() - low.y()) * scan->bucket_width + (cell[i].x() - low.x());
    ++scan->bucket_start[bucket_of[i] + 1];
  }
  for (int k = 0; k < buckets; ++k) scan->bucket_start[k + 1] += scan->bucket_start[k];
  scan->bucket_points.resize(scan->line_points);
  std::vector<int> fill(scan->bucket_start.begin(), scan->bucket_start.end() - 1);
  for (int i = 0; i < n; ++i) {
    if (bucket_of[i] >= 0) scan->bucket_points[fill[bucket_of[i]]++] = i;
  }
}

}  // namespace

PreparedScan ScanToScanMatcher::Prepare(const std::vector<Eigen::Vector2d>& points) const {
  PreparedScan scan;
  scan.points = points;
  const int n = static_cast<int>(points.size());
  scan.normals.assign(n, Eigen::Vector2d::Zero());
  scan.range_stddev.resize(n);
  scan.fitted = points;
  for (int i = 0; i < n; ++i) FitReturnNormal(options_, i, &scan);
  if (scan.line_points == 0) return scan;
  BuildBuckets(options_.initial_correspondence_distance, &scan);
  return scan;
}

namespace {

// The Gauss-Newton normal equations of one iteration, summed over the correspondences.
struct NormalEquations {
  double h00 = 0, h01 = 0, h02 = 0, h11 = 0, h12 = 0, h22 = 0, g0 = 0, g1 = 0, g2 = 0;
  int correspondences = 0;
  double chi2 = 0.0, squared_distance = 0.0;
};

// The nearest reference return within max_distance2 of (px, py) whose normal faces the same
// way as (nqx, nqy), or -1; the 3 x 3 buckets around it hold every candidate.
int NearestCompatibleReturn(const PreparedScan& reference, double px, double py, double nqx,
                            double nqy, double max_distance2, double cos_normal) {
  const double inv_bucket = 1.0 / reference.bucket_size;
  const int bx = static_cast<int>(std::floor(px * inv_bucket)) - reference.bucket_min_x;
  const int by = static_cast<int>(std::floor(py * inv_bucket)) - reference.bucket_min_y;
  int best = -1;
  double best_d2 = max_distance2;
  for (int yy = std::max(0, by - 1); yy <= std::min(reference.bucket_height - 1, by + 1); ++yy) {
    for (int xx = std::max(0, bx - 1); xx <= std::min(reference.bucket_width - 1, bx + 1); ++xx) {
      const int bucket = yy * reference.bucket_width + xx;
      for (int k = reference.bucket_start[bucket]; k < reference.bucket_start[bucket + 1]; ++k) {
        const int j = reference.bucket_points[k];
        const Eigen::Vector2d& r = reference.points[j];
        const double dx = px - r.x(), dy = py - r.y();
        const double d2 = dx * dx + dy * dy;
        if (d2 >= best_d2) continue;
        const Eigen::Vector2d& nr = reference.normals[j];
        if (nr.x() * nqx + nr.y() * nqy < cos_normal) continue;
        best = j;
        best_d2 = d2;
      }
    }
  }
  return best;
}

// Pairs every line-like query return, moved by (x, y, theta), with a reference line and sums
// the Huber-weighted point-to-line residuals, each whitened by both returns' range noise.
NormalEquations SumNormalEquations(const ScanToScanMatcherOptions& o, const PreparedScan& reference,
                                   const PreparedScan& query, double x, double y, double theta,
                                   double max_distance2) {
  const double cos_normal = std::cos(o.max_normal_angle);
  const double c = std::cos(theta), s = std::sin(theta);
  NormalEquations eq;
  const int n = static_cast<int>(query.points.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& nq = query.normals[i];
    if (nq.x() == 0.0 && nq.y() == 0.0) continue;
    const Eigen::Vector2d& q = query.fitted[i];
    const double rqx = c * q.x() - s * q.y();
    const double rqy = s * q.x() + c * q.y();
    const double px = x + rqx, py = y + rqy;
    const double nqx = c * nq.x() - s * nq.y();
    const double nqy = s * nq.x() + c * nq.y();
    const int best =
        NearestCompatibleReturn(reference, px, py, nqx, nqy, max_distance2, cos_normal);
    if (best < 0) continue;
    const Eigen::Vector2d& r = reference.fitted[best];
    const Eigen::Vector2d& nr = reference.normals[best];
    const double e = nr.x() * (px - r.x()) + nr.y() * (py - r.y());
    const double sigma2 =
        static_cast<double>(query.range_stddev[i]) * query.range_stddev[i] +
        static_cast<double>(reference.range_stddev[best]) * reference.range_stddev[best];
    const double z = std::abs(e) / std::sqrt(sigma2);
    const double robust = z <= o.huber_scale ? 1.0 : o.huber_scale / z;
    const double w = robust / sigma2;
    const double jt = nr.x() * -rqy + nr.y() * rqx;
    eq.h00 += w * nr.x() * nr.x();
    eq.h01 += w * nr.x() * nr.y();
    eq.h02 += w * nr.x() * jt;
    eq.h11 += w * nr.y() * nr.y();
    eq.h12 += w * nr.y() * jt;
    eq.h22 += w * jt * jt;
    eq.g0 += w * nr.x() * e;
    eq.g1 += w * nr.y() * e;
    eq.g2 += w * jt * e;
    eq.chi2 += robust * z * z;
    eq.squared_distance += e * e;
    ++eq.correspondences;
  }
  return eq;
}

// The match at the final pose, with the Hessian's inverse as covariance scaled up when the
// residuals are larger than the noise model; empty when it fails the acceptance limits.
std::optional<ScanToScanMatch> AcceptMatch(const ScanToScanMatcherOptions& o,
                                           const PreparedScan& query, const Rigid2& initial,
                                           const Rigid2& relative, const Eigen::Matrix3d& hessian,
                                           const NormalEquations& eq, int iterations) {
  ScanToScanMatch match;
  match.relative = relative;
  match.correspondences = eq.correspondences;
  match.overlap = static_cast<double>(eq.correspondences) / query.line_points;
  match.rms_residual = std::sqrt(eq.squared_distance / eq.correspondences);
  match.iterations = iterations;
  const double dof = std::max(1, eq.correspondences - 3);
  const double variance_factor = std::max(1.0, eq.chi2 / dof);
  Eigen::Matrix3d information = hessian / variance_factor;
  information.diagonal().array() += 1e-9;
  match.covariance = information.ldlt().solve(Eigen::Matrix3d::Identity());
  const Rigid2 correction = initial.inverse() * match.relative;
  if (match.overlap < o.min_overlap || !match.covariance.allFinite() ||
      correction.translation().norm() > o.max_correction_distance ||
      std::abs(correction.angle()) > o.max_correction_angle) {
    return std::nullopt;
  }
  return match;
}

}  // namespace

std::optional<ScanToScanMatch> ScanToScanMatcher::Match(const PreparedScan& reference,
                                                        const PreparedScan& query,
                                                        const Rigid2& initial) const {
  const ScanToScanMatcherOptions& o = options_;
  if (reference.line_points < o.min_correspondences || query.line_points < o.min_correspondences) {
    return std::nullopt;
  }
  const int shrink_iterations = std::max(1, o.max_iterations / 2);
  double x = initial.x(), y = initial.y(), theta = initial.angle();
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  NormalEquations eq;
  int iteration = 0;
  for (; iteration < o.max_iterations; ++iteration) {
    const double f = std::min(1.0, static_cast<double>(iteration) / shrink_iterations);
    const double max_distance =
        o.initial_correspondence_distance +
        f * (o.final_correspondence_distance - o.initial_correspondence_distance);
    eq = SumNormalEquations(o, reference, query, x, y, theta, max_distance * max_distance);
    if (eq.correspondences < o.min_correspondences) return std::nullopt;
    hessian << eq.h00, eq.h01, eq.h02, eq.h01, eq.h11, eq.h12, eq.h02, eq.h12, eq.h22;
    Eigen::Matrix3d damped = hessian;
    damped.diagonal().array() += 1e-9 * (1.0 + damped.diagonal().array());
    const Eigen::Vector3d step = damped.ldlt().solve(-Eigen::Vector3d(eq.g0, eq.g1, eq.g2));
    if (!step.allFinite()) return std::nullopt;
    x += step.x();
    y += step.y();
    theta = NormalizeAngle(theta + step.z());
    if (f >= 1.0 && std::hypot(step.x(), step.y()) < o.min_translation_step &&
        std::abs(step.z()) < o.min_angle_step) {
      ++iteration;
      break;
    }
  }
  // Without convergence within max_iterations the last, small step is used as well.
  return AcceptMatch(o, query, initial, Rigid2(x, y, theta), hessian, eq, iteration);
}

}  // namespace slam
}  // namespace mrslam
