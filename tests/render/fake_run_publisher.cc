// render_fake_publisher SCENARIO --run-id=ID: stands in for merge, decide and nav in
// render_process_test, publishing (every 100 ms wall time, until SIGTERM) a merged map with
// its transforms, a merge attempt, frontiers, Jade's path and Luna's target at the world
// places of fake_run.h, converted into the frames the channels use.
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <mrslam/frontier_set_t.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/merge_attempt_t.hpp>
#include <mrslam/nav_target_t.hpp>
#include <mrslam/path2d_t.hpp>
#include <string>

#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "lcmio/node.h"
#include "sim/scenario/scenario.h"
#include "tests/render/fake_run.h"

int main(int argc, char** argv) {
  using namespace mrslam;
  if (argc != 3) {
    std::cerr << "usage: render_fake_publisher SCENARIO RUN_ID\n";
    return 2;
  }
  const sim::Scenario scenario = sim::LoadScenario(argv[1]);
  const int64_t run_id = std::atoll(argv[2]);
  Rigid2 jade_start, luna_start;
  for (const auto& r : scenario.robots) {
    if (r.name == "Jade") jade_start = r.start;
    if (r.name == "Luna") luna_start = r.start;
  }
  // Luna is the group's reference: the global frame is Luna's map frame.
  const Rigid2 global_from_world = luna_start.inverse();
  const Rigid2 jade_map_from_world = jade_start.inverse();
  lcm::LCM lcm(lcmio::ResolveLcmUrl(""));
  if (!lcm.good()) return 1;
  lcmio::InstallStopSignalHandlers();

  // The grid is axis-aligned in the global frame; its centre goes to kMergedCentre.
  GridGeometry g;
  g.width = 20;
  g.height = 20;
  g.resolution = 0.05;
  g.origin = global_from_world * render::fake_run::kMergedCentre - Eigen::Vector2d(0.5, 0.5);
  OccupancyGrid merged(g, kCellUnknown);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) merged.at(x, y) = x < 10 ? kCellFree : kCellOccupied;
  }
  const Rigid2 jade_to_global = global_from_world * jade_start;  // the true merge

  while (!lcmio::StopSignalReceived()) {
    occupancy_grid_t grid = lcmio::GridToMessage(merged, "Jade_Luna", "Luna_map", 0);
    grid.run_id = run_id;
    lcm.publish(lcmio::kMergedMapChannel, &grid);

    map_transform_set_t set{};
    set.run_id = run_id;
    set.global_frame = "Luna_map";
    for (const auto& [robot, t] : {std::pair<std::string, Rigid2>{"Jade", jade_to_global},
                                   std::pair<std::string, Rigid2>{"Luna", Rigid2::Identity()}}) {
      map_transform_t entry{};
      entry.run_id = run_id;
      entry.robot = robot;
      entry.group = "Jade_Luna";
      entry.valid = true;
      entry.x = t.x();
      entry.y = t.y();
      entry.theta = t.angle();
      set.transforms.push_back(entry);
    }
    set.num_transforms = static_cast<int32_t>(set.transforms.size());
    lcm.publish(lcmio::kMapTransformsChannel, &set);

    frontier_set_t frontiers{};
    frontiers.run_id = run_id;
    frontiers.map = "Jade_Luna";
    frontiers.frame = "Luna_map";
    const Eigen::Vector2d f = global_from_world * render::fake_run::kFrontier;
    frontiers.xs = {static_cast<float>(f.x())};
    frontiers.ys = {static_cast<float>(f.y())};
    frontiers.sizes = {render::fake_run::kFrontierCells};
    frontiers.num_frontiers = 1;
    const Eigen::Vector2d left = global_from_world * render::fake_run::kLeftFrontier;
    frontiers.left_xs = {static_cast<float>(left.x())};
    frontiers.left_ys = {static_cast<float>(left.y())};
    frontiers.left_sizes = {4};
    frontiers.left_reasons = {"too_narrow"};
    frontiers.num_left = 1;
    lcm.publish(lcmio::kFrontiersChannel, &frontiers);

    path2d_t path{};
    path.run_id = run_id;
    path.robot = "Jade";
    path.frame = "Jade_map";
    for (double dx : {-0.5, 0.0, 0.5}) {
      const Eigen::Vector2d p =
          jade_map_from_world * (render::fake_run::kJadePathMiddle + Eigen::Vector2d(dx, 0.0));
      path.xs.push_back(static_cast<float>(p.x()));
      path.ys.push_back(static_cast<float>(p.y()));
    }
    path.num_points = static_cast<int32_t>(path.xs.size());
    lcm.publish(lcmio::PathChannel("Jade"), &path);

    nav_target_t target{};
    target.run_id = run_id;
    target.robot = "Luna";
    target.target_id = 1;
    const Eigen::Vector2d t = global_from_world * render::fake_run::kLunaTarget;
    target.x = t.x();
    target.y = t.y();
    lcm.publish(lcmio::TargetChannel("Luna"), &target);

    merge_attempt_t attempt{};
    attempt.run_id = run_id;
    attempt.map_a = "Jade";
    attempt.map_b = "Luna";
    attempt.accepted = true;
    lcm.publish(lcmio::kMergeAttemptChannel, &attempt);
    usleep(100000);
  }
  return 0;
}
