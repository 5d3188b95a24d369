#include "slam/loop_closure.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "tests/slam/synthetic_world.h"

namespace mrslam {
namespace slam {
namespace {

using testing::MapFromScans;
using testing::Returns;
using testing::SegmentWorld;

// A submap of three scans of the furnished room, and the returns of a fourth scan at truth.
struct RoomCase {
  SegmentWorld world = testing::MakeRoomWithFurniture();
  Rigid2 truth = Rigid2(3.5, 2.5, 1.0);
  MultiResolutionMap submap;
  std::vector<Eigen::Vector2d> points;
  explicit RoomCase(std::mt19937_64* rng)
      : submap(MapFromScans(world,
                            {Rigid2(2.0, 3.0, 0.3), Rigid2(3.0, 3.5, -0.5), Rigid2(4.0, 3.0, 2.0)},
                            0.01, rng)),
        points(Returns(world.Scan(truth, 0.0, 0.01, rng))) {}
};

TEST_CASE("loop closure finds a known offset between scans of a synthetic room",
          "[slam][loop_closure]") {
  std::mt19937_64 rng(11);
  const RoomCase room(&rng);
  const LoopCloser closer(LoopClosureOptions{}, ScanMatcherOptions{});
  // Drift of up to 0.3 m and 6 degrees, in every direction.
  for (const Rigid2& drift :
       {Rigid2(0.3, -0.2, 0.1), Rigid2(-0.25, 0.25, -0.1), Rigid2(0.0, 0.3, 0.05), Rigid2()}) {
    const Rigid2 initial = room.truth * drift;
    const std::optional<LoopMatch> match = closer.Match(room.submap, room.points, initial);
    INFO("drift " << drift.x() << ", " << drift.y() << ", " << drift.angle());
    REQUIRE(match.has_value());
    CHECK((match->pose.translation() - room.truth.translation()).norm() < 0.02);
    CHECK(std::abs(NormalizeAngle(match->pose.angle() - room.truth.angle())) < 0.005);
    CHECK(match->score > closer.options().min_score);
    CHECK(match->covariance.determinant() > 0.0);
  }
}

TEST_CASE("loop closure searches as far as the drift of a long path can reach",
          "[slam][loop_closure]") {
  std::mt19937_64 rng(14);
  const RoomCase room(&rng);
  LoopClosureOptions options;
  options.linear_growth_per_metre = 0.01;
  options.angular_growth_per_metre = 0.001;
  const LoopCloser closer(options, ScanMatcherOptions{});
  // 1.1 m and 8 degrees off: beyond the tight window, within the one grown over 100 m.
  const Rigid2 initial = Rigid2(1.1, -0.2, 0.0) * room.truth * Rigid2(0.0, 0.0, 0.14);
  CHECK(closer.WindowAfter(0.0).linear < 1.1);
  CHECK(closer.WindowAfter(100.0).linear > 1.3);
  CHECK(closer.WindowAfter(1e6).linear == closer.options().max_linear_window);
  const std::optional<LoopMatch> near = closer.Match(room.submap, room.points, initial, 0.0);
  CHECK_FALSE((near && (near->pose.translation() - room.truth.translation()).norm() < 0.05));
  const std::optional<LoopMatch> far = closer.Match(room.submap, room.points, initial, 100.0);
  REQUIRE(far.has_value());
  CHECK((far->pose.translation() - room.truth.translation()).norm() < 0.02);
  CHECK(std::abs(NormalizeAngle(far->pose.angle() - room.truth.angle())) < 0.005);
}

TEST_CASE("loop closure rejects a scan of another room", "[slam][loop_closure]") {
  std::mt19937_64 rng(12);
  const MultiResolutionMap submap = MapFromScans(
      testing::MakeRoomWithFurniture(), {Rigid2(3.5, 3.0, 0.0), Rigid2(5.0, 4.0, 1.5)}, 0.01, &rng);
  const LoopCloser closer(LoopClosureOptions{}, ScanMatcherOptions{});
  const SegmentWorld other = testing::MakeTwoRooms();
  for (const Rigid2& pose : {Rigid2(3.5, 3.0, 0.0), Rigid2(2.0, 2.5, 0.7), Rigid2(7.0, 3.0, 3.0)}) {
    const std::vector<Eigen::Vector2d> points = Returns(other.Scan(pose, 0.0, 0.01, &rng));
    CHECK_FALSE(closer.Match(submap, points, pose).has_value());
  }
}

TEST_CASE("loop closure rejects a match that slides along a corridor", "[slam][loop_closure]") {
  // Two walls 2 m apart, far longer than the laser's range: nothing fixes x.
  SegmentWorld corridor;
  corridor.AddSegment({-30.0, 0.0}, {30.0, 0.0});
  corridor.AddSegment({-30.0, 2.0}, {30.0, 2.0});
  std::mt19937_64 rng(13);
  const MultiResolutionMap submap = MapFromScans(
      corridor, {Rigid2(-0.5, 1.0, 0.0), Rigid2(0.0, 1.0, 0.0), Rigid2(0.5, 1.0, 0.0)}, 0.01, &rng);
  const LoopCloser closer(LoopClosureOptions{}, ScanMatcherOptions{});
  const Rigid2 truth(0.2, 1.0, 0.0);
  const std::vector<Eigen::Vector2d> points = Returns(corridor.Scan(truth, 0.0, 0.01, &rng));
  for (const Rigid2& drift : {Rigid2(0.2, 0.05, 0.02), Rigid2(), Rigid2(-0.3, 0.0, 0.0)}) {
    CHECK_FALSE(closer.Match(submap, points, truth * drift).has_value());
  }
}

TEST_CASE("loop closure options are checked", "[slam][loop_closure]") {
  LoopClosureOptions options;
  options.angular_step = 0.0;
  CHECK_THROWS_AS(LoopCloser(options, ScanMatcherOptions{}), std::invalid_argument);
  options = LoopClosureOptions{};
  options.every_n_nodes = 0;
  CHECK_THROWS_AS(LoopCloser(options, ScanMatcherOptions{}), std::invalid_argument);
  options = LoopClosureOptions{};
  options.linear_growth_per_metre = -0.01;
  CHECK_THROWS_AS(LoopCloser(options, ScanMatcherOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
