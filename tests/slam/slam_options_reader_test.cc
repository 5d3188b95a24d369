#include "slam/slam_options_reader.h"

#include <catch2/catch.hpp>
#include <string>

#include "tests/section_reader_test_util.h"

namespace mrslam {
namespace slam {
namespace {

SlamOptions Read(const std::string& yaml) {
  return testing::ReadSectionText("slam", yaml, ReadSlamOptions);
}

std::string ErrorOf(const std::string& yaml) {
  return testing::SectionErrorText("slam", yaml, ReadSlamOptions);
}

TEST_CASE("slam options: an empty section gives the defaults") {
  const SlamOptions read = Read("{}");
  const SlamOptions defaults;
  CHECK(read.map.resolution == defaults.map.resolution);
  CHECK(read.map.log_odds.hit_probability == defaults.map.log_odds.hit_probability);
  CHECK(read.map_update_distance == defaults.map_update_distance);
  CHECK(read.calibrate_odometry == defaults.calibrate_odometry);
  CHECK(read.line_smoother.enabled == defaults.line_smoother.enabled);
  CHECK(read.loop_closure.min_node_gap == defaults.loop_closure.min_node_gap);
  CHECK(read.local_constraints.matcher.fit_returns_to_lines ==
        defaults.local_constraints.matcher.fit_returns_to_lines);
  CHECK(read.pose_graph.max_iterations == defaults.pose_graph.max_iterations);
  CHECK(read.rebuild_urgent_angle == defaults.rebuild_urgent_angle);
  CHECK(read.optimization_window_nodes == defaults.optimization_window_nodes);
  CHECK(read.full_optimization_interval == defaults.full_optimization_interval);
}

TEST_CASE("slam options: nested structs are nested mappings") {
  const SlamOptions o = Read(
      "{map: {num_levels: 4, log_odds: {hit_probability: 0.8}}, matcher: {finest_iterations: 7},"
      " loop_closure: {min_node_gap: 30, search_radius: 3.5, linear_growth_per_metre: 0.02},"
      " pose_graph: {robust_scale: 3, line_weights_per_iteration: false},"
      " local_constraints: {max_per_node: 2, matcher: {min_overlap: 0.5}},"
      " line_landmarks: {min_points: 20}, line_smoother: {end_guard: 3},"
      " max_insert_range: 8, rebuild_min_node_interval: 4, calibrate_odometry: false,"
      " optimization_window_nodes: 0, full_optimization_interval: 7,"
      " adapt_to_scan_spacing: false}");
  CHECK(o.map.num_levels == 4);
  CHECK(o.map.log_odds.hit_probability == 0.8);
  CHECK(o.matcher.finest_iterations == 7);
  CHECK(o.loop_closure.enabled);
  CHECK(o.loop_closure.min_node_gap == 30);
  CHECK(o.loop_closure.search_radius == 3.5);
  CHECK(o.loop_closure.linear_growth_per_metre == 0.02);
  CHECK(o.pose_graph.robust_scale == 3.0);
  CHECK_FALSE(o.pose_graph.line_weights_per_iteration);
  CHECK(o.local_constraints.max_per_node == 2);
  CHECK(o.local_constraints.matcher.min_overlap == 0.5);
  CHECK(o.line_landmarks.min_points == 20);
  CHECK(o.line_smoother.end_guard == 3);
  CHECK(o.max_insert_range == 8.0);
  CHECK(o.rebuild_min_node_interval == 4);
  CHECK_FALSE(o.calibrate_odometry);
  CHECK(o.optimization_window_nodes == 0);
  CHECK(o.full_optimization_interval == 7);
  CHECK_FALSE(o.adapt_to_scan_spacing);
}

TEST_CASE("slam options: the first format's shorthands still work") {
  const SlamOptions o = Read(
      "{resolution: 0.1, update_distance: 0.5, update_angle: 0.2, loop_closure: false,"
      " line_smoothing: false, wall_landmarks: false}");
  CHECK(o.map.resolution == 0.1);
  CHECK(o.map_update_distance == 0.5);
  CHECK(o.map_update_angle == 0.2);
  CHECK_FALSE(o.loop_closure.enabled);
  CHECK_FALSE(o.line_smoother.enabled);
  CHECK_FALSE(o.line_landmarks.enabled);
}

TEST_CASE("slam options: typos, wrong types and refused values name the file and key") {
  const auto names = [](const std::string& yaml, const std::string& key) {
    const std::string e = ErrorOf(yaml);
    INFO(yaml << " -> " << e);
    CHECK(e.find("s.yaml: key '" + key + "'") != std::string::npos);
  };
  names("{map: {resolutoin: 0.1}}", "slam.map.resolutoin");
  names("{local_constraints: {matcher: {huber: 1}}}", "slam.local_constraints.matcher.huber");
  names("{loop_closure: {enabeld: false}}", "slam.loop_closure.enabeld");
  names("{loop_closure: maybe}", "slam.loop_closure");
  names("{map: {num_levels: 2}}", "slam.map.num_levels");
  names("{map: {log_odds: {miss_probability: 0.6}}}", "slam.map.log_odds.miss_probability");
  names("{calibration_max_scale: 0.9}", "slam.calibration_max_scale");
  names("{max_correction_angle: -1}", "slam.max_correction_angle");
  names("{min_valid_returns: many}", "slam.min_valid_returns");
  names("{resolution: 0.1, map: {resolution: 0.1}}", "slam.resolution");
  names("{update_angle: 0.1, map_update_angle: 0.1}", "slam.update_angle");
  names("{full_optimization_interval: 0}", "slam.full_optimization_interval");
  names("{optimization_window_nodes: -1}", "slam.optimization_window_nodes");
}

TEST_CASE("slam options: a key the caller read first is not a typo") {
  Section section("s.yaml", "slam", YAML::Load("{map_period: 2, resolution: 0.1}"));
  double map_period = 1.0;
  section.OptionalPositive("map_period", &map_period, "s");
  CHECK(ReadSlamOptions(section).map.resolution == 0.1);
  CHECK(map_period == 2.0);
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
