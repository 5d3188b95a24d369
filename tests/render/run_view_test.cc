// RunView: what a run says becomes a Scene in the world frame.
#include "render/run_view.h"

#include <catch2/catch.hpp>

#include "render/renderer.h"

namespace {

using mrslam::Rigid2;
using namespace mrslam::render;

RunView TwoRobots() {
  return RunView({{"Jade", Rigid2(1.0, 1.0, 0.0)}, {"Luna", Rigid2(5.0, 2.0, M_PI / 2)}});
}

bool Near(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() < 1e-9; }

TEST_CASE("robots start at their start poses in palette colours") {
  const RunView view = TwoRobots();
  const Scene scene = view.BuildScene(0.0);
  REQUIRE(scene.robots.size() == 2);
  CHECK(scene.robots[0].name == "Jade");
  CHECK(Near(scene.robots[1].pose.translation(), {5.0, 2.0}));
  CHECK(scene.robots[0].color.r == RobotPaletteColor(0).r);
  CHECK(scene.robots[1].color.g == RobotPaletteColor(1).g);
  CHECK(scene.merged_map == nullptr);
  REQUIRE(scene.header_lines.size() == 2);
  CHECK(scene.header_lines[0].find("t = 0.0 s") != std::string::npos);
  CHECK(scene.header_lines[0].find("Jade: waiting") != std::string::npos);
}

TEST_CASE("scans become world rays at the true pose and no-hit beams become misses") {
  RunView view = TwoRobots();
  view.SetTruePose("Luna", Rigid2(5.0, 2.0, M_PI / 2));
  // Beam 0 straight ahead (hits at 2 m), beam 1 to the left (no return: range_max + 1).
  view.SetScan("Luna", 0.0, M_PI / 2, 4.0, {2.0f, 5.0f, -1.0f});
  const Scene scene = view.BuildScene(1.0);
  const RobotView& luna = scene.robots[1];
  REQUIRE(luna.rays.size() == 2);  // the negative range is dropped
  CHECK(luna.rays[0].hit);
  CHECK(Near(luna.rays[0].end, {5.0, 4.0}));
  CHECK_FALSE(luna.rays[1].hit);
  CHECK(Near(luna.rays[1].end, {1.0, 2.0}));
}

TEST_CASE("a reading at range_max is a miss at range_max, or dropped without misses") {
  // Real logs mark "no return" with the range_max value itself (81.83 m in the Intel log).
  const std::vector<float> ranges = {2.0f, 81.83f, 90.0f};
  const double range_max = 81.83f;
  RunView view = TwoRobots();
  view.SetScan("Jade", 0.0, M_PI / 2, range_max, ranges);
  const RobotView jade = view.BuildScene(1.0).robots[0];
  REQUIRE(jade.rays.size() == 3);
  CHECK(jade.rays[0].hit);
  for (int i = 1; i < 3; ++i) {
    CHECK_FALSE(jade.rays[i].hit);
    CHECK((jade.rays[i].end - Eigen::Vector2d(1.0, 1.0)).norm() == Approx(range_max));
  }

  RunViewOptions options;
  options.draw_ray_misses = false;
  RunView hits_only({{"Jade", Rigid2(1.0, 1.0, 0.0)}}, options);
  hits_only.SetScan("Jade", 0.0, M_PI / 2, range_max, ranges);
  const RobotView only = hits_only.BuildScene(1.0).robots[0];
  REQUIRE(only.rays.size() == 1);
  CHECK(only.rays[0].hit);
  CHECK(Near(only.rays[0].end, {3.0, 1.0}));
}

TEST_CASE("trails grow only when the robot moves") {
  RunView view = TwoRobots();
  for (int i = 0; i < 100; ++i) view.SetTruePose("Jade", Rigid2(1.0 + 0.001 * i, 1.0, 0.0));
  view.SetTruePose("Jade", Rigid2(2.0, 1.0, 0.0));
  view.SetTruePose("Nobody", Rigid2(2.0, 1.0, 0.0));  // ignored
  const Scene scene = view.BuildScene(1.0);
  REQUIRE(scene.robots[0].trail.size() == 3);  // 1.0, 1.05 (after 50 steps), 2.0
  CHECK(Near(scene.robots[0].trail.back(), {2.0, 1.0}));
  CHECK(scene.robots[1].trail.empty());
}

TEST_CASE("paths and targets in a robot's map frame are drawn in the world") {
  RunView view = TwoRobots();
  view.SetPath("Luna", {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)});
  view.SetTarget("Luna", Eigen::Vector2d(2, 0));
  Scene scene = view.BuildScene(1.0);
  const RobotView& luna = scene.robots[1];
  REQUIRE(luna.path.size() == 2);
  CHECK(Near(luna.path[1], {5.0, 3.0}));  // Luna's map x axis points along world y
  CHECK(luna.has_target);
  CHECK(Near(luna.target, {5.0, 4.0}));
  view.ClearTarget("Luna");
  CHECK_FALSE(view.BuildScene(1.0).robots[1].has_target);
}

