#include "tests/slam/synthetic_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrslam {
namespace slam {
namespace testing {

void SegmentWorld::AddSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  segments_.emplace_back(a, b);
}

void SegmentWorld::AddBox(double x0, double y0, double x1, double y1) {
  AddSegment({x0, y0}, {x1, y0});
  AddSegment({x1, y0}, {x1, y1});
  AddSegment({x1, y1}, {x0, y1});
  AddSegment({x0, y1}, {x0, y0});
}

double SegmentWorld::CastRay(const Eigen::Vector2d& origin, double angle) const {
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : segments_) {
    const Eigen::Vector2d e = b - a;
    const double denom = d.x() * e.y() - d.y() * e.x();
    if (std::abs(denom) < 1e-12) continue;
    const Eigen::Vector2d w = a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denom;  // along the ray
    const double u = (w.x() * d.y() - w.y() * d.x()) / denom;  // along the segment
    if (t > 0.0 && u >= 0.0 && u <= 1.0 && t < best) best = t;
  }
  return best;
}

double SegmentWorld::DistanceToNearestWall(const Eigen::Vector2d& point) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : segments_) {
    const Eigen::Vector2d e = b - a;
    const double f = std::clamp((point - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + f * e - point).norm());
  }
  return best;
}

LaserScan SegmentWorld::Scan(const Rigid2& pose, double time, double noise_stddev,
                             std::mt19937_64* rng) const {
  LaserScan scan;
  scan.time = time;
  const int beams = 683;
  const double fov = 240.0 * M_PI / 180.0;
  scan.angle_min = static_cast<float>(-fov / 2.0);
  scan.angle_increment = static_cast<float>(fov / (beams - 1));
  scan.range_min = 0.02f;
  scan.range_max = 5.6f;
  scan.ranges.resize(beams);
  std::normal_distribution<double> noise(0.0, noise_stddev > 0.0 ? noise_stddev : 1.0);
  for (int i = 0; i < beams; ++i) {
    const double angle = pose.angle() + static_cast<double>(scan.angle_min) +
                         i * static_cast<double>(scan.angle_increment);
    double range = CastRay(pose.translation(), angle);
    if (range > scan.range_max) {
      scan.ranges[i] = scan.range_max + 1.0f;
      continue;
    }
    if (noise_stddev > 0.0 && rng != nullptr) range += noise(*rng);
    scan.ranges[i] = static_cast<float>(std::min<double>(range, scan.range_max - 1e-3));
  }
  return scan;
}

SegmentWorld MakeRoomWithFurniture() {
  SegmentWorld world;
  world.AddBox(0.0, 0.0, 8.0, 6.0);
  world.AddBox(5.0, 1.2, 5.6, 1.8);          // pillar
  world.AddSegment({2.5, 6.0}, {2.5, 4.2});  // inner wall from the top
  world.AddSegment({0.0, 2.0}, {1.4, 2.0});  // L-shaped nook, bottom left
  world.AddSegment({1.4, 2.0}, {1.4, 1.2});
  world.AddBox(6.4, 4.0, 7.0, 4.3);  // a shelf
  return world;
}

SegmentWorld MakeTwoRooms() {
  SegmentWorld world;
  world.AddBox(0.0, 0.0, 10.0, 5.0);
  world.AddSegment({6.0, 0.0}, {6.0, 2.0});  // dividing wall with a 1 m door
  world.AddSegment({6.0, 3.0}, {6.0, 5.0});
  world.AddBox(2.0, 1.5, 2.4, 1.9);  // pillars
  world.AddBox(4.0, 3.2, 4.3, 3.5);
  world.AddBox(8.0, 1.0, 9.0, 1.3);  // a table in the second room
  return world;
}

std::vector<Rigid2> PlanMotion(const Rigid2& start, const std::vector<Eigen::Vector2d>& waypoints,
                               double speed, double turn_rate, double period) {
  std::vector<Rigid2> poses{start};
  for (const Eigen::Vector2d& goal : waypoints) {
    const Rigid2 at = poses.back();
    const Eigen::Vector2d to = goal - at.translation();
    const double turn = NormalizeAngle(std::atan2(to.y(), to.x()) - at.angle());
    const int turn_steps = static_cast<int>(std::ceil(std::abs(turn) / (turn_rate * period)));
    for (int i = 1; i <= turn_steps; ++i) {
      poses.emplace_back(at.translation(), at.angle() + turn * i / turn_steps);
    }
    const double heading = at.angle() + turn;
    const int drive_steps = static_cast<int>(std::ceil(to.norm() / (speed * period)));
    for (int i = 1; i <= drive_steps; ++i) {
      poses.emplace_back(at.translation() + to * (static_cast<double>(i) / drive_steps), heading);
    }
  }
  return poses;
}

std::vector<Eigen::Vector2d> Returns(const LaserScan& scan) {
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (r < scan.range_min || r >= scan.range_max) continue;
    const double a = scan.angle_min + i * static_cast<double>(scan.angle_increment);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

MultiResolutionMap MapFromScans(const SegmentWorld& world, const std::vector<Rigid2>& poses,
                                double noise_stddev, std::mt19937_64* rng) {
  MultiResolutionMap map(MultiResolutionMapOptions{});
  for (const Rigid2& pose : poses) {
    std::vector<Eigen::Vector2d> hits;
    for (const Eigen::Vector2d& p : Returns(world.Scan(pose, 0.0, noise_stddev, rng))) {
      hits.push_back(pose * p);
    }
    map.InsertScan(pose.translation(), hits, {});
  }
  return map;
}

}  // namespace testing
}  // namespace slam
}  // namespace mrslam
