#include "decide/map_group.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <deque>

#include "tests/nav/test_grids.h"

namespace mrslam::decide {
namespace {

MapGroup TwoRobotGroup() {
  MapGroup group;
  group.name = "Jade_Luna";
  group.members = {{"Jade", Rigid2::Identity()}, {"Luna", Rigid2(4.0, 1.0, M_PI / 2)}};
  return group;
}

TEST_CASE("group targets convert into the receiving robot's own map frame", "[decide]") {
  const MapGroup group = TwoRobotGroup();
  // Luna's map frame is rotated by 90 degrees and shifted by (4, 1) in the group frame:
  // the group point (4, 3) is 2 m along Luna's x axis.
  const Eigen::Vector2d in_luna = GroupToRobotFrame(group, "Luna", {4.0, 3.0});
  CHECK(in_luna.x() == Approx(2.0));
  CHECK(in_luna.y() == Approx(0.0).margin(1e-12));
  const Eigen::Vector2d in_luna2 = GroupToRobotFrame(group, "Luna", {3.0, 1.0});
  CHECK(in_luna2.x() == Approx(0.0).margin(1e-12));
  CHECK(in_luna2.y() == Approx(1.0));
  // Jade's frame is the group's.
  CHECK((GroupToRobotFrame(group, "Jade", {4.0, 3.0}) - Eigen::Vector2d(4.0, 3.0)).norm() < 1e-12);
  // Round trip.
  const Eigen::Vector2d p(-1.3, 2.7);
  CHECK((RobotToGroupFrame(group, "Luna", GroupToRobotFrame(group, "Luna", p)) - p).norm() < 1e-12);
  CHECK_THROWS_AS(GroupToRobotFrame(group, "Mars", p), std::out_of_range);
}

TEST_CASE("group grids compose through the members' transforms", "[decide]") {
  // Two 1 m x 0.5 m free strips with a wall cell at their far end; the second is placed
  // rotated by 90 degrees at (2, 0), so it becomes a vertical strip.
  const OccupancyGrid a = testing::GridFromAscii({"..........", ".........#"}, 0.1);
  const OccupancyGrid b = testing::GridFromAscii({"..........", ".........#"}, 0.1);
  const OccupancyGrid out =
      ComposeGrids({{&a, Rigid2::Identity()}, {&b, Rigid2(2.0, 0.0, M_PI / 2)}}, 0.1);
  const auto value_at = [&](double x, double y) {
    const Eigen::Vector2i c = out.geometry.CellOf({x, y});
    return out.ValueOr(c.x(), c.y());
  };
  CHECK(value_at(0.55, 0.05) == kCellFree);
  CHECK(value_at(0.95, 0.05) == kCellOccupied);
  // b's wall cell (0.95, 0.05) lands at (2 - 0.05, 0.95).
  CHECK(value_at(1.95, 0.95) == kCellOccupied);
  CHECK(value_at(1.85, 0.45) == kCellFree);
  CHECK(value_at(1.5, 0.5) == kCellUnknown);
  // Occupied wins where the two disagree.
  const OccupancyGrid c = testing::GridFromAscii({"#"}, 0.1);
  const OccupancyGrid d = testing::GridFromAscii({"."}, 0.1);
  const OccupancyGrid both =
      ComposeGrids({{&d, Rigid2::Identity()}, {&c, Rigid2::Identity()}}, 0.1);
  const Eigen::Vector2i cell = both.geometry.CellOf({0.05, 0.05});
  CHECK(both.at(cell.x(), cell.y()) == kCellOccupied);
}

TEST_CASE("a trail clears the walls its robot's own map has free, not the ones it has") {
  GridGeometry g;
  g.width = 60;
  g.height = 20;
  g.resolution = 0.05;
  g.origin = Eigen::Vector2d(0.0, 0.0);
  // The group's map has a teammate's wall across y = 0.5 m at x = 1.0 m; the robot's own
  // map, whose frame is the group's shifted by 1 m in x, is free there but has a wall of its
  // own at x = 2.0 m in the group frame.
  OccupancyGrid group(g, kCellFree);
  for (int y = 0; y < g.height; ++y) {
    group.at(20, y) = kCellOccupied;
    group.at(40, y) = kCellOccupied;
  }
  GridGeometry own_g = g;
  own_g.origin = Eigen::Vector2d(-1.0, 0.0);
  OccupancyGrid own(own_g, kCellFree);
  for (int y = 0; y < g.height; ++y) own.at(40, y) = kCellOccupied;
  const Rigid2 own_to_group(1.0, 0.0, 0.0);
  // A trail along y = 0.5 m across both, in the robot's own frame.
  std::deque<Eigen::Vector2d> trail;
  for (double x = -0.5; x <= 1.5; x += 0.1) trail.emplace_back(x, 0.5);

  OccupancyGrid cleared = group;
  ClearTrail(trail, own_to_group, &own, 0.23, 50, &cleared);
  CHECK(cleared.at(20, 10) == kCellFree);      // on the trail, free in its own map
  CHECK(cleared.at(20, 0) == kCellOccupied);   // beyond the radius
  CHECK(cleared.at(40, 10) == kCellOccupied);  // its own map has this wall
  // Without its own map every wall on the trail goes; with no trail nothing changes.
  cleared = group;
  ClearTrail(trail, own_to_group, nullptr, 0.23, 50, &cleared);
  CHECK(cleared.at(40, 10) == kCellFree);
  cleared = group;
  ClearTrail({}, own_to_group, &own, 0.23, 50, &cleared);
  CHECK(cleared.cells == group.cells);
}

}  // namespace
}  // namespace mrslam::decide
