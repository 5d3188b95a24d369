#include "slam/slam_processor.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "tests/slam/synthetic_world.h"

namespace mrslam {
namespace slam {
namespace {

using testing::PlanMotion;
using testing::SegmentWorld;

constexpr double kOdometryPeriod = 0.02;  // 50 Hz
constexpr int kOdometryPerScan = 5;       // scans at 10 Hz

struct RunResult {
  double max_error = 0.0;           // m, map-frame pose against truth, aligned at the start
  double max_angle_error = 0.0;     // rad
  double wall_fraction = 0.0;       // share of occupied cells within 1.5 cells of a true wall
  double mean_wall_distance = 0.0;  // m, from occupied cell centres to the nearest true wall
  size_t occupied = 0;
};

// Feeds a trajectory with drifting odometry (Stage-like slip on every increment) and noisy
// scans to a SlamProcessor.
// node_truth, when given, collects the true pose of each pose-graph node.
RunResult Run(const SegmentWorld& world, const std::vector<Rigid2>& truth, SlamProcessor* slam,
              double slip = 0.05, uint64_t seed = 1, std::vector<Rigid2>* node_truth = nullptr,
              double range_noise = 0.01, int odometry_per_scan = kOdometryPerScan) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  Rigid2 odometry = truth.front();
  RunResult result;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double time = i * kOdometryPeriod;
    if (i > 0) {
      const Rigid2 delta = truth[i - 1].inverse() * truth[i];
      const double d = delta.translation().norm();
      const double a = std::abs(delta.angle());
      // A systematic part (a wheel a bit larger) and a random part, both per distance.
      // One draw per statement (argument order is the compiler's), in GCC's order.
      const double angle_noise = unit(rng);
      const double y_noise = unit(rng);
      const double x_noise = unit(rng);
      const Rigid2 noisy(delta.x() * (1.0 + 0.3 * slip) + slip * d * x_noise,
                         delta.y() + slip * d * y_noise,
                         delta.angle() * (1.0 + slip) + slip * a * angle_noise);
      odometry = odometry * noisy;
    }
    slam->AddOdometry({time, odometry});
    if (i % odometry_per_scan != 0) continue;
    const int64_t nodes_before = slam->counters().nodes;
    slam->AddScan(world.Scan(truth[i], time, range_noise, &rng));
    if (node_truth && slam->counters().nodes > nodes_before) node_truth->push_back(truth[i]);
    const Rigid2 estimate = truth.front() * slam->pose().pose;
    result.max_error =
        std::max(result.max_error, (estimate.translation() - truth[i].translation()).norm());
    result.max_angle_error = std::max(
        result.max_angle_error, std::abs(NormalizeAngle(estimate.angle() - truth[i].angle())));
  }
  const OccupancyGrid grid = slam->Map();
  size_t near = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.at(x, y) != kCellOccupied) continue;
      ++result.occupied;
      const Eigen::Vector2d world_point = truth.front() * grid.geometry.CellCenter(x, y);
      const double distance = world.DistanceToNearestWall(world_point);
      result.mean_wall_distance += distance;
      if (distance <= 1.5 * grid.resolution()) ++near;
    }
  }
  result.wall_fraction = result.occupied ? static_cast<double>(near) / result.occupied : 0.0;
  if (result.occupied) result.mean_wall_distance /= static_cast<double>(result.occupied);
  return result;
}

