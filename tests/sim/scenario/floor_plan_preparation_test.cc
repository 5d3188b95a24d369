#include "sim/scenario/floor_plan_preparation.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "tests/nav/test_grids.h"

namespace mrslam::sim {
namespace {

// A 6 m x 2 m corridor at 0.1 m with a room of 2 m x 2 m at its east end through a door, a
// speck of 2 cells in the corridor, and unknown cells in the room's corner.
OccupancyGrid CorridorAndRoom() {
  std::vector<std::string> rows(22, std::string(82, '.'));
  for (auto& row : rows) row.front() = row.back() = '#';
  rows.front() = rows.back() = std::string(82, '#');
  for (int r = 0; r < 22; ++r) rows[r][60] = '#';
  for (int r = 6; r < 16; ++r) rows[r][60] = '.';  // the door, 1 m
  rows[5][20] = rows[5][21] = '#';                 // the speck
  return mrslam::testing::GridFromAscii(rows, 0.1);
}

TEST_CASE("despeckling frees small wall blobs and keeps the walls") {
  OccupancyGrid plan = CorridorAndRoom();
  FloorPlanPreparation preparation;
  preparation.despeckle_cells = 3;
  const auto occupied = [](const OccupancyGrid& grid) {
    return std::count(grid.cells.begin(), grid.cells.end(), kCellOccupied);
  };
  const auto before = occupied(plan);
  PrepareFloorPlan(preparation, &plan);
  CHECK(occupied(plan) == before - 2);
  preparation.despeckle_cells = 0;
  OccupancyGrid untouched = CorridorAndRoom();
  PrepareFloorPlan(preparation, &untouched);
  CHECK(occupied(untouched) == before);
}

TEST_CASE("unknown cells become walls when asked") {
  OccupancyGrid plan = CorridorAndRoom();
  plan.at(70, 3) = kCellUnknown;
  FloorPlanPreparation preparation;
  preparation.unknown_as_wall = true;
  PrepareFloorPlan(preparation, &plan);
  CHECK(plan.at(70, 3) == kCellOccupied);
  CHECK(std::count(plan.cells.begin(), plan.cells.end(), kCellUnknown) == 0);
}

TEST_CASE("far-apart starts lie at the ends of the free space, in free space, deterministic") {
  const OccupancyGrid plan = CorridorAndRoom();
  const std::vector<Rigid2> two = FarApartStarts(plan, 2, 0.177, 0.1, true);
  REQUIRE(two.size() == 2);
  // One at the corridor's west end, one deep in the room: the path between them is long.
  const double west = std::min(two[0].x(), two[1].x());
  const double east = std::max(two[0].x(), two[1].x());
  CHECK(west < 1.0);
  CHECK(east > 6.5);
  const std::vector<Rigid2> three = FarApartStarts(plan, 3, 0.177, 0.1, true);
  REQUIRE(three.size() == 3);
  CHECK(three[0].translation() == two[0].translation());
  CHECK(three[1].translation() == two[1].translation());
  for (const Rigid2& s : three) {
    const Eigen::Vector2i c = plan.geometry.CellOf(s.translation());
    CHECK(plan.at(c.x(), c.y()) == kCellFree);
    for (const Rigid2& t : three) {
      if (&s != &t) CHECK((s.translation() - t.translation()).norm() > 1.5);
    }
  }
  // A plan with no room for the disc has no start.
  OccupancyGrid closet = mrslam::testing::GridFromAscii({"####", "#..#", "####"}, 0.1);
  CHECK(FarApartStarts(closet, 1, 0.177, 0.1, true).empty());
}

}  // namespace
}  // namespace mrslam::sim
