#include "launcher/laser_coverage.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "launcher/run_evaluator.h"

namespace mrslam::launcher {
namespace {

GridGeometry Plan() {  // 4 m x 3 m at 0.05 m
  GridGeometry g;
  g.width = 80;
  g.height = 60;
  g.resolution = 0.05;
  return g;
}

bool SeenAt(const LaserCoverage& seen, double x, double y) {
  const Eigen::Vector2i c = seen.geometry().CellOf(Eigen::Vector2d(x, y));
  return seen.Seen(seen.geometry().Index(c.x(), c.y()));
}

TEST_CASE("laser coverage: a beam sees the cells up to its return, from the true pose") {
  LaserCoverage seen(Plan());
  // One beam along +y from (1, 0.5), the robot facing +x: a return at 1 m.
  seen.AddScan(Rigid2(Eigen::Vector2d(1.0, 0.5), 0.0), M_PI / 2, 0.0, 5.6, {1.0f});
  CHECK(SeenAt(seen, 1.0, 0.6));
  CHECK(SeenAt(seen, 1.0, 1.49));
  CHECK_FALSE(SeenAt(seen, 1.0, 1.6));
  CHECK_FALSE(SeenAt(seen, 1.5, 0.5));
}

TEST_CASE("laser coverage: a beam without a return sees up to the range limit, no further") {
  LaserCoverage seen(Plan());
  const float no_return = 2.0f + 1.0f;  // range_max + 1, as the simulator sends it
  const float nan = std::numeric_limits<float>::quiet_NaN();
  seen.AddScan(Rigid2(Eigen::Vector2d(0.5, 1.0), 0.0), 0.0, M_PI / 2, 2.0, {no_return, nan});
  CHECK(SeenAt(seen, 2.45, 1.0));
  CHECK_FALSE(SeenAt(seen, 2.6, 1.0));
  CHECK_FALSE(SeenAt(seen, 0.5, 1.5));  // the NaN beam
  // A beam leaving the plan stops at its edge.
  seen.AddScan(Rigid2(Eigen::Vector2d(3.9, 1.0), 0.0), 0.0, 0.0, 5.6, {5.0f});
  CHECK(SeenAt(seen, 3.95, 1.0));
}

TEST_CASE("evaluator: the seen share counts what the lasers saw of the reachable area") {
  GridGeometry g = Plan();
  OccupancyGrid room(g, kCellFree);
  for (int x = 0; x < 80; ++x) room.at(x, 0) = room.at(x, 59) = kCellOccupied;
  for (int y = 0; y < 60; ++y) room.at(0, y) = room.at(79, y) = kCellOccupied;
  RunEvaluator evaluator(room, {Eigen::Vector2d(2.0, 1.5)});
  LaserCoverage seen(g);
  CHECK(evaluator.SeenShare(seen) == 0.0);
  // A full turn of beams, 0.5 degrees apart, from the middle, each returning at a wall.
  std::vector<float> ranges;
  for (int k = 0; k < 720; ++k) {
    const double a = k * M_PI / 360.0;
    const double to_x = std::abs(std::cos(a)) > 1e-9 ? 1.95 / std::abs(std::cos(a)) : 1e9;
    const double to_y = std::abs(std::sin(a)) > 1e-9 ? 1.45 / std::abs(std::sin(a)) : 1e9;
    ranges.push_back(static_cast<float>(std::min(to_x, to_y)));
  }
  seen.AddScan(Rigid2(Eigen::Vector2d(2.0, 1.5), 0.0), 0.0, M_PI / 360.0, 5.6, ranges);
  CHECK(evaluator.SeenShare(seen) > 0.98);
}

}  // namespace
}  // namespace mrslam::launcher