TEST_CASE("the map frame is the robot's pose at its first scan", "[slam][processor]") {
  const SegmentWorld world = testing::MakeRoomWithFurniture();
  SlamProcessor slam;
  slam.AddOdometry({0.0, Rigid2(10.0, -4.0, 1.0)});
  CHECK(slam.AddScan(world.Scan(Rigid2(3.5, 3.0, 0.4), 0.0)) == ScanOutcome::kFirstScan);
  CHECK(slam.pose().pose.translation().norm() == 0.0);
  CHECK(slam.pose().pose.angle() == 0.0);
  // Odometry moves 0.35 m forward in its own frame; the pose moves 0.35 m along map x.
  const Rigid2 forward = Rigid2(10.0, -4.0, 1.0) * Rigid2(0.35, 0.0, 0.0);
  slam.AddOdometry({0.1, forward});
  CHECK(slam.AddScan(world.Scan(Rigid2(3.5, 3.0, 0.4) * Rigid2(0.35, 0.0, 0.0), 0.1)) ==
        ScanOutcome::kMatched);
  CHECK(slam.pose().pose.x() == Approx(0.35).margin(0.02));
  CHECK(slam.pose().pose.y() == Approx(0.0).margin(0.02));
  CHECK(slam.counters().map_updates == 2);  // beyond the default distance gate
}

TEST_CASE("degenerate scans are skipped, counted and leave the map alone", "[slam][processor]") {
  const SegmentWorld world = testing::MakeRoomWithFurniture();
  SlamProcessor slam;
  const Rigid2 start(3.5, 3.0, 0.0);
  slam.AddOdometry({0.0, Rigid2()});
  REQUIRE(slam.AddScan(world.Scan(start, 0.0)) == ScanOutcome::kFirstScan);
  const OccupancyGrid before = slam.Map();

  const LaserScan good = world.Scan(start, 0.1);
  std::vector<LaserScan> bad;
  LaserScan empty = good;
  empty.ranges.clear();
  bad.push_back(empty);
  LaserScan all_max = good;
  std::fill(all_max.ranges.begin(), all_max.ranges.end(), good.range_max + 1.0f);
  bad.push_back(all_max);
  LaserScan all_nan = good;
  std::fill(all_nan.ranges.begin(), all_nan.ranges.end(), std::nanf(""));
  bad.push_back(all_nan);
  LaserScan all_inf = good;
  std::fill(all_inf.ranges.begin(), all_inf.ranges.end(), std::numeric_limits<float>::infinity());
  bad.push_back(all_inf);
  LaserScan below_min = good;
  std::fill(below_min.ranges.begin(), below_min.ranges.end(), 0.001f);
  bad.push_back(below_min);
  LaserScan bad_angles = good;
  bad_angles.angle_increment = std::nanf("");
  bad.push_back(bad_angles);
  LaserScan bad_limits = good;
  bad_limits.range_max = -1.0f;
  bad.push_back(bad_limits);

  double time = 0.1;
  for (LaserScan& scan : bad) {
    // The robot moves 0.2 m between these scans: enough to trigger a map update.
    time += 0.1;
    scan.time = time;
    slam.AddOdometry({time, Rigid2(0.2 * (time - 0.1) / 0.1, 0.0, 0.0)});
    CHECK(slam.AddScan(scan) == ScanOutcome::kDegenerate);
  }
  CHECK(slam.counters().degenerate == static_cast<int64_t>(bad.size()));
  CHECK(slam.counters().map_updates == 1);
  const OccupancyGrid after = slam.Map();
  CHECK(after.cells == before.cells);
  // The pose followed odometry meanwhile.
  CHECK(slam.pose().pose.x() == Approx(0.2 * bad.size()).margin(1e-6));

  // Scattered NaNs in a good scan are ignored beam by beam.
  LaserScan some_nan = world.Scan(start * Rigid2(0.2 * bad.size(), 0.0, 0.0), time + 0.1);
  for (size_t i = 0; i < some_nan.ranges.size(); i += 3) some_nan.ranges[i] = std::nanf("");
  slam.AddOdometry({time + 0.1, Rigid2(0.2 * bad.size(), 0.0, 0.0)});
  CHECK(slam.AddScan(some_nan) == ScanOutcome::kMatched);
  CHECK(slam.counters().degenerate == static_cast<int64_t>(bad.size()));
  CHECK(slam.pose().pose.x() == Approx(0.2 * bad.size()).margin(0.03));
}

