#include "nav/cost_map.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "tests/nav/test_grids.h"

namespace mrslam::nav {
namespace {

TEST_CASE("nav distance transform matches brute force exactly on random grids", "[nav]") {
  // Dense and sparse sources, so that many columns and rows have none.
  struct Case {
    int width, height;
    double density;
  };
  for (const Case& c : {Case{37, 23, 0.03}, Case{23, 41, 0.005}, Case{64, 3, 0.02}}) {
    std::mt19937_64 rng(7);
    std::bernoulli_distribution source(c.density);
    std::vector<uint8_t> is_source(c.width * c.height, 0);
    for (auto& s : is_source) s = source(rng) ? 1 : 0;
    is_source[5] = 1;
    const std::vector<float> d = SquaredDistanceTransform(is_source, c.width, c.height);
    for (int y = 0; y < c.height; ++y) {
      for (int x = 0; x < c.width; ++x) {
        double best = 1e18;
        for (int sy = 0; sy < c.height; ++sy) {
          for (int sx = 0; sx < c.width; ++sx) {
            if (is_source[sy * c.width + sx]) {
              best = std::min(best, double((x - sx) * (x - sx) + (y - sy) * (y - sy)));
            }
          }
        }
        REQUIRE(d[y * c.width + x] == static_cast<float>(best));
      }
    }
  }
}

TEST_CASE("nav distance transform without sources is huge everywhere", "[nav]") {
  const std::vector<float> d = SquaredDistanceTransform(std::vector<uint8_t>(12, 0), 4, 3);
  for (float v : d) CHECK(v > 1e10f);
}

TEST_CASE("nav inflation marks the robot's disc around an obstacle lethal", "[nav]") {
  // One occupied cell in the middle of a known free 41 x 41 grid at 5 cm.
  GridGeometry g;
  g.width = g.height = 41;
  g.resolution = 0.05;
  OccupancyGrid grid(g, kCellFree);
  grid.at(20, 20) = kCellOccupied;
  CostMapOptions options;  // radius 0.177, margin 0.08
  const CostMap map = BuildCostMap(grid, options);
  CHECK(map.IsLethal(20, 20));
  CHECK(map.IsLethal(23, 20));        // 0.15 m away: inside the robot's radius
  CHECK(map.IsLethal(20, 16));        // 0.20 m: radius plus half a cell
  CHECK_FALSE(map.IsLethal(25, 20));  // 0.25 m: outside the disc, inside the margin band
  CHECK(map.Cost(25, 20) == Approx(1.0 + options.inflated_cost));
  // The wall penalty fades with distance, then vanishes.
  CHECK(map.Cost(28, 20) < map.Cost(25, 20));
  CHECK(map.Cost(28, 20) > 1.0);
  CHECK(map.Cost(40, 40) == Approx(1.0));
  CHECK(map.Clearance(24, 20) == Approx(0.2).margin(1e-5));
}

TEST_CASE("nav inflation treats unknown cells as passable but costly, and scan points as walls",
          "[nav]") {
  GridGeometry g;
  g.width = g.height = 30;
  g.resolution = 0.05;
  OccupancyGrid grid(g, kCellUnknown);
  CostMapOptions options;
  CostMap map = BuildCostMap(grid, options);
  CHECK_FALSE(map.IsLethal(15, 15));
  CHECK(map.Cost(15, 15) == Approx(1.0 + options.unknown_cost));
  options.unknown_is_lethal = true;
  map = BuildCostMap(grid, options);
  CHECK(map.IsLethal(15, 15));

  OccupancyGrid free_grid(g, kCellFree);
  map = BuildCostMap(free_grid, CostMapOptions{}, {g.CellCenter(10, 10)});
  CHECK(map.IsLethal(10, 10));
  CHECK(map.IsLethal(12, 10));
  CHECK_FALSE(map.IsLethal(25, 25));
}

TEST_CASE("nav robot footprints are cleared from a map, walls beside them stay", "[nav]") {
  GridGeometry g;
  g.width = 40;
  g.height = 20;
  g.resolution = 0.05;
  g.origin = Eigen::Vector2d(-1.0, -0.5);
  OccupancyGrid grid(g, kCellFree);
  // Another robot's disc mapped as an obstacle around (0, 0), and a wall at x = 0.5 m.
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Eigen::Vector2d c = g.CellCenter(x, y);
      if (c.norm() < 0.18 || std::abs(c.x() - 0.5) < 0.03) grid.at(x, y) = kCellOccupied;
    }
  }
  grid.at(0, 0) = kCellUnknown;
  const OccupancyGrid cleared = FreeOccupiedNear(grid, {Eigen::Vector2d(0.0, 0.0)}, 0.23);
  int disc = 0, wall = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Eigen::Vector2d c = g.CellCenter(x, y);
      if (c.norm() < 0.18) disc += cleared.at(x, y) == kCellOccupied;
      if (std::abs(c.x() - 0.5) < 0.03) wall += cleared.at(x, y) != kCellOccupied;
    }
  }
  CHECK(disc == 0);
  CHECK(wall == 0);
  CHECK(cleared.at(0, 0) == kCellUnknown);  // unknown stays unknown
  CHECK(FreeOccupiedNear(grid, {}, 0.23).cells == grid.cells);
}

