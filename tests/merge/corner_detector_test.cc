#include "merge/corner_detector.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "merge/classified_grid.h"

namespace mrslam {
namespace merge {
namespace {

// A free rectangular room [x0, x1] x [y0, y1] walled by one-cell walls, unknown outside.
OccupancyGrid Room(int x0, int y0, int x1, int y1) {
  GridGeometry g;
  g.width = 100;
  g.height = 80;
  OccupancyGrid grid(g, kCellUnknown);
  for (int y = y0 - 1; y <= y1 + 1; ++y) {
    for (int x = x0 - 1; x <= x1 + 1; ++x) {
      const bool wall = x == x0 - 1 || x == x1 + 1 || y == y0 - 1 || y == y1 + 1;
      grid.at(x, y) = wall ? kCellOccupied : kCellFree;
    }
  }
  return grid;
}

TEST_CASE("corner detector finds the four corners of a room, opening into it") {
  const OccupancyGrid room = Room(20, 15, 70, 60);
  const std::vector<Corner> corners =
      CornerDetector(CornerDetectorOptions()).Detect(ClassifyGrid(room));
  REQUIRE(corners.size() == 4);
  const double cx = 45.0, cy = 37.5;
  const int apex[4][2] = {{19, 14}, {71, 14}, {19, 61}, {71, 61}};
  for (const auto& a : apex) {
    bool found = false;
    for (const Corner& c : corners) {
      if (std::hypot(c.x - a[0], c.y - a[1]) > 3.0) continue;
      found = true;
      // Opens towards the room's inside, along the diagonal.
      const double to_centre = std::atan2(cy - a[1], cx - a[0]);
      const double diff = std::fabs(NormalizeAngle(c.orientation - to_centre));
      CHECK(diff < 25.0 * M_PI / 180.0);
      // Quantised to 22.5 degrees.
      const double steps = c.orientation / (22.5 * M_PI / 180.0);
      CHECK(std::fabs(steps - std::round(steps)) < 1e-4);
    }
    CHECK(found);
  }
}

TEST_CASE("corner detector keeps continuous orientations when asked") {
  CornerDetectorOptions options;
  options.orientation_step_deg = 0.0;
  const std::vector<Corner> corners =
      CornerDetector(options).Detect(ClassifyGrid(Room(20, 15, 70, 60)));
  REQUIRE(corners.size() == 4);
  for (const Corner& c : corners) {
    // The bisector of a right angle between axis-aligned walls is a diagonal.
    const double q = std::fmod(std::fabs(c.orientation), M_PI / 2.0);
    CHECK(std::fabs(q - M_PI / 4.0) < 0.2);
  }
}

TEST_CASE("corner detector finds nothing on straight walls, free or unknown grids") {
  GridGeometry g;
  g.width = 60;
  g.height = 40;
  OccupancyGrid corridor(g, kCellFree);
  for (int x = 0; x < 60; ++x) {
    corridor.at(x, 10) = kCellOccupied;
    corridor.at(x, 30) = kCellOccupied;
  }
  const CornerDetector detector{CornerDetectorOptions()};
  CHECK(detector.Detect(ClassifyGrid(corridor)).empty());
  CHECK(detector.Detect(ClassifyGrid(OccupancyGrid(g, kCellFree))).empty());
  CHECK(detector.Detect(ClassifyGrid(OccupancyGrid(g, kCellUnknown))).empty());
  CHECK(detector.Detect(ClassifyGrid(OccupancyGrid())).empty());
}

TEST_CASE("corner detector finds nothing in a blob whose rings have no gap, whatever the options") {
  GridGeometry g;
  g.width = 60;
  g.height = 40;
  OccupancyGrid blob(g, kCellOccupied);
  blob.at(30, 20) = kCellFree;  // so that its neighbours are tested, with full rings around them
  CornerDetectorOptions wide_walls;
  wide_walls.ring_samples = 16;
  wide_walls.max_arc_samples = 8;  // two walls may cover the whole ring
  CHECK(CornerDetector(wide_walls).Detect(ClassifyGrid(blob)).empty());
  CHECK(CornerDetector(CornerDetectorOptions()).Detect(ClassifyGrid(blob)).empty());
}

TEST_CASE("corner detector caps the number of corners by support") {
  CornerDetectorOptions options;
  options.max_corners = 2;
  const std::vector<Corner> corners =
      CornerDetector(options).Detect(ClassifyGrid(Room(20, 15, 70, 60)));
  CHECK(corners.size() == 2);
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