TEST_CASE("rotating in place at 1 rad/s does not smear the map", "[slam][processor]") {
  const SegmentWorld world = testing::MakeRoomWithFurniture();
  const Rigid2 start(3.5, 3.0, 0.0);
  // Two full turns at 1 rad/s, one each way, with 5% (plus random) heading slip.
  std::vector<Rigid2> truth{start};
  for (int i = 1; i <= static_cast<int>(2 * M_PI / kOdometryPeriod); ++i) {
    truth.emplace_back(start.translation(), i * kOdometryPeriod);
  }
  const size_t forward = truth.size();
  for (size_t i = 1; i < forward; ++i) truth.push_back(truth[forward - 1 - i]);
  SlamProcessor slam;
  const RunResult result = Run(world, truth, &slam, 0.05);
  INFO("max error " << result.max_error << " m, " << result.max_angle_error << " rad, "
                    << result.wall_fraction * 100 << "% of " << result.occupied
                    << " occupied cells on walls");
  // Within one cell (the grid quantises walls), and walls stay sharp.
  CHECK(result.max_error < 0.05);
  CHECK(result.max_angle_error < 1.0 * M_PI / 180.0);
  CHECK(result.wall_fraction > 0.97);
  CHECK(result.occupied > 300);
  // Heading-only gating: a turn of 0.1 rad per scan passes the 0.15 rad gate every other scan.
  // (126 scans in all.)
  CHECK(slam.counters().map_updates > 50);
  CHECK(slam.counters().map_updates < 80);
  CHECK(slam.counters().rejected_matches == 0);
}

// One pass through the two rooms, into the second and back.
std::vector<Rigid2> ThroughTwoRooms() {
  return PlanMotion(
      Rigid2(1.0, 0.8, 0.0),
      {{5.0, 0.8}, {5.0, 2.5}, {8.5, 2.5}, {8.5, 4.0}, {7.0, 4.2}, {6.5, 2.5}, {3.0, 2.5}}, 0.5,
      1.0);
}

TEST_CASE("driving through two rooms with drifting odometry stays accurate", "[slam][processor]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  const std::vector<Rigid2> truth = ThroughTwoRooms();
  SlamProcessor slam;
  const RunResult result = Run(world, truth, &slam, 0.05);
  INFO("max error " << result.max_error << " m, " << result.max_angle_error << " rad, "
                    << result.wall_fraction * 100 << "% of " << result.occupied
                    << " occupied cells on walls");
  CHECK(result.max_error < 0.06);
  CHECK(result.max_angle_error < 2.0 * M_PI / 180.0);
  CHECK(result.wall_fraction > 0.95);
  CHECK(slam.counters().rejected_matches == 0);
  CHECK(slam.counters().degenerate == 0);
}

TEST_CASE("line smoothing puts the map's walls closer to the true walls", "[slam][processor]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  const std::vector<Rigid2> truth = ThroughTwoRooms();
  // A noisy laser (4 cm at every range), which the smoother is told of.
  constexpr double kRangeNoise = 0.04;
  SlamOptions options;
  options.line_smoother.range_noise_constant = kRangeNoise;
  options.line_smoother.range_noise_fraction = 0.0;
  SlamProcessor smoothed(options);
  const RunResult with = Run(world, truth, &smoothed, 0.05, 1, nullptr, kRangeNoise);
  options.line_smoother.enabled = false;
  SlamProcessor raw(options);
  const RunResult without = Run(world, truth, &raw, 0.05, 1, nullptr, kRangeNoise);
  INFO("occupied cells' mean distance to the walls: "
       << with.mean_wall_distance * 100 << " cm smoothed, " << without.mean_wall_distance * 100
       << " cm raw");
  CHECK(smoothed.counters().smoothed_beams > smoothed.counters().scans * 200);
  CHECK(raw.counters().smoothed_beams == 0);
  CHECK(with.mean_wall_distance < 0.8 * without.mean_wall_distance);
  CHECK(with.max_error < 0.06);
  CHECK(with.wall_fraction > 0.9);
}

