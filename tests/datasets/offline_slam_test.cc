#include "datasets/offline_slam.h"

#include <catch2/catch.hpp>

namespace mrslam {
namespace datasets {
namespace {

// A 4 x 4 m grid at 5 cm with one wall along row `row`.
OccupancyGrid WallGrid(int row) {
  GridGeometry geometry;
  geometry.width = 80;
  geometry.height = 80;
  OccupancyGrid grid(geometry, kCellFree);
  for (int x = 0; x < geometry.width; ++x) grid.at(x, row) = kCellOccupied;
  return grid;
}

TEST_CASE("wall agreement counts the map's walls near a reference wall") {
  const OccupancyGrid reference = WallGrid(40);
  CHECK(WallAgreement(WallGrid(40), Rigid2(), reference, 0.10) == 1.0);
  // Two cells off (centre 7.5 cm from the wall's edge) agrees; three (12.5 cm) does not.
  CHECK(WallAgreement(WallGrid(42), Rigid2(), reference, 0.10) == 1.0);
  CHECK(WallAgreement(WallGrid(43), Rigid2(), reference, 0.10) == 0.0);
  // The map frame is taken into the reference's: a map 15 cm too high, moved back, agrees.
  CHECK(WallAgreement(WallGrid(43), Rigid2(0.0, -0.15, 0.0), reference, 0.10) == 1.0);
  // Half the map's walls on the reference wall.
  OccupancyGrid half = WallGrid(40);
  for (int x = 0; x < 80; ++x) half.at(x, 60) = kCellOccupied;
  CHECK(WallAgreement(half, Rigid2(), reference, 0.10) == Approx(0.5));
}

}  // namespace
}  // namespace datasets
}  // namespace mrslam
