#include "datasets/offline_slam.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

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

TEST_CASE("the best rigid fit takes a trajectory onto its reference") {
  std::vector<Rigid2> reference, estimate;
  const Rigid2 error(0.4, -1.2, 0.03);  // what the estimate is off by, as a whole
  for (int i = 0; i < 20; ++i) {
    const Rigid2 pose(0.5 * i, std::sin(0.3 * i), 0.1 * i);
    reference.push_back(pose);
    estimate.push_back(error.inverse() * pose);
  }
  const Rigid2 fit = BestRigidFit(estimate, reference);
  CHECK(fit.x() == Approx(error.x()).margin(1e-9));
  CHECK(fit.y() == Approx(error.y()).margin(1e-9));
  CHECK(fit.angle() == Approx(error.angle()).margin(1e-9));
  // Noise on the estimate only scatters it: the fit stays near.
  estimate[3] = Rigid2(estimate[3].x() + 0.05, estimate[3].y(), estimate[3].angle());
  CHECK(BestRigidFit(estimate, reference).angle() == Approx(error.angle()).margin(0.01));
  // Under two poses there is no rotation to fit.
  CHECK(BestRigidFit({estimate[0]}, {reference[0]}).translation().norm() == 0.0);
}

}  // namespace
}  // namespace datasets
}  // namespace mrslam