// Two laps of the two rooms: the second lap revisits what the first mapped.
std::vector<Rigid2> TwoLaps() {
  const std::vector<Eigen::Vector2d> lap = {{5.0, 0.8}, {5.0, 2.5}, {8.5, 2.5}, {8.5, 4.2},
                                            {3.0, 4.2}, {1.0, 3.0}, {1.0, 0.8}};
  std::vector<Eigen::Vector2d> waypoints = lap;
  waypoints.insert(waypoints.end(), lap.begin(), lap.end());
  return PlanMotion(Rigid2(1.0, 0.8, 0.0), waypoints, 0.5, 1.0);
}

SlamOptions LoopClosingOptions() {
  SlamOptions options;
  options.loop_closure.min_node_gap = 40;  // a lap is about 80 nodes
  options.rebuild_min_translation = 0.0;   // rebuild after every closure, to test the rebuild
  options.rebuild_min_angle = 0.0;
  return options;
}

TEST_CASE("loop closure on a second lap: closures, a rebuilt map that matches the floor plan",
          "[slam][processor][loop_closure]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  SlamProcessor slam(LoopClosingOptions());
  const RunResult result = Run(world, TwoLaps(), &slam, 0.05);
  INFO("max error " << result.max_error << " m, " << result.max_angle_error << " rad, "
                    << result.wall_fraction * 100 << "% of " << result.occupied
                    << " occupied cells on walls; " << slam.counters().loop_closures
                    << " closures of " << slam.counters().loop_searches << " searches, "
                    << slam.counters().map_rebuilds << " rebuilds");
  CHECK(slam.counters().nodes == slam.counters().map_updates);
  CHECK(slam.pose_graph().num_nodes() == slam.counters().nodes);
  CHECK(slam.counters().loop_closures > 5);
  CHECK(slam.counters().map_rebuilds > 0);
  CHECK(slam.counters().map_rebuilds <= slam.counters().loop_closures);
  // The map origin stays the first scan's pose through every optimisation.
  CHECK(slam.pose_graph().pose(0).translation() == Eigen::Vector2d::Zero());
  CHECK(slam.pose_graph().pose(0).angle() == 0.0);
  // The map, rebuilt from the optimised nodes, is on the true walls, and so is the pose.
  CHECK(result.wall_fraction > 0.95);
  CHECK(result.occupied > 300);
  CHECK(result.max_error < 0.06);
  CHECK(result.max_angle_error < 2.0 * M_PI / 180.0);

  SlamOptions off = LoopClosingOptions();
  off.loop_closure.enabled = false;
  SlamProcessor without(off);
  Run(world, TwoLaps(), &without, 0.05);
  CHECK(without.counters().nodes == 0);
  CHECK(without.counters().loop_searches == 0);
  CHECK(without.pose_graph().num_nodes() == 0);
}

TEST_CASE("scans far apart: the loop search scales its node gap and windows to their spacing",
          "[slam][processor][loop_closure]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  // A scan every 1.8 s at 0.5 m/s: 0.9 m apart, as in the corrected real logs, so that each
  // scan is a node and the two laps make fewer nodes than the default gap of 60.
  constexpr int kSparse = 90;
  SlamProcessor adapted{SlamOptions()};
  const RunResult result = Run(world, TwoLaps(), &adapted, 0.05, 1, nullptr, 0.01, kSparse);
  INFO("max error " << result.max_error << " m; " << adapted.counters().nodes << " nodes, "
                    << adapted.counters().loop_closures << " closures of "
                    << adapted.counters().loop_searches << " searches");
  REQUIRE(adapted.counters().nodes < SlamOptions().loop_closure.min_node_gap);
  CHECK(adapted.counters().loop_closures > 0);
  CHECK(result.max_error < 0.1);

  SlamOptions fixed;
  fixed.adapt_to_scan_spacing = false;
  SlamProcessor unadapted(fixed);
  Run(world, TwoLaps(), &unadapted, 0.05, 1, nullptr, 0.01, kSparse);
  CHECK(unadapted.counters().nodes == adapted.counters().nodes);
  CHECK(unadapted.counters().loop_searches == 0);
}

