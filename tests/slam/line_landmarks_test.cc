#include "slam/line_landmarks.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

#include "slam/pose_graph.h"
#include "slam/scan_line_smoother.h"
#include "tests/slam/synthetic_world.h"

namespace mrslam {
namespace slam {
namespace {

// How a node at `pose` sees the map-frame line n . p = c (n at angle phi), as a piece of
// `length` m around the foot of the node's perpendicular.
LineSegment SeenFrom(const Rigid2& pose, double phi, double c, double length = 2.0) {
  LineSegment segment;
  segment.phi = NormalizeAngle(phi - pose.angle());
  segment.c = c - std::cos(phi) * pose.x() - std::sin(phi) * pose.y();
  const Eigen::Vector2d normal(std::cos(segment.phi), std::sin(segment.phi));
  const Eigen::Vector2d along(-normal.y(), normal.x());
  segment.first = segment.c * normal - 0.5 * length * along;
  segment.last = segment.c * normal + 0.5 * length * along;
  segment.points = 200;
  segment.information = Eigen::Vector2d(1e5, 1e4).asDiagonal();
  return segment;
}

TEST_CASE("line observations pin down the poses of nodes that see the same walls",
          "[slam][line_landmarks]") {
  const std::vector<Rigid2> truth = {Rigid2(), Rigid2(1.0, 0.5, 0.1), Rigid2(-0.5, 1.0, -0.2)};
  struct Wall {
    double phi, c;
  };
  const std::vector<Wall> walls = {{0.0, 3.0}, {M_PI / 2.0, 2.0}, {M_PI, 2.0}};
  PoseGraph graph;
  graph.AddNode(truth[0]);
  graph.AddNode(truth[1] * Rigid2(0.1, -0.1, 0.05));
  graph.AddNode(truth[2] * Rigid2(-0.08, 0.05, -0.04));
  for (const Wall& wall : walls) {
    // Off by a little: node 0's observations, with the others', must put them back.
    const int line = graph.AddLine({wall.phi + 0.02, wall.c - 0.05});
    for (int node = 0; node < 3; ++node) {
      const LineSegment seen = SeenFrom(truth[node], wall.phi, wall.c);
      graph.AddLineObservation({node, line, seen.phi, seen.c, seen.information});
    }
  }
  const PoseGraphSummary summary = graph.Optimize();
  CHECK(summary.final_cost < 1e-8);
  for (int node = 1; node < 3; ++node) {
    const Rigid2 error = truth[node].inverse() * graph.pose(node);
    CHECK(error.translation().norm() < 1e-6);
    CHECK(std::abs(error.angle()) < 1e-6);
  }
  for (int line = 0; line < 3; ++line) {
    CHECK(std::abs(NormalizeAngle(graph.line(line).phi - walls[line].phi)) < 1e-6);
    CHECK(std::abs(graph.line(line).c - walls[line].c) < 1e-6);
  }
  CHECK_THROWS_AS(graph.AddLineObservation({3, 0, 0.0, 1.0, Eigen::Matrix2d::Identity()}),
                  std::invalid_argument);
  CHECK_THROWS_AS(graph.AddLineObservation({0, 3, 0.0, 1.0, Eigen::Matrix2d::Identity()}),
                  std::invalid_argument);
}

TEST_CASE("a wall's pieces join one landmark; other walls and the other face start their own",
          "[slam][line_landmarks]") {
  LineLandmarkAssociator associator;
  PoseGraph graph;
  graph.AddNode(Rigid2());
  graph.AddNode(Rigid2(0.5, 0.2, 0.3));
  CHECK(associator.Observe(0, {SeenFrom(graph.pose(0), 0.0, 3.0)}, &graph) == 0);
  REQUIRE(graph.num_lines() == 1);
  // The same wall, seen 2 cm and 1 degree off from another pose, continues it.
  CHECK(associator.Observe(1, {SeenFrom(graph.pose(1), 0.017, 3.02)}, &graph) == 1);
  CHECK(graph.num_lines() == 1);
  // A parallel wall 0.3 m further, the other face of the first wall (seen from beyond it),
  // a wall at 10 degrees, and the first wall's line 5 m along (a different wall): new lines.
  graph.AddNode(Rigid2(0.0, 0.0, 0.0));
  graph.AddNode(Rigid2(4.0, 0.0, 0.0));
  graph.AddNode(Rigid2(0.0, 7.0, 0.0));
  CHECK(associator.Observe(2, {SeenFrom(graph.pose(2), 0.0, 3.3)}, &graph) == 0);
  CHECK(associator.Observe(3, {SeenFrom(graph.pose(3), M_PI, -3.0)}, &graph) == 0);
  CHECK(associator.Observe(2, {SeenFrom(graph.pose(2), 0.17, 3.0)}, &graph) == 0);
  CHECK(associator.Observe(4, {SeenFrom(graph.pose(4), 0.0, 3.0)}, &graph) == 0);
  CHECK(graph.num_lines() == 5);
  // Pieces too short or of too few returns are not observed at all.
  const LineLandmarkOptions& options = associator.options();
  const LineSegment short_piece = SeenFrom(graph.pose(0), 0.0, 3.0, 0.9 * options.min_length);
  LineSegment sparse_piece = SeenFrom(graph.pose(0), 0.0, 3.0);
  sparse_piece.points = options.min_points - 1;
  const size_t observations = graph.line_observations().size();
  CHECK(associator.Observe(0, {short_piece, sparse_piece}, &graph) == 0);
  CHECK(graph.line_observations().size() == observations);
  CHECK(graph.num_lines() == 5);
}

TEST_CASE("the line smoother reports each wall piece's line and its information",
          "[slam][line_landmarks]") {
  const testing::SegmentWorld world = testing::MakeRoomWithFurniture();
  ScanLineSmootherOptions options;
  options.range_noise_constant = 0.02;  // the synthetic noise, at every range
  options.range_noise_fraction = 0.0;
  ScanLineSmoother smoother(options);
  std::mt19937_64 rng(3);
  const Rigid2 pose(2.0, 3.0, 0.3);
  const LaserScan scan = world.Scan(pose, 0.0, 0.02, &rng);
  std::vector<float> ranges;
  const ScanLineSmootherStats stats = smoother.Smooth(scan, {}, &ranges);
  REQUIRE(stats.segments >= 3);
  REQUIRE(static_cast<int>(smoother.segments().size()) == stats.segments);
  for (const LineSegment& segment : smoother.segments()) {
    CHECK(segment.c > 0.0);
    CHECK(segment.points >= options.min_points);
    CHECK(segment.information.determinant() > 0.0);
    CHECK(segment.information(0, 0) > 0.0);
    // The fitted line lies on a true wall. Its ends are less sure than its middle: a few
    // returns on a piece's ends may be round a corner (the smoother leaves them raw).
    const Eigen::Vector2d normal(std::cos(segment.phi), std::sin(segment.phi));
    for (const double t : {0.0, 0.5, 1.0}) {
      const Eigen::Vector2d p = segment.first + t * (segment.last - segment.first);
      const Eigen::Vector2d foot = p - normal * (normal.dot(p) - segment.c);
      INFO("piece of " << segment.points << " returns, at " << t << " of its length");
      CHECK(world.DistanceToNearestWall(pose * foot) < (t == 0.5 ? 0.02 : 0.05));
    }
  }
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
