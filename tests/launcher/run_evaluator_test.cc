#include "launcher/run_evaluator.h"

#include <catch2/catch.hpp>

namespace mrslam::launcher {
namespace {

// A 4 m x 3 m room (0.05 m cells) with a closed wall, and a sealed closet nobody can reach.
OccupancyGrid Room() {
  GridGeometry g;
  g.width = 80;
  g.height = 60;
  g.resolution = 0.05;
  OccupancyGrid grid(g, kCellFree);
  for (int x = 0; x < 80; ++x) grid.at(x, 0) = grid.at(x, 59) = kCellOccupied;
  for (int y = 0; y < 60; ++y) grid.at(0, y) = grid.at(79, y) = grid.at(60, y) = kCellOccupied;
  return grid;
}

TEST_CASE("evaluator: coverage counts the reachable free area only") {
  const OccupancyGrid room = Room();
  RunEvaluator evaluator(room, {Eigen::Vector2d(1.0, 1.0)});
  CHECK(evaluator.reachable_cells() == 59 * 58);  // the closet beyond x = 60 is sealed off
  // The floor plan itself, placed where it is, knows everything.
  CHECK(evaluator.Coverage({{&room, Rigid2()}}) == Approx(1.0));
  // A map of the left half only.
  OccupancyGrid left = room;
  for (int y = 0; y < 60; ++y) {
    for (int x = 30; x < 80; ++x) left.at(x, y) = kCellUnknown;
  }
  CHECK(evaluator.Coverage({{&left, Rigid2()}}) == Approx(29.0 / 59.0).margin(0.01));
  CHECK(evaluator.Coverage({}) == 0.0);
}

TEST_CASE(
    "evaluator: a room behind a gap narrower than the robot counts only in the older "
    "figure") {
  OccupancyGrid plan = Room();
  for (int y = 20; y < 25; ++y) plan.at(60, y) = kCellFree;  // a 0.25 m gap into the closet
  RunEvaluator evaluator(plan, {Eigen::Vector2d(1.0, 1.0)});
  // The closet is 18 x 58 free cells: free space joins it, the 0.354 m disc cannot pass,
  // and the laser sees into it through the gap within the 1.5 m rim only.
  CHECK(evaluator.connected_free_cells() == 59 * 58 + 5 + 18 * 58);
  CHECK(evaluator.reachable_cells() > 59 * 58);
  CHECK(evaluator.reachable_cells() < 59 * 58 + 5 + 18 * 58);
  // A map that knows the left room and the gap, and nothing of the closet.
  OccupancyGrid left = plan;
  for (int y = 0; y < 60; ++y) {
    for (int x = 61; x < 80; ++x) left.at(x, y) = kCellUnknown;
  }
  const double old_figure = evaluator.ConnectedFreeCoverage({{&left, Rigid2()}});
  const double new_figure = evaluator.Coverage({{&left, Rigid2()}});
  CHECK(old_figure == Approx((59.0 * 58 + 5) / (59.0 * 58 + 5 + 18 * 58)));
  CHECK(new_figure > old_figure);
  CHECK(evaluator.Coverage({{&plan, Rigid2()}}) == Approx(1.0));
  CHECK(evaluator.ConnectedFreeCoverage({{&plan, Rigid2()}}) == Approx(1.0));
}

TEST_CASE("evaluator: the reachable area no map knows is listed as regions, largest first") {
  const OccupancyGrid room = Room();
  RunEvaluator evaluator(room, {Eigen::Vector2d(1.0, 1.0)});
  // A map that knows the room but two blocks of it: 20 x 10 cells and 4 x 5 cells.
  OccupancyGrid map = room;
  for (int y = 10; y < 20; ++y) {
    for (int x = 30; x < 50; ++x) map.at(x, y) = kCellUnknown;
  }
  for (int y = 40; y < 45; ++y) {
    for (int x = 5; x < 9; ++x) map.at(x, y) = kCellUnknown;
  }
  // Unknown cells beyond the sealed closet's wall are not reachable, so they are no region.
  for (int y = 1; y < 59; ++y) map.at(70, y) = kCellUnknown;
  const std::vector<MissedRegion> regions = evaluator.MissedRegions({{&map, Rigid2()}});
  REQUIRE(regions.size() == 2);
  CHECK(regions[0].area_m2 == Approx(200 * 0.0025));
  CHECK(regions[0].centroid.x() == Approx(2.0));
  CHECK(regions[0].centroid.y() == Approx(0.75));
  CHECK(regions[0].min_corner.x() == Approx(1.5));
  CHECK(regions[0].max_corner.y() == Approx(1.0));
  CHECK(regions[1].area_m2 == Approx(20 * 0.0025));
  CHECK(evaluator.MissedRegions({{&room, Rigid2()}}).empty());
  // The image is the plan north up: the big block's cells are red, the walls black.
  const cv::Mat image = evaluator.CoverageImage({{&map, Rigid2()}});
  REQUIRE(image.rows == 60);
  REQUIRE(image.cols == 80);
  CHECK(image.at<cv::Vec3b>(59 - 15, 40) == cv::Vec3b(40, 40, 230));
  CHECK(image.at<cv::Vec3b>(59 - 30, 20) == cv::Vec3b(170, 225, 170));
  CHECK(image.at<cv::Vec3b>(59 - 30, 60) == cv::Vec3b(0, 0, 0));
  CHECK(image.at<cv::Vec3b>(59 - 30, 70) == cv::Vec3b(255, 255, 255));
}

TEST_CASE("evaluator: a reference map's unknown cells are neither walls nor area to know") {
  // A log run's reference map: the room's right third, up to the closet's wall, was never
  // seen.
  OccupancyGrid seen = Room();
  for (int y = 1; y < 59; ++y) {
    for (int x = 40; x < 60; ++x) seen.at(x, y) = kCellUnknown;
  }
  RunEvaluatorOptions simulated;
  simulated.unknown_is_wall = false;  // the simulator would drive through them
  RunEvaluatorOptions reference = simulated;
  reference.unknown_is_unseen = true;
  const RunEvaluator as_free(seen, {Eigen::Vector2d(1.0, 1.0)}, simulated);
  const RunEvaluator as_unseen(seen, {Eigen::Vector2d(1.0, 1.0)}, reference);
  CHECK(as_free.reachable_cells() == 59 * 58);  // the whole room, up to the closet
  CHECK(as_unseen.reachable_cells() <= 39 * 58);
  // The map of the seen part knows all of the reachable area.
  CHECK(as_unseen.Coverage({{&seen, Rigid2()}}) == Approx(1.0));
  CHECK(as_free.Coverage({{&seen, Rigid2()}}) < 0.7);
  // The unseen cells stay no walls for the reconstruction error: a wall drawn among them is
  // as far from the nearest true wall (the closet's, x = 60) either way.
  OccupancyGrid drawn(seen.geometry, kCellUnknown);
  drawn.at(50, 30) = kCellOccupied;
  const double error = as_unseen.ReconstructionError({{&drawn, Rigid2()}});
  CHECK(error == Approx(as_free.ReconstructionError({{&drawn, Rigid2()}})));
}

TEST_CASE("evaluator: a map's overlap with the others is the reachable area both know") {
  const OccupancyGrid room = Room();
  RunEvaluator evaluator(room, {Eigen::Vector2d(1.0, 1.0)});
  // Columns [0, 40) and [20, 80) of the room: they share the reachable cells of columns
  // 20-39, 20 x 58 cells of 0.0025 m^2.
  OccupancyGrid left = room, right = room, far = room;
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      if (x >= 40) left.at(x, y) = kCellUnknown;
      if (x < 20) right.at(x, y) = kCellUnknown;
      far.at(x, y) = kCellUnknown;
    }
  }
  far.at(70, 30) = kCellFree;  // in the sealed closet: known, but not reachable
  const std::vector<double> overlap =
      evaluator.OverlapWithOthers({{&left, Rigid2()}, {&right, Rigid2()}, {&far, Rigid2()}});
  REQUIRE(overlap.size() == 3);
  CHECK(overlap[0] == Approx(20 * 58 * 0.0025));
  CHECK(overlap[1] == Approx(20 * 58 * 0.0025));
  CHECK(overlap[2] == 0.0);
  // Placed elsewhere in the world, the same left map shares nothing with the right one.
  CHECK(evaluator.OverlapWithOthers({{&left, Rigid2(10.0, 0.0, 0.0)}, {&right, Rigid2()}})[1] ==
        0.0);
  CHECK(evaluator.OverlapWithOthers({{&left, Rigid2()}})[0] == 0.0);
}

