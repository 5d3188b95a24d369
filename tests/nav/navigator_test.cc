#include "nav/navigator.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "nav/map_stats.h"
#include "tests/nav/test_grids.h"

namespace mrslam::nav {
namespace {

// 4 m x 3 m at 5 cm, with a wall from the bottom up to 2 m at x = 2 m: going from the left
// half to the right half means going round its end.
OccupancyGrid RoomWithWall() {
  OccupancyGrid grid = testing::Room(80, 60, 0.05);
  for (int y = 0; y < 40; ++y) grid.at(40, y) = kCellOccupied;
  return grid;
}

Rigid2 Integrate(const Rigid2& pose, const VelocityCommand& cmd, double dt) {
  const double theta = pose.angle() + cmd.angular * dt / 2;
  return Rigid2(pose.x() + cmd.linear * dt * std::cos(theta),
                pose.y() + cmd.linear * dt * std::sin(theta), pose.angle() + cmd.angular * dt);
}

struct Run {
  Rigid2 pose;
  NavStatus last_status;
  double min_clearance = 1e9;
  double time_s = 0.0;
  std::vector<NavState> states;
};

// Closed loop at 10 Hz: the map is known, the scan is ray-marched from the true pose.
// `map` is what the robot knows (default: the world itself).
Run Drive(Navigator& nav, const OccupancyGrid& world, Rigid2 pose, double seconds,
          const OccupancyGrid* map = nullptr) {
  Run run;
  const CostMap truth = BuildCostMap(world, CostMapOptions{});
  nav.UpdateMap(map != nullptr ? *map : world);
  for (double t = 0.0; t < seconds; t += 0.1) {
    nav.UpdatePose(pose, t);
    nav.UpdateScan(testing::ScanFromGrid(world, {pose.x(), pose.y(), pose.angle()}), t);
    const NavOutput out = nav.Step(t);
    run.last_status = out.status;
    run.states.push_back(out.status.state);
    pose = Integrate(pose, out.command, 0.1);
    const Eigen::Vector2i c = world.geometry.CellOf(pose.translation());
    run.min_clearance = std::min(run.min_clearance, double(truth.Clearance(c.x(), c.y())));
    run.time_s = t;
    if (!nav.has_target()) break;
  }
  run.pose = pose;
  return run;
}

TEST_CASE("nav navigator reaches a target round a wall and reports its status", "[nav]") {
  const OccupancyGrid world = RoomWithWall();
  Navigator nav;
  const Eigen::Vector2d goal(3.2, 0.8);
  nav.SetTarget(7, goal, 0.0);
  const Run run = Drive(nav, world, Rigid2(0.8, 0.8, 0.0), 60.0);
  CHECK(run.last_status.outcome == TargetOutcome::kReached);
  CHECK(run.last_status.state == NavState::kStopped);
  CHECK_FALSE(run.last_status.has_target);
  CHECK(run.last_status.target_id == 7);
  CHECK(run.last_status.detail == "reached");
  CHECK((run.pose.translation() - goal).norm() < 0.4);
  // Round the wall's end (x = 2 m, y = 2 m), at least a radius clear of it: two diagonals of
  // about 1.9 m.
  CHECK(run.last_status.dtrav > 3.6);
  CHECK(run.last_status.dtrav < 6.0);
  CHECK(run.min_clearance > 0.177);
  CHECK(run.last_status.mapkno == Approx(1.0));
}

TEST_CASE("nav navigator turns round before reporting a target it stands on, once per place",
          "[nav]") {
  const OccupancyGrid world = RoomWithWall();
  Navigator nav;
  nav.UpdateMap(world);
  Rigid2 pose(1.0, 1.0, 0.3);
  nav.UpdatePose(pose, 0.0);
  nav.UpdateScan(testing::ScanFromGrid(world, {pose.x(), pose.y(), pose.angle()}), 0.0);
  nav.SetTarget(1, Eigen::Vector2d(1.1, 1.0), 0.0);
  double turned = 0.0, t = 0.0;
  int looking_steps = 0;
  for (; t < 20.0 && nav.has_target(); t += 0.1) {
    nav.UpdatePose(pose, t);
    nav.UpdateScan(testing::ScanFromGrid(world, {pose.x(), pose.y(), pose.angle()}), t);
    const NavOutput out = nav.Step(t);
    if (out.status.detail == "looking around") {
      ++looking_steps;
      CHECK(out.status.state == NavState::kOperation);
      CHECK(out.command.linear == 0.0);
    }
    turned += std::abs(out.command.angular) * 0.1;
    pose = Integrate(pose, out.command, 0.1);
  }
  CHECK_FALSE(nav.has_target());
  CHECK(looking_steps > 10);
  CHECK(turned >= nav.options().look_around_rad - 0.01);
  CHECK(turned < nav.options().look_around_rad + 0.3);
  CHECK((pose.translation() - Eigen::Vector2d(1.0, 1.0)).norm() < 1e-9);
  const NavOutput reached = nav.Step(t);
  CHECK(reached.status.outcome == TargetOutcome::kReached);

  // The same place again: reported reached at once, without another turn.
  nav.SetTarget(2, Eigen::Vector2d(1.0, 1.1), t);
  const NavOutput again = nav.Step(t);
  CHECK(again.command.angular == 0.0);
  CHECK(again.status.outcome == TargetOutcome::kReached);
  CHECK_FALSE(nav.has_target());
}

TEST_CASE("nav navigator goes round an obstacle that only the scan shows", "[nav]") {
  const OccupancyGrid map = testing::Room(80, 60, 0.05);
  OccupancyGrid world = map;  // plus a 0.4 m box (another robot, say) on the straight way
  for (int y = 26; y < 34; ++y) {
    for (int x = 36; x < 44; ++x) world.at(x, y) = kCellOccupied;
  }
  Navigator nav;
  nav.SetTarget(2, {3.4, 1.5}, 0.0);
  const Run run = Drive(nav, world, Rigid2(0.6, 1.5, 0.0), 60.0, &map);
  CHECK(run.last_status.outcome == TargetOutcome::kReached);
  CHECK(run.min_clearance > 0.177);
  bool paused = false;
  for (NavState s : run.states) paused = paused || s == NavState::kPause;
  CHECK(paused);  // it was blocked on the way, then replanned round the box
}

TEST_CASE("nav navigator backs up when blocked nose to nose and replanning does not help",
          "[nav]") {
  // A 0.6 m corridor (cells y = 26..37) from x = 0.5 m to 3.5 m: no way round a robot in it.
  OccupancyGrid world = testing::Room(80, 60, 0.05);
  for (int x = 10; x < 70; ++x) {
    for (int y = 0; y < 60; ++y) {
      if (y < 26 || y >= 38) world.at(x, y) = kCellOccupied;
    }
  }
  NavigatorOptions options;
  Navigator nav(options);
  nav.UpdateMap(world);
  nav.SetTarget(5, {3.2, 1.6}, 0.0);
  // Another robot (a ring of returns) right in front, 0.37 m ahead (as close as the
  // controller's squeeze lets it creep), that never moves; the map does not have it.
  std::vector<Eigen::Vector2d> other;
  for (int i = 0; i < 36; ++i) {
    other.emplace_back(0.37 + 0.18 * std::cos(i * M_PI / 18), 0.18 * std::sin(i * M_PI / 18));
  }
  bool backed_up = false;
  for (double t = 0.0; t < 8.0 && !backed_up; t += 0.1) {
    nav.UpdatePose(Rigid2(1.0, 1.6, 0.0), t);
    nav.UpdateScan(other, t);
    const NavOutput out = nav.Step(t);
    if (out.status.detail == "backing up") {
      backed_up = true;
      CHECK(out.command.linear < 0.0);
      CHECK(out.command.linear >= -options.backup_speed);
      CHECK(out.status.state == NavState::kPause);
    }
  }
  CHECK(backed_up);
}

// The robot at (0.98, 1.0) facing a desk 4 cm ahead, boxes 2 cm to either side: the only
// way out is backwards down a 0.4 m pocket (as scenarios/small_clutter.yaml).
OccupancyGrid DeskPocket() {
  OccupancyGrid world = testing::Room(80, 60, 0.05);
  auto fill = [&](int x0, int x1, int y0, int y1) {
    for (int x = x0; x < x1; ++x) {
      for (int y = y0; y < y1; ++y) world.at(x, y) = kCellOccupied;
    }
  };
  fill(24, 32, 11, 29);  // the desk, x 1.2..1.6 m
  fill(14, 24, 24, 31);  // left box, y 1.2..1.55 m
  fill(14, 24, 1, 16);   // right box, y up to 0.8 m
  return world;
}

struct PocketRun {
  Rigid2 pose;
  bool crawled = false;
  bool reached = false;
};

// Closed loop at 10 Hz with range noise of 1.2 cm, as the simulator's laser has at short range.
PocketRun DriveOutOfPocket(const NavigatorOptions& options) {
  const OccupancyGrid world = DeskPocket();
  Navigator nav(options);
  nav.UpdateMap(world);
  nav.SetTarget(1, {0.4, 2.5}, 0.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.012);
  PocketRun run;
  run.pose = Rigid2(0.98, 1.0, 0.0);
  for (double t = 0.0; t < 40.0 && nav.has_target(); t += 0.1) {
    std::vector<Eigen::Vector2d> scan =
        testing::ScanFromGrid(world, {run.pose.x(), run.pose.y(), run.pose.angle()});
    for (Eigen::Vector2d& p : scan) p *= (p.norm() + noise(rng)) / p.norm();
    nav.UpdatePose(run.pose, t);
    nav.UpdateScan(scan, t);
    const NavOutput out = nav.Step(t);
    run.crawled = run.crawled || out.status.detail == "crawling out of clutter";
    run.reached = out.status.outcome == TargetOutcome::kReached;
    run.pose = Integrate(run.pose, out.command, 0.1);
  }
  return run;
}

TEST_CASE("nav navigator crawls out of a pocket that its scan's noise closes", "[nav]") {
  const PocketRun run = DriveOutOfPocket(NavigatorOptions{});
  CHECK(run.crawled);
  CHECK(run.reached);
  // Without the crawl every arc is refused in the pocket, and the robot never leaves it.
  NavigatorOptions no_crawl;
  no_crawl.controller.crawl_linear = 0.0;
  const PocketRun stuck = DriveOutOfPocket(no_crawl);
  CHECK_FALSE(stuck.crawled);
  CHECK_FALSE(stuck.reached);
  CHECK(stuck.pose.x() > 0.7);
}

TEST_CASE("nav navigator status: remaining distance shrinks while operating", "[nav]") {
  const OccupancyGrid world = RoomWithWall();
  Navigator nav;
  nav.UpdateMap(world);
  nav.SetTarget(1, {3.2, 0.8}, 0.0);
  Rigid2 pose(0.8, 0.8, 0.0);
  double first_drest = -1.0, last_drest = -1.0;
  for (double t = 0.0; t < 5.0; t += 0.1) {
    nav.UpdatePose(pose, t);
    nav.UpdateScan(testing::ScanFromGrid(world, {pose.x(), pose.y(), pose.angle()}), t);
    const NavOutput out = nav.Step(t);
    if (out.status.state == NavState::kOperation) {
      if (first_drest < 0) first_drest = out.status.drest;
      last_drest = out.status.drest;
      CHECK(out.status.has_target);
      CHECK(out.status.target_id == 1);
    }
    pose = Integrate(pose, out.command, 0.1);
  }
  // Round the wall: about 1.6 up, 0.4 across, 1.6 down and 0.4 again.
  CHECK(first_drest > 3.5);
  CHECK(last_drest < first_drest - 1.0);
}

TEST_CASE("nav navigator gives up on a target with no path", "[nav]") {
  OccupancyGrid world = RoomWithWall();
  for (int y = 0; y < 60; ++y) world.at(40, y) = kCellOccupied;  // seal the two halves
  Navigator nav;
  nav.SetTarget(3, {3.2, 0.8}, 0.0);
  const Run run = Drive(nav, world, Rigid2(0.8, 0.8, 0.0), 30.0);
  CHECK(run.last_status.outcome == TargetOutcome::kGaveUpNoPath);
  CHECK(run.last_status.state == NavState::kStopped);
  CHECK(run.last_status.detail == "gave_up: no path");
  // Three attempts, one per replan period.
  CHECK(run.time_s >= 2 * nav.options().replan_period_s - 1e-9);
  CHECK(run.time_s < 10.0);
}

// The wall at x = 2 m sealed but for a door of 8 cells (0.40 m): wider than the disc (0.354 m),
// but its middle is 0.20 m from the jambs' cell centres, below the lethal 0.177 + half a cell.
OccupancyGrid RoomWithNarrowDoor() {
  OccupancyGrid world = RoomWithWall();
  for (int y = 0; y < 60; ++y) world.at(40, y) = y >= 25 && y < 33 ? kCellFree : kCellOccupied;
  return world;
}

TEST_CASE("nav navigator plans through a door only relaxed clearance passes", "[nav]") {
  const OccupancyGrid world = RoomWithNarrowDoor();
  REQUIRE_FALSE(PlanPath(BuildCostMap(world, CostMapOptions{}), {0.8, 1.4}, {3.2, 1.4}));
  for (const double relaxed : {0.05, 0.0}) {
    NavigatorOptions options;
    options.relaxed_clearance_m = relaxed;
    Navigator nav(options);
    nav.UpdateMap(world);
    nav.SetTarget(9, {3.2, 1.4}, 0.0);
    const Rigid2 pose(0.8, 1.4, 0.0);
    NavStatus status;
    for (double t = 0.0; t < 8.0; t += 0.1) {
      nav.UpdatePose(pose, t);
      nav.UpdateScan(testing::ScanFromGrid(world, {pose.x(), pose.y(), pose.angle()}), t);
      status = nav.Step(t).status;
      if (status.state != NavState::kPause) break;
    }
    INFO("relaxed clearance " << relaxed);
    if (relaxed > 0.0) {
      CHECK(status.state == NavState::kOperation);
      CHECK(status.detail == "following (relaxed clearance)");
    } else {
      CHECK(status.outcome == TargetOutcome::kGaveUpNoPath);
    }
  }
}

TEST_CASE("nav navigator plans to a target beyond its map through unknown space", "[nav]") {
  // A teammate's frontier 1.5 m past the room's open east side, where this robot's map ends.
  OccupancyGrid map = RoomWithWall();
  for (int y = 25; y < 35; ++y) map.at(79, y) = kCellFree;
  Navigator nav;
  nav.UpdateMap(map);
  nav.SetTarget(6, {5.5, 1.5}, 0.0);
  const Rigid2 pose(3.2, 1.5, 0.0);
  nav.UpdatePose(pose, 0.0);
  nav.UpdateScan(testing::ScanFromGrid(map, {pose.x(), pose.y(), 0.0}), 0.0);
  const NavStatus status = nav.Step(0.0).status;
  CHECK(status.state == NavState::kOperation);
  CHECK(status.detail == "following");
  CHECK(status.drest > 2.0);
  // A map update keeps the target within the planning map.
  nav.UpdateMap(map);
  CHECK(nav.Step(0.1).status.state == NavState::kOperation);
}

TEST_CASE("nav navigator gives up after its progress timeout when held back", "[nav]") {
  const OccupancyGrid world = RoomWithWall();
  NavigatorOptions options;
  options.progress_timeout_s = 8.0;
  Navigator nav(options);
  nav.UpdateMap(world);
  nav.SetTarget(4, {3.2, 0.8}, 0.0);
  // Something right in front of the robot that the map does not have, wherever it turns.
  std::vector<Eigen::Vector2d> ring;
  for (int i = 0; i < 72; ++i) {
    ring.emplace_back(0.25 * std::cos(i * M_PI / 36), 0.25 * std::sin(i * M_PI / 36));
  }
  NavStatus status;
  double gave_up_at = -1.0;
  for (double t = 0.0; t < 20.0; t += 0.1) {
    nav.UpdatePose(Rigid2(0.8, 0.8, 0.0), t);
    nav.UpdateScan(ring, t);
    const NavOutput out = nav.Step(t);
    CHECK(out.command.linear == 0.0);
    status = out.status;
    if (GaveUp(status.outcome)) {
      gave_up_at = t;
      break;
    }
  }
  CHECK(status.outcome == TargetOutcome::kGaveUpNoProgress);
  CHECK(status.detail == "gave_up: no progress");
  CHECK(gave_up_at >= options.progress_timeout_s - 0.2);
  CHECK(gave_up_at < options.progress_timeout_s + 1.0);
}

TEST_CASE("nav navigator states: waiting, stopped without target, failure when inputs stop",
          "[nav]") {
  const OccupancyGrid world = RoomWithWall();
  Navigator nav;
  CHECK(nav.Step(0.0).status.state == NavState::kPause);  // no pose, scan or map yet
  nav.UpdateMap(world);
  nav.UpdatePose(Rigid2(0.8, 0.8, 0.0), 0.0);
  nav.UpdateScan({}, 0.0);
  NavOutput out = nav.Step(0.1);
  CHECK(out.status.state == NavState::kStopped);
  CHECK(out.status.detail == "no target");
  CHECK(out.status.outcome == TargetOutcome::kNone);
  CHECK(out.command.linear == 0.0);
  nav.SetTarget(1, {3.2, 0.8}, 0.1);
  out = nav.Step(0.2);
  CHECK(out.status.state != NavState::kStopped);
  CHECK(out.status.outcome == TargetOutcome::kActive);
  // Nothing new for longer than the input timeout: failure, and the robot stands still.
  out = nav.Step(0.1 + nav.options().input_timeout_s + 0.5);
  CHECK(out.status.state == NavState::kFailure);
  CHECK(out.command.linear == 0.0);
  CHECK(out.command.angular == 0.0);
  nav.CancelTarget(1);
  nav.UpdatePose(Rigid2(0.8, 0.8, 0.0), 10.0);
  nav.UpdateScan({}, 10.0);
  out = nav.Step(10.0);
  CHECK(out.status.state == NavState::kStopped);
  CHECK(out.status.outcome == TargetOutcome::kCancelled);
  CHECK(out.status.detail == "cancelled");
}

TEST_CASE("nav navigator counts travel but not pose jumps", "[nav]") {
  Navigator nav;
  nav.UpdatePose(Rigid2(0, 0, 0), 0.0);
  nav.UpdatePose(Rigid2(0.3, 0.4, 0), 0.1);  // 0.5 m
  nav.UpdatePose(Rigid2(5.3, 0.4, 0), 0.2);  // a SLAM correction, not travel
  nav.UpdatePose(Rigid2(5.3, 0.5, 0), 0.3);  // 0.1 m
  nav.UpdateMap(RoomWithWall());
  nav.UpdateScan({}, 0.3);
  CHECK(nav.Step(0.3).status.dtrav == Approx(0.6));
}

TEST_CASE("nav mapkno is the known share of the known area's bounding box", "[nav]") {
  OccupancyGrid grid = testing::GridFromAscii({
      "??????????",
      "??##??????",
      "??..??????",
      "??..???.??",
      "??????????",
  });
  // Known cells: 2 + 2 + 2 + 1 = 7, bounding box x 2..7, y 1..3: 6 x 3 = 18.
  CHECK(KnownShare(grid) == Approx(7.0 / 18.0));
  CHECK(KnownShare(testing::GridFromAscii({"???", "???"})) == 0.0);
  CHECK(KnownShare(testing::Room(5, 4)) == Approx(1.0));
}

}  // namespace
}  // namespace mrslam::nav