TEST_CASE("the merged map and group frontiers sit in the reference robot's frame") {
  RunView view = TwoRobots();
  mrslam::GridGeometry g;
  g.width = 4;
  g.height = 4;
  view.SetMergedMap(mrslam::OccupancyGrid(g, mrslam::kCellFree), "Jade_Luna");
  // Before any transform: the group's first robot by name.
  CHECK(Near(view.WorldFromMap("Jade_Luna").translation(), {1.0, 1.0}));
  // Luna is the reference (identity); Jade maps into Luna's frame.
  view.SetTransforms({{"Jade", "Jade_Luna", true, Rigid2(1.0, -4.0, -M_PI / 2)},
                      {"Luna", "Jade_Luna", true, Rigid2::Identity()}});
  const Rigid2 world = view.WorldFromMap("Jade_Luna");
  CHECK(Near(world.translation(), {5.0, 2.0}));
  CHECK(world.angle() == Approx(M_PI / 2));
  view.SetFrontiers("Jade_Luna", {Eigen::Vector2d(1.0, 0.0)}, {10}, 0.05, 3.0);
  view.SetFrontiers("Mars", {Eigen::Vector2d(0.0, 0.0)}, {10}, 0.05, 1.0);  // stale, unknown
  view.SetLeftFrontiers("Jade_Luna", {Eigen::Vector2d(0.0, 2.0)}, {4}, 0.05);
  const Scene scene = view.BuildScene(3.0);
  // A left frontier is placed like the live ones, and drawn at least the robot's size.
  REQUIRE(scene.left_frontiers.size() == 1);
  CHECK(Near(scene.left_frontiers[0].position, {3.0, 2.0}));
  CHECK(scene.left_frontiers[0].size_m == Approx(2 * 0.177));
  CHECK(scene.header_lines[0].find("2 live, 1 left") != std::string::npos);
  REQUIRE(scene.merged_map != nullptr);
  CHECK(scene.merged_map_revision == 1);
  CHECK(Near(scene.world_from_merged.translation(), {5.0, 2.0}));
  REQUIRE(scene.frontiers.size() == 2);
  CHECK(Near(scene.frontiers[0].position, {5.0, 3.0}));
  CHECK(scene.frontiers[0].size_m == Approx(0.25));
  CHECK(scene.header_lines[1].find("Jade+Luna") != std::string::npos);
  // A robot's own frontiers sit in its own map frame.
  CHECK(Near(view.WorldFromMap("Jade").translation(), {1.0, 1.0}));
}

TEST_CASE("the header reports states and merge attempts") {
  RunView view = TwoRobots();
  view.SetState("Jade", "operation");
  view.SetState("Luna", "pause");
  view.NoteMergeAttempt("Jade", "Luna", false, "low similarity");
  view.NoteMergeAttempt("Jade", "Luna", true, "");
  const std::vector<std::string> lines = view.HeaderLines(12.34);
  CHECK(lines[0] == "t = 12.3 s   Jade: operation   Luna: pause");
  CHECK(lines[1].find("attempts 2, accepted 1") != std::string::npos);
  CHECK(lines[1].find("last: Jade-Luna accepted") != std::string::npos);
  CHECK(lines[1].find("no group yet") != std::string::npos);
}

}  // namespace
