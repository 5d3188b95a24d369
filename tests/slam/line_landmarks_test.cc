#include "slam/line_landmarks.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "slam/pose_graph.h"
#include "slam/scan_line_smoother.h"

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

TEST_CASE("a wall's pieces join one landmark, other walls and the other face start their own",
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

}  // namespace
}  // namespace slam
}  // namespace mrslam