TEST_CASE("local constraints tie each node to older scans near it, close to the truth",
          "[slam][processor][local_constraints]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  SlamProcessor slam;
  std::vector<Rigid2> node_truth;
  const RunResult result = Run(world, TwoLaps(), &slam, 0.05, 2, &node_truth);
  REQUIRE(static_cast<int>(node_truth.size()) == slam.pose_graph().num_nodes());
  INFO(slam.counters().local_constraints << " local constraints of "
                                         << slam.counters().local_matches << " matches, "
                                         << slam.counters().nodes << " nodes");
  CHECK(slam.counters().local_constraints > 2 * slam.counters().nodes);
  CHECK(slam.counters().local_constraints <=
        slam.counters().nodes * slam.options().local_constraints.max_per_node);
  // Each scan-to-scan constraint measures the true relative pose of its two nodes.
  std::vector<double> angle_errors, translation_errors;
  const int consecutive_gap = 1;
  for (const PoseConstraint& c : slam.pose_graph().constraints()) {
    if (!c.robust || c.to - c.from <= consecutive_gap) continue;
    const Rigid2 error = (node_truth[c.from].inverse() * node_truth[c.to]).inverse() * c.relative;
    angle_errors.push_back(std::abs(error.angle()));
    translation_errors.push_back(error.translation().norm());
  }
  REQUIRE(angle_errors.size() > 100);
  std::sort(angle_errors.begin(), angle_errors.end());
  std::sort(translation_errors.begin(), translation_errors.end());
  CHECK(angle_errors[angle_errors.size() / 2] < 0.003);
  CHECK(translation_errors[translation_errors.size() / 2] < 0.01);
  CHECK(angle_errors[angle_errors.size() * 9 / 10] < 0.01);
  // The published pose carries the graph's corrections and stays on the truth.
  CHECK(result.max_error < 0.06);
  CHECK(result.max_angle_error < 2.0 * M_PI / 180.0);
  CHECK(result.wall_fraction > 0.95);

  SlamOptions off;
  off.local_constraints.enabled = false;
  SlamProcessor without(off);
  Run(world, TwoLaps(), &without, 0.05, 2);
  CHECK(without.counters().local_matches == 0);
  CHECK(without.counters().local_constraints == 0);
}

