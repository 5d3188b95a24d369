#include "sim/world/laser.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace mrslam {
namespace sim {

double CastRayAtDisc(const Eigen::Vector2d& origin, const Eigen::Vector2d& unit_direction,
                     const Disc& disc) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const double ox = disc.center.x() - origin.x();
  const double oy = disc.center.y() - origin.y();
  const double c = ox * ox + oy * oy - disc.radius * disc.radius;
  if (c <= 0.0) return 0.0;
  const double b = ox * unit_direction.x() + oy * unit_direction.y();
  if (b <= 0.0) return kInfinity;
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return kInfinity;
  // The nearer root b - sqrt(D), written without cancellation.
  return c / (b + std::sqrt(discriminant));
}

namespace {

// Lowers each beam's range to the nearest disc in reach, casting only the beams inside the
// angle a disc subtends (plus one beam either side against rounding), so the cost grows with
// the beams it covers rather than with beams x discs.
void CastDiscs(const LaserOptions& o, const std::vector<Disc>& discs, const Rigid2& pose,
               const std::vector<Eigen::Vector2d>& directions, std::vector<double>* ranges) {
  const Eigen::Vector2d origin = pose.translation();
  const int n = static_cast<int>(directions.size());
  const double increment = o.angle_increment();
  for (const Disc& disc : discs) {
    const Eigen::Vector2d offset = disc.center - origin;
    const double distance = offset.norm();
    if (distance - disc.radius > o.range_max) continue;
    if (distance <= disc.radius || increment <= 0.0) {
      for (int i = 0; i < n; ++i) {
        (*ranges)[i] = std::min((*ranges)[i], CastRayAtDisc(origin, directions[i], disc));
      }
      continue;
    }
    const double half_width = std::asin(disc.radius / distance);
    // Bearing measured from the first beam; beams cover [0, fov], which may pass pi, so the
    // disc is looked for at its bearing and one turn either side.
    const double bearing =
        NormalizeAngle(std::atan2(offset.y(), offset.x()) - pose.angle() - o.angle_min);
    for (const double b : {bearing - 2.0 * M_PI, bearing, bearing + 2.0 * M_PI}) {
      const int first = std::max(0, static_cast<int>(std::floor((b - half_width) / increment)) - 1);
      const int last =
          std::min(n - 1, static_cast<int>(std::ceil((b + half_width) / increment)) + 1);
      for (int i = first; i <= last; ++i) {
        (*ranges)[i] = std::min((*ranges)[i], CastRayAtDisc(origin, directions[i], disc));
      }
    }
  }
}

// The measured ranges from the true ones: the no-hit value beyond the limits, else the true
// range plus the range noise, kept within the limits.
void MeasureRanges(const LaserOptions& o, const std::vector<double>& ranges, Random* rng,
                   std::vector<float>* measured) {
  const float no_hit = static_cast<float>(o.NoHitValue());
  const bool noisy = o.noise && rng != nullptr;
  const int n = static_cast<int>(ranges.size());
  for (int i = 0; i < n; ++i) {
    double range = ranges[i];
    if (!(range <= o.range_max) || range < o.range_min) {
      (*measured)[i] = no_hit;
      continue;
    }
    if (noisy) {
      const double sigma = o.sigma_constant + o.sigma_proportional * range;
      range = std::clamp(range + sigma * rng->Gaussian(), o.range_min, o.range_max);
    }
    (*measured)[i] = static_cast<float>(range);
  }
}

}  // namespace

LaserSimulator::LaserSimulator(const LaserOptions& options) : options_(options) {
  const int n = std::max(options_.num_beams, 0);
  cos_beam_.resize(n);
  sin_beam_.resize(n);
  const double increment = options_.angle_increment();
  for (int i = 0; i < n; ++i) {
    const double angle = options_.angle_min + i * increment;
    cos_beam_[i] = std::cos(angle);
    sin_beam_[i] = std::sin(angle);
  }
}

void LaserSimulator::Scan(const WallRaster& walls, const std::vector<Disc>& discs,
                          const Rigid2& pose, Random* rng, LaserScan* scan) const {
  const LaserOptions& o = options_;
  scan->angle_min = static_cast<float>(o.angle_min);
  scan->angle_increment = static_cast<float>(o.angle_increment());
  scan->range_min = static_cast<float>(o.range_min);
  scan->range_max = static_cast<float>(o.range_max);
  const int n = static_cast<int>(cos_beam_.size());
  scan->ranges.resize(n);

  const Eigen::Vector2d origin = pose.translation();
  const double c = std::cos(pose.angle());
  const double s = std::sin(pose.angle());
  auto direction = [&](int i) {
    return Eigen::Vector2d(c * cos_beam_[i] - s * sin_beam_[i],
                           s * cos_beam_[i] + c * sin_beam_[i]);
  };
  // True ranges: walls first, then the discs.
  std::vector<double>& ranges = scratch_ranges_;
  ranges.resize(n);
  std::vector<Eigen::Vector2d>& directions = scratch_directions_;
  directions.resize(n);
  for (int i = 0; i < n; ++i) directions[i] = direction(i);
  walls.CastRays(origin, directions.data(), n, o.range_max, ranges.data());
  CastDiscs(o, discs, pose, directions, &ranges);
  MeasureRanges(o, ranges, rng, &scan->ranges);
}

}  // namespace sim
}  // namespace mrslam