TEST_CASE("nav a cell filter keeps the occupied cells it does not let go", "[nav]") {
  GridGeometry g;
  g.width = g.height = 21;
  g.resolution = 0.05;
  OccupancyGrid grid(g, kCellOccupied);
  const Eigen::Vector2d centre = g.CellCenter(10, 10);
  const MayFreeCell left_of_centre = [](int x, int) { return x < 10; };
  FreeOccupiedNear(centre, 0.23, left_of_centre, &grid);
  int wrong = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const bool near = (g.CellCenter(x, y) - centre).norm() <= 0.23;
      wrong += (grid.at(x, y) == kCellFree) != (near && x < 10);
    }
  }
  CHECK(wrong == 0);
  CHECK(grid.at(9, 10) == kCellFree);
  CHECK(grid.at(10, 10) == kCellOccupied);
  // Without a filter the rest of the disc goes too.
  FreeOccupiedNear(centre, 0.23, nullptr, &grid);
  CHECK(grid.at(10, 10) == kCellFree);
  CHECK(grid.at(15, 10) == kCellOccupied);  // 0.25 m: beyond the radius
}

TEST_CASE("nav a grid grows with unknown cells to hold a point beyond it", "[nav]") {
  OccupancyGrid grid = testing::Room(20, 10, 0.05);  // 1 m x 0.5 m, origin (0, 0)
  const OccupancyGrid before = grid;
  CHECK_FALSE(GrowToContain({0.5, 0.25}, 0.0, &grid));
  CHECK(grid.cells == before.cells);

  REQUIRE(GrowToContain({-1.0, 2.0}, 0.5, &grid));
  // On the same lattice, the old cells where they were, the rest unknown.
  const Eigen::Vector2d shift = (grid.geometry.origin - before.geometry.origin) / 0.05;
  CHECK(shift.x() == Approx(std::round(shift.x())));
  CHECK(shift.y() == Approx(std::round(shift.y())));
  CHECK(grid.geometry.origin.x() <= -1.5 + 1e-9);
  CHECK(grid.geometry.origin.y() == Approx(0.0));
  const Eigen::Vector2i top = grid.geometry.CellOf({-1.0, 2.5 - 1e-6});
  CHECK(grid.geometry.Contains(top.x(), top.y()));
  int moved = 0, unknown_outside = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Eigen::Vector2i old = before.geometry.CellOf(grid.geometry.CellCenter(x, y));
      if (before.geometry.Contains(old.x(), old.y())) {
        moved += grid.at(x, y) != before.at(old.x(), old.y());
      } else {
        unknown_outside += grid.at(x, y) != kCellUnknown;
      }
    }
  }
  CHECK(moved == 0);
  CHECK(unknown_outside == 0);

  // A target absurdly far away, as a corrupt message could carry, leaves the grid as it is.
  const OccupancyGrid grown = grid;
  CHECK_FALSE(GrowToContain({1e12, -1e12}, 0.5, &grid));
  CHECK(grid.cells == grown.cells);
}

TEST_CASE("nav a grid grown into another is the grid grown in place", "[nav]") {
  const OccupancyGrid room = testing::Room(20, 10, 0.05);
  OccupancyGrid in_place = room;
  REQUIRE(GrowToContain({-1.0, 2.0}, 0.5, &in_place));
  OccupancyGrid out = testing::Room(3, 3, 0.05);  // old contents, to be replaced
  REQUIRE(GrowToContain(room, {-1.0, 2.0}, 0.5, &out));
  CHECK(out.geometry.origin == in_place.geometry.origin);
  CHECK(out.width() == in_place.width());
  CHECK(out.height() == in_place.height());
  CHECK(out.cells == in_place.cells);
  // Not grown, it is a plain copy.
  CHECK_FALSE(GrowToContain(room, {0.5, 0.25}, 0.0, &out));
  CHECK(out.geometry.origin == room.geometry.origin);
  CHECK(out.cells == room.cells);
}

}  // namespace
}  // namespace mrslam::nav