TEST_CASE("wall landmarks: each wall is one line, seen by many nodes, on the true wall",
          "[slam][processor][line_landmarks]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  const std::vector<Rigid2> truth = TwoLaps();
  SlamProcessor slam;
  std::vector<Rigid2> node_truth;
  const RunResult result = Run(world, truth, &slam, 0.05, 2, &node_truth);
  const PoseGraph& graph = slam.pose_graph();
  REQUIRE(static_cast<int>(node_truth.size()) == graph.num_nodes());
  INFO(graph.num_lines() << " lines, " << graph.line_observations().size() << " observations, "
                         << graph.num_nodes() << " nodes");
  CHECK(slam.counters().lines == graph.num_lines());
  CHECK(slam.counters().line_observations ==
        static_cast<int64_t>(graph.line_observations().size()));
  CHECK(graph.num_lines() > 5);
  // Two laps of two rooms: the walls are seen again and again, not started anew each time.
  CHECK(graph.line_observations().size() > 8 * static_cast<size_t>(graph.num_lines()));
  // Each line against what its observers saw: from a node's true pose, the estimated line
  // (in the world) lies where the node's own fit put the wall, to within the fits' noise.
  std::vector<double> distances, angles;
  for (const LineObservation& o : graph.line_observations()) {
    const GraphLine& line = graph.line(o.line);
    const double world_phi = line.phi + truth.front().angle();
    const Eigen::Vector2d normal(std::cos(world_phi), std::sin(world_phi));
    const double world_c = line.c + normal.dot(truth.front().translation());
    const Rigid2& node = node_truth[o.node];
    distances.push_back(std::abs(world_c - normal.dot(node.translation()) - o.c));
    angles.push_back(std::abs(NormalizeAngle(world_phi - node.angle() - o.phi)));
  }
  REQUIRE(distances.size() > 100);
  std::sort(distances.begin(), distances.end());
  std::sort(angles.begin(), angles.end());
  CHECK(distances[distances.size() / 2] < 0.005);
  CHECK(distances[distances.size() * 9 / 10] < 0.02);
  CHECK(angles[angles.size() / 2] < 0.003);
  CHECK(result.max_error < 0.06);
  CHECK(result.wall_fraction > 0.95);

  SlamOptions off;
  off.line_landmarks.enabled = false;
  SlamProcessor without(off);
  Run(world, truth, &without, 0.05, 2);
  CHECK(without.counters().lines == 0);
  CHECK(without.pose_graph().num_lines() == 0);
  CHECK(without.pose_graph().line_observations().empty());
}

TEST_CASE("a node tied to one older than the window optimises the whole graph",
          "[slam][processor][loop_closure]") {
  // Two small rooms: every node's local constraints and walls reach nodes of the first
  // minutes, so no optimisation may stop at the window, and the run is the whole graph's.
  const SegmentWorld world = testing::MakeTwoRooms();
  SlamOptions options = LoopClosingOptions();
  SlamProcessor whole(options);
  const RunResult whole_result = Run(world, TwoLaps(), &whole, 0.05, 1);
  options.optimization_window_nodes = 8;
  options.full_optimization_interval = 1000;
  SlamProcessor windowed(options);
  const RunResult windowed_result = Run(world, TwoLaps(), &windowed, 0.05, 1);
  REQUIRE(windowed.pose_graph().num_nodes() == whole.pose_graph().num_nodes());
  for (int i = 0; i < whole.pose_graph().num_nodes(); ++i) {
    CHECK(windowed.pose_graph().pose(i).translation() == whole.pose_graph().pose(i).translation());
  }
  CHECK(windowed_result.max_error == whole_result.max_error);
  CHECK(windowed.counters().map_rebuilds == whole.counters().map_rebuilds);
}

TEST_CASE("loop closure is deterministic: the same input gives the same poses and map",
          "[slam][processor][loop_closure]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  const std::vector<Rigid2> truth = TwoLaps();
  SlamProcessor a(LoopClosingOptions()), b(LoopClosingOptions());
  Run(world, truth, &a, 0.05, 4);
  Run(world, truth, &b, 0.05, 4);
  REQUIRE(a.counters().loop_closures > 0);
  CHECK(a.counters().loop_closures == b.counters().loop_closures);
  CHECK(a.counters().map_rebuilds == b.counters().map_rebuilds);
  CHECK(a.pose().pose.translation() == b.pose().pose.translation());
  CHECK(a.pose().pose.angle() == b.pose().pose.angle());
  REQUIRE(a.pose_graph().num_nodes() == b.pose_graph().num_nodes());
  for (int i = 0; i < a.pose_graph().num_nodes(); ++i) {
    CHECK(a.pose_graph().pose(i).translation() == b.pose_graph().pose(i).translation());
  }
  CHECK(a.Map().cells == b.Map().cells);
}

