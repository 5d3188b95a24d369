#include "nav/local_controller.h"

#include <catch2/catch.hpp>
#include <cmath>

namespace mrslam::nav {
namespace {

// A wall of laser points across the robot's way, `distance` ahead, in the robot frame.
std::vector<Eigen::Vector2d> WallAhead(double distance, double half_width = 1.5) {
  std::vector<Eigen::Vector2d> points;
  for (double y = -half_width; y <= half_width; y += 0.02) points.emplace_back(distance, y);
  return points;
}

// World-frame obstacle points seen from a pose, as robot-frame scan points.
std::vector<Eigen::Vector2d> ToRobot(const Rigid2& pose,
                                     const std::vector<Eigen::Vector2d>& world) {
  std::vector<Eigen::Vector2d> out;
  const Rigid2 inverse = pose.inverse();
  for (const auto& p : world) out.push_back(inverse * p);
  return out;
}

Rigid2 Integrate(const Rigid2& pose, const VelocityCommand& cmd, double dt) {
  const double theta = pose.angle() + cmd.angular * dt / 2;
  return Rigid2(pose.x() + cmd.linear * dt * std::cos(theta),
                pose.y() + cmd.linear * dt * std::sin(theta), pose.angle() + cmd.angular * dt);
}

TEST_CASE("nav local controller drives ahead on a free path", "[nav]") {
  const LocalController controller;
  const ControllerResult r = controller.Compute(Rigid2(0, 0, 0), {{0, 0}, {3, 0}}, {});
  CHECK_FALSE(r.blocked);
  CHECK(r.command.linear > 0.3);
  CHECK(std::abs(r.command.angular) < 0.3);
}

TEST_CASE("nav local controller turns on the spot towards a path behind it", "[nav]") {
  const LocalController controller;
  const ControllerResult r = controller.Compute(Rigid2(0, 0, 0), {{0, 0}, {-3, 0.5}}, {});
  CHECK(r.command.linear == 0.0);
  CHECK(std::abs(r.command.angular) > 0.3);
}

TEST_CASE("nav local controller stops before an obstacle in the scan", "[nav]") {
  const LocalController controller;
  // A wall 0.2 m ahead: no forward arc keeps even the squeeze clearance (radius + 0.01 m).
  const ControllerResult r = controller.Compute(Rigid2(0, 0, 0), {{0, 0}, {3, 0}}, WallAhead(0.2));
  CHECK(r.blocked);
  CHECK(r.command.linear == 0.0);

  // Closed loop: driving at a wall across the path, the robot ends stopped in front of it,
  // never closer than its radius.
  const std::vector<Eigen::Vector2d> wall_world = WallAhead(2.0, 2.0);
  Rigid2 pose(0, 0, 0);
  VelocityCommand last;
  double closest = 1e9;
  for (int step = 0; step < 100; ++step) {
    const ControllerResult c =
        controller.Compute(pose, {{0, 0}, {4, 0}}, ToRobot(pose, wall_world));
    last = c.command;
    pose = Integrate(pose, c.command, 0.1);
    for (const auto& p : wall_world) closest = std::min(closest, (p - pose.translation()).norm());
  }
  CHECK(closest > controller.options().robot_radius_m);
  CHECK(last.linear == 0.0);
  CHECK(pose.x() > 1.0);  // it did drive up to the wall
}

TEST_CASE("nav local controller steers around another robot on its path", "[nav]") {
  const LocalController controller;
  // A robot-sized ring of points 1.5 m ahead, 0.25 m left of the path: passing it needs a
  // swerve of about 0.15 m.
  std::vector<Eigen::Vector2d> other;
  for (int i = 0; i < 36; ++i) {
    const double a = i * M_PI / 18;
    other.emplace_back(1.5 + 0.18 * std::cos(a), 0.25 + 0.18 * std::sin(a));
  }
  Rigid2 pose(0, 0, 0);
  double closest = 1e9;
  for (int step = 0; step < 120 && pose.x() < 3.0; ++step) {
    const ControllerResult c = controller.Compute(pose, {{0, 0}, {4, 0}}, ToRobot(pose, other));
    pose = Integrate(pose, c.command, 0.1);
    for (const auto& p : other) closest = std::min(closest, (p - pose.translation()).norm());
  }
  CHECK(pose.x() >= 3.0);  // got past it
  CHECK(closest > controller.options().robot_radius_m);
}

TEST_CASE("nav local controller gets away from an obstacle it is already too close to", "[nav]") {
  const LocalController controller;
  // A wall 0.2 m to the left (inside radius + safety) and the path straight ahead, along it.
  std::vector<Eigen::Vector2d> wall;
  for (double x = -1.0; x <= 3.0; x += 0.02) wall.emplace_back(x, 0.2);
  const ControllerResult r = controller.Compute(Rigid2(0, 0, 0), {{0, 0}, {3, -0.2}}, wall);
  CHECK_FALSE(r.blocked);
  CHECK(r.command.linear > 0.0);
  // Whatever it picked never brings it closer to the wall than it is now.
  CHECK(controller.ArcClearance(r.command.linear, r.command.angular, wall) >= 0.2 - 1e-6);
}

// Drives along the x axis through a 0.4 m gap between two walls from x = 0.5 to 2.5 m: wide
// enough for the 0.354 m disc and for the planner, too narrow for the 0.04 m safety margin.
struct GapRun {
  Rigid2 pose;
  double closest = 1e9;
  bool squeezed = false;
  bool blocked = false;
  double fastest_squeezing = 0.0;
};
GapRun DriveThroughGap(const LocalController& controller) {
  std::vector<Eigen::Vector2d> walls;
  for (double x = 0.5; x <= 2.5; x += 0.02) {
    walls.emplace_back(x, 0.2);
    walls.emplace_back(x, -0.2);
  }
  GapRun run;
  run.pose = Rigid2(0, 0, 0);
  for (int step = 0; step < 200 && run.pose.x() < 3.0; ++step) {
    const ControllerResult c =
        controller.Compute(run.pose, {{0, 0}, {4, 0}}, ToRobot(run.pose, walls));
    run.squeezed = run.squeezed || c.squeezing;
    run.blocked = run.blocked || c.blocked;
    if (c.squeezing) run.fastest_squeezing = std::max(run.fastest_squeezing, c.command.linear);
    run.pose = Integrate(run.pose, c.command, 0.1);
    for (const auto& p : walls)
      run.closest = std::min(run.closest, (p - run.pose.translation()).norm());
  }
  return run;
}

TEST_CASE("nav local controller squeezes slowly through a gap narrower than its margin", "[nav]") {
  const LocalController controller;
  const GapRun run = DriveThroughGap(controller);
  CHECK(run.pose.x() >= 3.0);  // through
  CHECK(run.squeezed);
  CHECK_FALSE(run.blocked);
  CHECK(run.fastest_squeezing <= controller.options().squeeze_linear + 1e-9);
  CHECK(run.closest > controller.options().robot_radius_m);

  // Without the squeeze the margin alone decides: the robot stops at the gap for good.
  LocalControllerOptions strict;
  strict.squeeze_safety_m = strict.safety_m;
  const GapRun stuck = DriveThroughGap(LocalController(strict));
  CHECK(stuck.blocked);
  CHECK(stuck.pose.x() < 0.6);
}

TEST_CASE("nav local controller crawls along its path, minding only the returns it is given",
          "[nav]") {
  const LocalController controller;
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {1, 0}};
  // Facing the path: a slow creep along it, nearly straight.
  ControllerResult r = controller.Crawl(Rigid2(0, 0.005, 0.0), path, {});
  CHECK_FALSE(r.blocked);
  CHECK(r.command.linear == Approx(controller.options().crawl_linear));
  CHECK(std::abs(r.command.angular) < 0.3);
  // Off its direction: a turn on the spot first.
  r = controller.Crawl(Rigid2(0, 0, 0.5), path, {});
  CHECK_FALSE(r.blocked);
  CHECK(r.command.linear == 0.0);
  CHECK(r.command.angular < 0.0);
  // A return right ahead (another robot, say) stops it.
  r = controller.Crawl(Rigid2(0, 0, 0), path, WallAhead(0.25, 0.1));
  CHECK(r.blocked);
  CHECK(r.command.linear == 0.0);
  // crawl_linear 0 turns it off.
  LocalControllerOptions off;
  off.crawl_linear = 0.0;
  CHECK(LocalController(off).Crawl(Rigid2(0, 0, 0), path, {}).blocked);
}

TEST_CASE("nav local controller never exceeds the Kobuki's limits", "[nav]") {
  LocalControllerOptions options;
  options.max_linear = 5.0;
  options.max_angular = 10.0;
  const LocalController controller(options);
  CHECK(controller.options().max_linear == kKobukiMaxLinear);
  CHECK(controller.options().max_angular == kKobukiMaxAngular);
  for (const Eigen::Vector2d& goal : {Eigen::Vector2d(10, 0), Eigen::Vector2d(0, 10),
                                      Eigen::Vector2d(-10, -1), Eigen::Vector2d(3, -3)}) {
    const ControllerResult r = controller.Compute(Rigid2(0, 0, 0), {{0, 0}, goal}, {});
    CHECK(std::abs(r.command.linear) <= kKobukiMaxLinear);
    CHECK(std::abs(r.command.angular) <= kKobukiMaxAngular);
  }
}

TEST_CASE("nav local controller carrot walks along the path", "[nav]") {
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {1, 0}, {1, 1}};
  CHECK((LocalController::Carrot(path, {0.2, 0.1}, 0.5) - Eigen::Vector2d(0.7, 0)).norm() < 1e-9);
  CHECK((LocalController::Carrot(path, {0.9, 0.0}, 0.5) - Eigen::Vector2d(1, 0.4)).norm() < 1e-9);
  CHECK((LocalController::Carrot(path, {1.0, 0.9}, 0.5) - Eigen::Vector2d(1, 1)).norm() < 1e-9);
}

TEST_CASE("arc clearance stops early only below the caller's threshold") {
  const LocalController controller{LocalControllerOptions()};
  const std::vector<Eigen::Vector2d> wall = WallAhead(0.6);
  const double full = controller.ArcClearance(0.5, 0.0, wall);
  REQUIRE(full < 0.3);
  // Above the true clearance the threshold changes nothing; below it, the answer is below.
  CHECK(controller.ArcClearance(0.5, 0.0, wall, full * 0.5) == full);
  CHECK(controller.ArcClearance(0.5, 0.0, wall, 0.4) < 0.4);
  CHECK(controller.ArcClearance(0.5, 0.0, wall, 0.4) >= full);
  CHECK(std::isinf(controller.ArcClearance(0.5, 0.0, {}, 0.4)));
}

}  // namespace
}  // namespace mrslam::nav