TEST_CASE("evaluator: maps are placed through their transform into the world") {
  const OccupancyGrid room = Room();
  RunEvaluator evaluator(room, {Eigen::Vector2d(1.0, 1.0)});
  // The same room in a robot's frame, rotated by 90 degrees and shifted.
  const Rigid2 map_to_world(2.0, -1.0, M_PI / 2);
  OccupancyGrid rotated;
  rotated.geometry = room.geometry;
  rotated.geometry.width = 60;
  rotated.geometry.height = 80;
  rotated.geometry.origin = Eigen::Vector2d(1.0, -2.0);  // the room lands in x [1, 4], y [-2, 2]
  rotated.cells.assign(60 * 80, kCellUnknown);
  const Rigid2 world_to_map = map_to_world.inverse();
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      const Eigen::Vector2i c =
          rotated.geometry.CellOf(world_to_map * room.geometry.CellCenter(x, y));
      if (rotated.geometry.Contains(c.x(), c.y())) rotated.at(c.x(), c.y()) = room.at(x, y);
    }
  }
  CHECK(evaluator.Coverage({{&rotated, map_to_world}}) > 0.99);
  CHECK(evaluator.Coverage({{&rotated, Rigid2()}}) < 0.5);
  CHECK(evaluator.ReconstructionError({{&rotated, map_to_world}}) == Approx(0.0).margin(0.01));
}

