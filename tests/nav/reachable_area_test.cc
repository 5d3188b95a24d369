#include "nav/reachable_area.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "tests/nav/test_grids.h"

namespace mrslam::nav {
namespace {

// Two rooms at 5 cm: the robot's room on the left, and beyond a wall at x = 40 a room it
// cannot enter, through a gap of 0.25 m (narrower than the robot's 0.354 m). A wall stub in
// the right room, 0.5 m above the gap, hides the part of the room above it from the gap,
// though free space joins them round the stub's end.
OccupancyGrid RoomBehindNarrowGap() {
  std::vector<std::string> rows(60, std::string(100, '.'));
  for (auto& row : rows) row.front() = row.back() = row[40] = '#';
  rows.front() = rows.back() = std::string(100, '#');
  for (int r = 28; r < 33; ++r) rows[r][40] = '.';  // the gap, rows 28..32
  for (int x = 40; x < 70; ++x) rows[18][x] = '#';  // the stub, 0.5 m above the gap
  return mrslam::testing::GridFromAscii(rows, 0.05);
}

TEST_CASE("the reachable area is what the robot can reach or see from there", "[nav]") {
  const OccupancyGrid plan = RoomBehindNarrowGap();
  const auto counts = [&](const std::vector<uint8_t>& mask, int x, int row) {
    return mask[plan.geometry.Index(x, plan.height() - 1 - row)] != 0;
  };
  const std::vector<uint8_t> mask = ReachableFreeArea(plan, 0.177, {{1.0, 1.5}}, 1.5);
  CHECK(counts(mask, 20, 30));       // the robot's room
  CHECK(counts(mask, 1, 1));         // its corner: the disc cannot go there, the laser sees it
  CHECK_FALSE(counts(mask, 40, 0));  // walls never count
  CHECK(counts(mask, 41, 30));       // the gap and what shows through it
  CHECK(counts(mask, 55, 30));
  CHECK_FALSE(counts(mask, 80, 30));  // farther through the gap than the rim
  CHECK_FALSE(counts(mask, 45, 10));  // round the stub's corner: seen from nowhere reachable
  CHECK_FALSE(counts(mask, 42, 50));  // just beyond the wall, out of the gap's line of sight
  // With a wider rim, more of the room behind the gap shows through it, never the corner.
  const std::vector<uint8_t> wide = ReachableFreeArea(plan, 0.177, {{1.0, 1.5}}, 4.0);
  CHECK(counts(wide, 80, 30));
  CHECK_FALSE(counts(wide, 45, 10));
  CHECK_FALSE(counts(wide, 42, 50));
}

TEST_CASE("a start boxed in closer than the disc's clearance still reaches the room", "[nav]") {
  // A 0.4 m pocket (cells y 16..23) between two boxes from x = 0.7 m to 1.2 m, a desk at its
  // end: no cell of it keeps the disc's clearance, but the robot parked in it can leave.
  OccupancyGrid plan = mrslam::testing::Room(80, 60, 0.05);
  for (int x = 14; x < 24; ++x) {
    for (int y = 1; y < 16; ++y) plan.at(x, y) = kCellOccupied;
    for (int y = 24; y < 31; ++y) plan.at(x, y) = kCellOccupied;
  }
  for (int x = 24; x < 32; ++x) {
    for (int y = 11; y < 29; ++y) plan.at(x, y) = kCellOccupied;
  }
  const auto counts = [&](const std::vector<uint8_t>& mask, const Eigen::Vector2d& p) {
    const Eigen::Vector2i c = plan.geometry.CellOf(p);
    return mask[plan.geometry.Index(c.x(), c.y())] != 0;
  };
  const Eigen::Vector2d start(0.98, 1.0), far_corner(3.5, 2.5);
  CHECK(counts(ReachableFreeArea(plan, 0.177, {start}, 1.5), far_corner));
  CHECK_FALSE(counts(ReachableFreeArea(plan, 0.177, {start}, 1.5, 0.0), far_corner));
}

}  // namespace
}  // namespace mrslam::nav