TEST_CASE("online calibration recovers a systematic odometry scale", "[slam][processor]") {
  const SegmentWorld world = testing::MakeTwoRooms();
  const std::vector<Rigid2> truth = ThroughTwoRooms();
  // Run() scales odometry by 1 + 0.3 slip in translation and 1 + slip in rotation.
  const double slip = 0.1;
  SlamOptions on;
  on.calibrate_odometry = true;
  SlamProcessor calibrated(on);
  const RunResult with = Run(world, truth, &calibrated, slip);
  INFO("scales " << calibrated.odometry_scale().transpose() << ", max error " << with.max_error
                 << " m, " << with.max_angle_error << " rad");
  CHECK(calibrated.odometry_scale().x() == Approx(1.0 / (1.0 + 0.3 * slip)).margin(0.01));
  CHECK(calibrated.odometry_scale().y() == Approx(1.0 / (1.0 + slip)).margin(0.01));
  CHECK(with.max_error < 0.06);

  CHECK(SlamOptions().calibrate_odometry);  // on by default
  SlamOptions off;
  off.calibrate_odometry = false;
  SlamProcessor uncalibrated(off);
  Run(world, truth, &uncalibrated, slip);
  CHECK(uncalibrated.odometry_scale() == Eigen::Vector2d::Ones());

  SlamOptions bad;
  bad.calibration_prior_rad = 0.0;
  CHECK_THROWS_AS(SlamProcessor(bad), std::invalid_argument);
}

TEST_CASE("map updates are gated on distance and angle moved", "[slam][processor]") {
  const SegmentWorld world = testing::MakeRoomWithFurniture();
  SlamOptions options;
  options.map_update_distance = 0.3;
  options.map_update_angle = 0.15;
  SlamProcessor slam(options);
  const Rigid2 start(2.0, 3.0, 0.0);
  // 0.1 m per scan along x: an update every third (or, as matched poses fall a hair short
  // of 0.3 m, fourth) scan.
  for (int i = 0; i <= 30; ++i) {
    slam.AddOdometry({0.1 * i, Rigid2(0.1 * i, 0.0, 0.0)});
    slam.AddScan(world.Scan(start * Rigid2(0.1 * i, 0.0, 0.0), 0.1 * i));
  }
  CHECK(slam.counters().map_updates >= 8);
  CHECK(slam.counters().map_updates <= 11);
  // Standing still: no update at all.
  const int64_t before = slam.counters().map_updates;
  for (int i = 31; i <= 50; ++i) {
    slam.AddOdometry({0.1 * i, Rigid2(3.0, 0.0, 0.0)});
    slam.AddScan(world.Scan(start * Rigid2(3.0, 0.0, 0.0), 0.1 * i));
  }
  CHECK(slam.counters().map_updates == before);
}

TEST_CASE("scans before any odometry are still matched", "[slam][processor]") {
  const SegmentWorld world = testing::MakeRoomWithFurniture();
  SlamProcessor slam;
  CHECK(slam.AddScan(world.Scan(Rigid2(3.5, 3.0, 0.0), 0.0)) == ScanOutcome::kFirstScan);
  CHECK(slam.AddScan(world.Scan(Rigid2(3.55, 3.0, 0.02), 0.1)) == ScanOutcome::kMatched);
  CHECK(slam.counters().without_odometry == 2);
  CHECK(slam.pose().pose.x() == Approx(0.05).margin(0.035));
  CHECK(slam.pose().pose.angle() == Approx(0.02).margin(0.005));
}

TEST_CASE("options out of range are refused", "[slam][processor]") {
  CHECK_NOTHROW(SlamProcessor(SlamOptions()));
  SlamOptions levels;
  levels.map.num_levels = 2;
  CHECK_THROWS_AS(SlamProcessor(levels), std::invalid_argument);
  SlamOptions iterations;
  iterations.pose_graph.max_iterations = 0;
  CHECK_THROWS_AS(SlamProcessor(iterations), std::invalid_argument);
  SlamOptions step;
  step.pose_graph.min_translation_step = std::nan("");
  CHECK_THROWS_AS(SlamProcessor(step), std::invalid_argument);
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