TEST_CASE("evaluator: reconstruction error is the mean distance of walls to true walls") {
  const OccupancyGrid room = Room();
  RunEvaluator evaluator(room, {Eigen::Vector2d(1.0, 1.0)});
  CHECK(evaluator.ReconstructionError({{&room, Rigid2()}}) == Approx(0.0));
  // Shifted by 0.1 m along y: horizontal walls land 2 cells off, vertical ones on walls.
  const double error = evaluator.ReconstructionError({{&room, Rigid2(0.0, 0.1, 0.0)}});
  CHECK(error > 0.02);
  CHECK(error < 0.1);
  OccupancyGrid empty = room;
  for (auto& c : empty.cells) c = kCellFree;
  CHECK(evaluator.ReconstructionError({{&empty, Rigid2()}}) == -1.0);
}

TEST_CASE("evaluator: placement errors are measured against the true start poses") {
  const std::vector<Rigid2> starts = {Rigid2(1.0, 1.0, 0.0), Rigid2(5.0, 2.0, M_PI / 2),
                                      Rigid2(3.0, 4.0, M_PI)};
  // The true transforms: robot i's map frame into robot 0's (the global frame).
  std::vector<Rigid2> to_global;
  for (const Rigid2& s : starts) to_global.push_back(starts[0].inverse() * s);
  const auto exact = ComputePlacementErrors(starts, to_global, {true, true, true});
  for (const auto& e : exact) {
    CHECK(e.distance_m == Approx(0.0).margin(1e-9));
    CHECK(e.angle_deg == Approx(0.0).margin(1e-9));
  }
  // Robot 2 placed 0.3 m off along global x and turned by 10 degrees about its own origin.
  std::vector<Rigid2> wrong = to_global;
  wrong[2] = Rigid2(0.3, 0.0, 0.0) * to_global[2] * Rigid2(0.0, 0.0, 10.0 * M_PI / 180.0);
  const auto errors = ComputePlacementErrors(starts, wrong, {true, true, true});
  CHECK(errors[1].distance_m == Approx(0.0).margin(1e-9));
  CHECK(errors[2].distance_m == Approx(0.3));
  CHECK(errors[2].angle_deg == Approx(10.0));
  // The first merged robot is the reference; robots outside the global map get no error.
  const auto partial = ComputePlacementErrors(starts, to_global, {false, true, true});
  CHECK(partial[0].distance_m < 0);
  CHECK(partial[1].distance_m == Approx(0.0).margin(1e-9));
  CHECK(partial[2].distance_m == Approx(0.0).margin(1e-9));
  const auto none = ComputePlacementErrors(starts, to_global, {false, false, false});
  for (const auto& e : none) CHECK(e.distance_m < 0);
}

}  // namespace
}  // namespace mrslam::launcher
