#include "slam/scan_to_scan_matcher.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "tests/slam/synthetic_world.h"

namespace mrslam {
namespace slam {
namespace {

using testing::Returns;
using testing::SegmentWorld;

TEST_CASE("scan-to-scan matching recovers the relative pose of two noisy scans",
          "[slam][scan_to_scan]") {
  const SegmentWorld world = testing::MakeRoomWithFurniture();
  std::mt19937_64 rng(5);
  const ScanToScanMatcher matcher;
  const Rigid2 reference_pose(2.0, 3.0, 0.3);
  const Rigid2 query_pose(2.6, 3.3, 0.5);
  const PreparedScan reference =
      matcher.Prepare(Returns(world.Scan(reference_pose, 0.0, 0.01, &rng)));
  const PreparedScan query = matcher.Prepare(Returns(world.Scan(query_pose, 0.1, 0.01, &rng)));
  REQUIRE(reference.line_points > 300);
  const Rigid2 truth = reference_pose.inverse() * query_pose;
  for (const Rigid2& error :
       {Rigid2(0.15, -0.1, 0.05), Rigid2(-0.1, 0.15, -0.05), Rigid2(0.0, 0.0, 0.07), Rigid2()}) {
    INFO("initial error " << error.x() << ", " << error.y() << ", " << error.angle());
    const std::optional<ScanToScanMatch> match = matcher.Match(reference, query, truth * error);
    REQUIRE(match.has_value());
    CHECK((match->relative.translation() - truth.translation()).norm() < 0.005);
    CHECK(std::abs(NormalizeAngle(match->relative.angle() - truth.angle())) < 0.0015);
    CHECK(match->overlap > 0.6);
    CHECK(match->rms_residual < 0.02);
    // The covariance is consistent with the error it claims (within a few sigmas).
    CHECK(std::sqrt(match->covariance(2, 2)) < 0.002);
    CHECK(match->covariance.determinant() > 0.0);
  }
}

TEST_CASE("scan-to-scan matching in a corridor reports the slide along it",
          "[slam][scan_to_scan]") {
  SegmentWorld corridor;  // 30 m long, 2 m wide, no ends in range
  corridor.AddSegment({-15.0, -1.0}, {15.0, -1.0});
  corridor.AddSegment({-15.0, 1.0}, {15.0, 1.0});
  std::mt19937_64 rng(7);
  const ScanToScanMatcher matcher;
  const PreparedScan reference =
      matcher.Prepare(Returns(corridor.Scan(Rigid2(0.0, 0.0, 0.0), 0.0, 0.01, &rng)));
  const PreparedScan query =
      matcher.Prepare(Returns(corridor.Scan(Rigid2(0.3, 0.1, 0.02), 0.1, 0.01, &rng)));
  const std::optional<ScanToScanMatch> match =
      matcher.Match(reference, query, Rigid2(0.3, 0.0, 0.0));
  REQUIRE(match.has_value());
  // Across the corridor and in heading the walls pin it down...
  CHECK(std::abs(match->relative.y() - 0.1) < 0.005);
  CHECK(std::abs(match->relative.angle() - 0.02) < 0.002);
  // ...along it nothing does, and the covariance must say so, for the pose graph.
  CHECK(match->covariance(0, 0) > 100.0 * match->covariance(1, 1));
}

TEST_CASE("scan-to-scan matching rejects the other face of a thin wall and unrelated scans",
          "[slam][scan_to_scan]") {
  SegmentWorld world;
  world.AddBox(0.0, 0.0, 8.0, 6.0);
  world.AddSegment({4.0, 0.0}, {4.0, 6.0});  // a partition: two 4 x 6 rooms
  std::mt19937_64 rng(9);
  const ScanToScanMatcher matcher;
  // Left room looking at the partition; right room looking at it from behind, 5 cm away in
  // the initial guess, so that nearest neighbours exist but their normals point the other way.
  const PreparedScan left =
      matcher.Prepare(Returns(world.Scan(Rigid2(3.0, 3.0, 0.0), 0.0, 0.01, &rng)));
  const PreparedScan right =
      matcher.Prepare(Returns(world.Scan(Rigid2(5.0, 3.0, M_PI), 0.1, 0.01, &rng)));
  const Rigid2 truth = Rigid2(3.0, 3.0, 0.0).inverse() * Rigid2(5.0, 3.0, M_PI);
  CHECK_FALSE(matcher.Match(left, right, truth).has_value());

  // A scan of a different room altogether.
  const SegmentWorld other = testing::MakeTwoRooms();
  const PreparedScan unrelated =
      matcher.Prepare(Returns(other.Scan(Rigid2(2.0, 2.5, 1.0), 0.0, 0.01, &rng)));
  CHECK_FALSE(matcher.Match(left, unrelated, Rigid2()).has_value());
}

TEST_CASE("scan preparation fits normals on walls, not across corners", "[slam][scan_to_scan]") {
  SegmentWorld world;
  world.AddBox(0.0, 0.0, 4.0, 4.0);
  const ScanToScanMatcher matcher;
  std::mt19937_64 rng(3);
  for (const double noise : {0.0, 0.01}) {
    INFO("range noise " << noise);
    const Rigid2 pose(2.0, 1.5, 0.2);
    const PreparedScan scan = matcher.Prepare(Returns(world.Scan(pose, 0.0, noise, &rng)));
    REQUIRE(scan.points.size() > 500);
    int away_from_corners = 0, with_normal = 0;
    double sum_error = 0.0;
    for (size_t i = 0; i < scan.points.size(); ++i) {
      const Eigen::Vector2d p = pose * scan.points[i];
      // On a wall one of these is zero, the other the distance to the nearest corner.
      const double to_corner = std::max(std::min(p.x(), 4.0 - p.x()), std::min(p.y(), 4.0 - p.y()));
      if (to_corner < 0.25) continue;
      ++away_from_corners;
      const Eigen::Vector2d& n = scan.normals[i];
      if (n.isZero()) continue;
      ++with_normal;
      // Every wall is axis-aligned, and the normal points back towards the sensor.
      const Eigen::Vector2d world_normal = pose.rotation() * n;
      sum_error += std::acos(
          std::min(1.0, std::max(std::abs(world_normal.x()), std::abs(world_normal.y()))));
      CHECK(n.dot(scan.points[i]) < 0.0);
    }
    CHECK(with_normal > 0.9 * away_from_corners);
    CHECK(sum_error / with_normal < (noise > 0.0 ? 0.1 : 1e-6));
  }
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
