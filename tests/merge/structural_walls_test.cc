#include "merge/structural_walls.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "merge/classified_grid.h"

namespace mrslam {
namespace merge {
namespace {

// A free 200 x 200 room with one straight wall 4 m long at `angle`, and a 4 x 4 cell box
// (a piece of furniture) far from it.
OccupancyGrid RoomWithWallAndBox(double angle) {
  GridGeometry geometry;
  geometry.width = 200;
  geometry.height = 200;
  geometry.resolution = 0.05;
  OccupancyGrid grid(geometry);
  for (int8_t& v : grid.cells) v = kCellFree;
  for (int k = -40; k <= 40; ++k) {
    const int x = static_cast<int>(std::lround(60 + k * std::cos(angle)));
    const int y = static_cast<int>(std::lround(60 + k * std::sin(angle)));
    grid.at(x, y) = kCellOccupied;
  }
  for (int y = 150; y < 154; ++y) {
    for (int x = 150; x < 154; ++x) grid.at(x, y) = kCellOccupied;
  }
  return grid;
}

void WallList(const ClassifiedGrid& g, std::vector<float>* wx, std::vector<float>* wy) {
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (g.At(x, y) != kClassOccupied) continue;
      wx->push_back(static_cast<float>(x));
      wy->push_back(static_cast<float>(y));
    }
  }
}

TEST_CASE("structural walls keep a straight wall at any angle and drop a small box") {
  const double angle_deg = GENERATE(0.0, 30.0, 45.0, 90.0, 123.0);
  const ClassifiedGrid grid = ClassifyGrid(RoomWithWallAndBox(angle_deg * M_PI / 180.0));
  std::vector<float> wx, wy;
  WallList(grid, &wx, &wy);
  // The wall's middle 3 m are far enough from its ends to be kept, every cell of them.
  const auto count = [&](int* box, int* middle) {
    *box = *middle = 0;
    for (size_t i = 0; i < wx.size(); ++i) {
      if (wx[i] >= 140 && wy[i] >= 140) ++*box;
      if (std::hypot(wx[i] - 60.0, wy[i] - 60.0) <= 30.0) ++*middle;
    }
  };
  int box_before, middle_before, box, middle;
  count(&box_before, &middle_before);
  StructuralWalls().Filter(grid, &wx, &wy);
  count(&box, &middle);
  INFO("angle " << angle_deg << ": kept " << middle << " of the middle's " << middle_before);
  REQUIRE(box_before == 16);
  CHECK(box == 0);
  CHECK(middle == middle_before);
}

TEST_CASE("structural walls drop a filled blob of clutter") {
  GridGeometry geometry;
  geometry.width = 100;
  geometry.height = 100;
  geometry.resolution = 0.05;
  OccupancyGrid grid(geometry);
  for (int8_t& v : grid.cells) v = kCellFree;
  // A filled 12 x 12 blob: no direction dominates its scatter.
  for (int y = 40; y < 52; ++y) {
    for (int x = 40; x < 52; ++x) grid.at(x, y) = kCellOccupied;
  }
  const ClassifiedGrid classified = ClassifyGrid(grid);
  std::vector<float> wx, wy;
  WallList(classified, &wx, &wy);
  StructuralWalls().Filter(classified, &wx, &wy);
  CHECK(wx.empty());
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
