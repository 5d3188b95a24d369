#include "decide/frontier_viewpoint.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "decide/frontier_finder.h"
#include "nav/cost_map.h"
#include "tests/nav/test_grids.h"

namespace mrslam::decide {
namespace {

// 5 cm cells: a 1.2 m x 1.2 m room (x 1..24) whose east wall (x 25) has a 0.1 m gap at
// y 10..11, far too narrow for the 0.177 m disc. Behind it a passage runs east to unknown
// space at x 31 (`straight`), or turns north after two cells to unknown space at y 24.
OccupancyGrid PocketBehindGap(bool straight) {
  const int width = 40, height = 26;
  std::vector<std::string> rows(height, std::string(width, '#'));
  const auto set = [&](int x, int y, char c) { rows[height - 1 - y][x] = c; };
  for (int y = 1; y <= 24; ++y) {
    for (int x = 1; x <= 24; ++x) set(x, y, '.');
  }
  for (int y = 10; y <= 11; ++y) set(25, y, '.');
  if (straight) {
    for (int y = 9; y <= 12; ++y) {
      for (int x = 26; x <= 30; ++x) set(x, y, '.');
      for (int x = 31; x < width; ++x) set(x, y, '?');
    }
  } else {
    for (int y = 10; y <= 11; ++y) {
      for (int x = 26; x <= 28; ++x) set(x, y, '.');
    }
    for (int y = 12; y <= 23; ++y) {
      for (int x = 27; x <= 28; ++x) set(x, y, '.');
    }
    for (int x = 27; x <= 28; ++x) set(x, 24, '?');
  }
  return testing::GridFromAscii(rows, 0.05);
}

struct Setup {
  OccupancyGrid grid;
  std::vector<uint8_t> reached;
  Frontier narrow;
};

// The robot at (0.3 m, 0.5 m): the pocket's frontier is found through free cells only, not
// by the disc.
Setup Build(bool straight) {
  Setup s;
  s.grid = PocketBehindGap(straight);
  const nav::CostMap cost_map = nav::BuildCostMap(s.grid, nav::CostMapOptions());
  const std::vector<Eigen::Vector2d> seeds = {{0.3, 0.5}};
  FrontierOptions options;
  options.min_size_m = 0.1;
  REQUIRE(FindFrontiers(s.grid, seeds, options, &cost_map, &s.reached).empty());
  const std::vector<Frontier> all = FindFrontiers(s.grid, seeds, options);
  REQUIRE(all.size() == 1);
  s.narrow = all.front();
  return s;
}

TEST_CASE("viewpoint: a frontier behind a gap narrower than the disc is seen from the room",
          "[decide]") {
  const Setup s = Build(true);
  const std::optional<Eigen::Vector2i> view = FindViewpoint(s.grid, s.reached, s.narrow);
  REQUIRE(view);
  const int index = static_cast<int>(s.grid.geometry.Index(view->x(), view->y()));
  CHECK(s.reached[index] == 1);
  CHECK(view->x() < 25);  // in the room, where the disc goes
  CHECK(view->y() >= 8);  // level with the gap, in sight of the passage's end
  CHECK(view->y() <= 13);
  double nearest = 1e9;
  for (const Eigen::Vector2i& c : s.narrow.cells) {
    nearest = std::min(nearest, 0.05 * (c - *view).cast<double>().norm());
  }
  CHECK(nearest <= 1.5);
  // Of the reached cells in sight, the one nearest the frontier: the disc's edge at the gap.
  CHECK(view->x() >= 18);
}

TEST_CASE("viewpoint: none out of sight round a corner or beyond the range", "[decide]") {
  const Setup bend = Build(false);
  CHECK_FALSE(FindViewpoint(bend.grid, bend.reached, bend.narrow));
  const Setup straight = Build(true);
  ViewpointOptions short_range;
  short_range.range_m = 0.2;
  CHECK_FALSE(FindViewpoint(straight.grid, straight.reached, straight.narrow, short_range));
  CHECK_FALSE(FindViewpoint(straight.grid, {}, straight.narrow));  // no reached cells
}

}  // namespace
}  // namespace mrslam::decide
