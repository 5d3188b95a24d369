#include "slam/pose_graph.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

namespace mrslam {
namespace slam {
namespace {

// A closed loop: 24 poses on a circle of radius 3 m, heading along the circle.
std::vector<Rigid2> Circle() {
  std::vector<Rigid2> poses;
  for (int i = 0; i < 24; ++i) {
    const double a = 2.0 * M_PI * i / 24;
    poses.emplace_back(3.0 * std::sin(a), 3.0 - 3.0 * std::cos(a), a);
  }
  return poses;
}

Eigen::Matrix3d Information(double translation_stddev, double angle_stddev) {
  return Eigen::Vector3d(1.0 / (translation_stddev * translation_stddev),
                         1.0 / (translation_stddev * translation_stddev),
                         1.0 / (angle_stddev * angle_stddev))
      .asDiagonal();
}

// Sequential constraints with noise, and initial poses chained from them (the drift).
PoseGraph NoisyChain(const std::vector<Rigid2>& truth, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> translation(0.0, 0.02), angle(0.0, 0.02);
  PoseGraph graph;
  graph.AddNode(truth.front());
  Rigid2 chained = truth.front();
  for (size_t i = 1; i < truth.size(); ++i) {
    const Rigid2 exact = truth[i - 1].inverse() * truth[i];
    PoseConstraint c;
    c.from = static_cast<int>(i - 1);
    c.to = static_cast<int>(i);
    // One draw per statement: the order in which function arguments are evaluated is the
    // compiler's (GCC right to left, Clang left to right), and the test must not depend on it.
    const double angle_noise = angle(rng);
    const double y_noise = translation(rng);
    const double x_noise = translation(rng);
    c.relative = Rigid2(exact.x() + x_noise, exact.y() + y_noise, exact.angle() + angle_noise);
    c.information = Information(0.02, 0.02);
    chained = chained * c.relative;
    graph.AddNode(chained);
    graph.AddConstraint(c);
  }
  return graph;
}

double MaxError(const PoseGraph& graph, const std::vector<Rigid2>& truth) {
  double worst = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    worst = std::max(
        worst, (graph.pose(static_cast<int>(i)).translation() - truth[i].translation()).norm());
  }
  return worst;
}

PoseConstraint Loop(const std::vector<Rigid2>& truth, int from, int to, const Rigid2& error) {
  PoseConstraint loop;
  loop.from = from;
  loop.to = to;
  loop.relative = truth[from].inverse() * truth[to] * error;
  loop.information = Information(0.005, 0.002);
  loop.robust = true;
  return loop;
}

TEST_CASE("pose graph: a loop constraint pulls a drifted chain back to the true poses",
          "[slam][pose_graph]") {
  const std::vector<Rigid2> truth = Circle();
  PoseGraph graph = NoisyChain(truth, 3);
  const double drift = MaxError(graph, truth);
  graph.AddConstraint(Loop(truth, 23, 0, Rigid2()));
  graph.AddConstraint(Loop(truth, 12, 0, Rigid2()));
  const PoseGraphSummary summary = graph.Optimize();
  INFO("drift " << drift << " m, after " << MaxError(graph, truth) << " m");
  CHECK(drift > 0.2);
  CHECK(MaxError(graph, truth) < 0.25 * drift);
  CHECK(summary.final_cost < summary.initial_cost);
  CHECK(summary.iterations >= 1);
  // Node 0 is the map frame and never moves.
  CHECK(graph.pose(0).translation() == truth[0].translation());
  CHECK(graph.pose(0).angle() == truth[0].angle());
}

TEST_CASE("pose graph: a wrong loop constraint is weighed down by the robust loss",
          "[slam][pose_graph]") {
  const std::vector<Rigid2> truth = Circle();
  // Good closures, and one 1.5 m off: robust, it barely moves the result.
  PoseGraph robust = NoisyChain(truth, 5);
  robust.AddConstraint(Loop(truth, 23, 0, Rigid2()));
  robust.AddConstraint(Loop(truth, 12, 0, Rigid2()));
  PoseConstraint wrong = Loop(truth, 18, 6, Rigid2(1.5, 0.0, 0.3));
  robust.AddConstraint(wrong);
  robust.Optimize();
  PoseGraph trusting = NoisyChain(truth, 5);
  trusting.AddConstraint(Loop(truth, 23, 0, Rigid2()));
  trusting.AddConstraint(Loop(truth, 12, 0, Rigid2()));
  wrong.robust = false;
  trusting.AddConstraint(wrong);
  trusting.Optimize();
  INFO("robust " << MaxError(robust, truth) << " m, trusting " << MaxError(trusting, truth)
                 << " m");
  CHECK(MaxError(robust, truth) < 0.5 * MaxError(trusting, truth));
  CHECK(robust.RobustWeight(robust.constraints().back()) < 0.05);
  CHECK(robust.RobustWeight(robust.constraints()[robust.constraints().size() - 2]) > 0.5);
  CHECK(trusting.RobustWeight(trusting.constraints().back()) == 1.0);
}

TEST_CASE("pose graph: exact constraints are a fixed point, bad indices and options are refused",
          "[slam][pose_graph]") {
  const std::vector<Rigid2> truth = Circle();
  PoseGraph graph;
  for (const Rigid2& pose : truth) graph.AddNode(pose);
  for (int i = 1; i < graph.num_nodes(); ++i) {
    PoseConstraint c;
    c.from = i - 1;
    c.to = i;
    c.relative = truth[i - 1].inverse() * truth[i];
    graph.AddConstraint(c);
  }
  graph.Optimize();
  CHECK(MaxError(graph, truth) < 1e-9);
  PoseConstraint bad;
  bad.from = 0;
  bad.to = graph.num_nodes();
  CHECK_THROWS_AS(graph.AddConstraint(bad), std::invalid_argument);
  bad.to = 0;
  CHECK_THROWS_AS(graph.AddConstraint(bad), std::invalid_argument);
  PoseGraphOptions no_iterations;
  no_iterations.max_iterations = 0;
  CHECK_THROWS_AS(PoseGraph(no_iterations), std::invalid_argument);
  PoseGraphOptions negative_step;
  negative_step.min_angle_step = -1e-6;
  CHECK_THROWS_AS(PoseGraph(negative_step), std::invalid_argument);
}

TEST_CASE("pose graph: the same constraints give the same poses", "[slam][pose_graph]") {
  const std::vector<Rigid2> truth = Circle();
  PoseGraph a = NoisyChain(truth, 9), b = NoisyChain(truth, 9);
  a.AddConstraint(Loop(truth, 23, 0, Rigid2(0.01, 0.0, 0.0)));
  b.AddConstraint(Loop(truth, 23, 0, Rigid2(0.01, 0.0, 0.0)));
  a.Optimize();
  b.Optimize();
  for (int i = 0; i < a.num_nodes(); ++i) {
    CHECK(a.pose(i).translation() == b.pose(i).translation());
    CHECK(a.pose(i).angle() == b.pose(i).angle());
  }
}

// How a node at `pose` sees the map-frame line n . p = c (n at angle phi).
LineObservation Observation(int node, int line, const Rigid2& pose, double phi, double c) {
  LineObservation o;
  o.node = node;
  o.line = line;
  o.phi = NormalizeAngle(phi - pose.angle());
  o.c = c - std::cos(phi) * pose.x() - std::sin(phi) * pose.y();
  o.information = Eigen::Vector2d(1e5, 1e4).asDiagonal();
  return o;
}

TEST_CASE("pose graph: a window optimisation moves only its nodes, pulled by held ones",
          "[slam][pose_graph]") {
  const std::vector<Rigid2> truth = Circle();
  // Trusted: the drift is far beyond what the robust loss would let the loop pull.
  PoseConstraint loop = Loop(truth, 0, 23, Rigid2());
  loop.robust = false;
  PoseGraph graph = NoisyChain(truth, 3);
  graph.AddConstraint(loop);
  const std::vector<Rigid2> before = graph.poses();
  const double drift = (before[23].translation() - truth[23].translation()).norm();
  const PoseGraphSummary summary = graph.Optimize(16);
  CHECK(summary.iterations > 0);
  CHECK(summary.final_cost < summary.initial_cost);
  for (int i = 0; i < 16; ++i) {
    CHECK(graph.pose(i).translation() == before[i].translation());
    CHECK(graph.pose(i).angle() == before[i].angle());
  }
  // Node 0 holds the loop's other end: the window's end comes back to the truth.
  CHECK((graph.pose(23).translation() - truth[23].translation()).norm() < 0.25 * drift);
  // The whole graph then spreads the loop's correction over every node.
  PoseGraph whole = NoisyChain(truth, 3);
  whole.AddConstraint(loop);
  whole.Optimize();
  PoseGraph windowed_then_whole = graph;
  windowed_then_whole.Optimize(1);
  for (int i = 0; i < whole.num_nodes(); ++i) {
    CHECK((windowed_then_whole.pose(i).translation() - whole.pose(i).translation()).norm() < 1e-3);
  }
}

TEST_CASE("pose graph: a window frees the lines its nodes see, and only those",
          "[slam][pose_graph]") {
  const std::vector<Rigid2> truth = {Rigid2(), Rigid2(1.0, 0.0, 0.0), Rigid2(2.0, 0.0, 0.0),
                                     Rigid2(3.0, 0.0, 0.0)};
  PoseGraph graph = NoisyChain(truth, 5);
  // Line 0 is seen by nodes 0 and 1 only, line 1 by nodes 1 and 3; both start a bit off.
  const int held = graph.AddLine({M_PI / 2.0 + 0.01, 2.05});
  const int seen = graph.AddLine({-M_PI / 2.0 - 0.01, 1.05});
  graph.AddLineObservation(Observation(0, held, truth[0], M_PI / 2.0, 2.0));
  graph.AddLineObservation(Observation(1, held, truth[1], M_PI / 2.0, 2.0));
  graph.AddLineObservation(Observation(1, seen, truth[1], -M_PI / 2.0, 1.0));
  graph.AddLineObservation(Observation(3, seen, truth[3], -M_PI / 2.0, 1.0));
  graph.Optimize(2);
  CHECK(graph.line(held).phi == M_PI / 2.0 + 0.01);
  CHECK(graph.line(held).c == 2.05);
  CHECK(graph.line(seen).c != 1.05);
  CHECK(graph.pose(1).translation() == NoisyChain(truth, 5).pose(1).translation());
  // Every node held: nothing moves.
  const std::vector<Rigid2> before = graph.poses();
  CHECK(graph.Optimize(graph.num_nodes()).iterations == 0);
  CHECK(graph.pose(3).translation() == before[3].translation());
}

TEST_CASE("line observations pin down the poses of nodes that see the same walls",
          "[slam][pose_graph]") {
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
      graph.AddLineObservation(Observation(node, line, truth[node], wall.phi, wall.c));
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

// The circle's chain, seeing the four walls of a room round it with noisy observations (and
// one that is 0.3 m off), the walls starting a little away from the truth.
PoseGraph CircleInARoom(const std::vector<Rigid2>& truth, const PoseGraphOptions& options) {
  PoseGraph chain = NoisyChain(truth, 11);
  PoseGraph graph(options);
  for (const Rigid2& pose : chain.poses()) graph.AddNode(pose);
  for (const PoseConstraint& c : chain.constraints()) graph.AddConstraint(c);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.005);
  const double walls[4][2] = {{0.0, 4.0}, {M_PI / 2.0, 7.0}, {M_PI, 4.0}, {-M_PI / 2.0, 1.0}};
  for (const auto& wall : walls) {
    const int line = graph.AddLine({wall[0] + 0.01, wall[1] + 0.05});
    for (int node = 0; node < static_cast<int>(truth.size()); ++node) {
      LineObservation o = Observation(node, line, truth[node], wall[0], wall[1]);
      const double phi_noise = noise(rng);
      const double c_noise = noise(rng);
      o.phi += phi_noise;
      o.c += c_noise + (node == 7 && line == 1 ? 0.3 : 0.0);
      graph.AddLineObservation(o);
    }
  }
  return graph;
}

TEST_CASE("pose graph: line weights held per call converge in fewer iterations, to the same poses",
          "[slam][pose_graph]") {
  const std::vector<Rigid2> truth = Circle();
  PoseGraphOptions per_iteration;
  per_iteration.line_weights_per_iteration = true;
  per_iteration.max_iterations = 50;
  PoseGraphOptions held = per_iteration;
  held.line_weights_per_iteration = false;
  PoseGraph reweighed = CircleInARoom(truth, per_iteration);
  PoseGraph calls = CircleInARoom(truth, held);
  const int reweighed_iterations = reweighed.Optimize().iterations;
  const int first_call_iterations = calls.Optimize().iterations;
  INFO(reweighed_iterations << " iterations reweighing, " << first_call_iterations
                            << " with weights held");
  CHECK(first_call_iterations < reweighed_iterations);
  // Each call weighs again from where the last ended: the calls end where reweighing does.
  for (int call = 0; call < 20; ++call) calls.Optimize();
  for (int node = 0; node < reweighed.num_nodes(); ++node) {
    const Rigid2 difference = reweighed.pose(node).inverse() * calls.pose(node);
    CHECK(difference.translation().norm() < 1e-4);
    CHECK(std::abs(difference.angle()) < 1e-4);
  }
  // The observation 0.3 m off is weighed down either way.
  CHECK(MaxError(calls, truth) < 0.05);
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
