#include "datasets/log_player.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "datasets/log_team.h"
#include "datasets/reference_map.h"

namespace mrslam::datasets {
namespace {

namespace fs = std::filesystem;

// A log robot whose scans are `times` apart from `t0` along x, 0.5 m each.
LogRobot Robot(const std::string& name, double t0, const std::vector<double>& times,
               double start_delay) {
  LogRobot robot;
  robot.name = name;
  robot.start_delay_s = start_delay;
  for (size_t i = 0; i < times.size(); ++i) {
    LogScan s;
    s.line = static_cast<int>(i + 1);
    s.time = t0 + times[i];
    s.scan.angle_min = static_cast<float>(-M_PI / 2);
    s.scan.angle_increment = static_cast<float>(M_PI / 180);
    s.scan.range_min = 0.0f;
    s.scan.range_max = 50.0f;
    s.scan.ranges.assign(181, 3.0f + static_cast<float>(i));
    s.reference_pose = Rigid2(Eigen::Vector2d(5.0 + 0.5 * i, 2.0), 0.1 * i);
    robot.odometry.push_back(Rigid2(Eigen::Vector2d(0.4 * i, 0.0), 0.0));
    robot.scans.push_back(s);
  }
  return robot;
}

TEST_CASE("log player: each robot's scans at its start delay plus the log's time") {
  std::vector<LogRobot> team = {Robot("Jade", 100.0, {0.0, 0.35, 1.0}, 0.0),
                                Robot("Luna", 400.0, {0.0, 0.5}, 0.3)};
  LogPlayerOptions options;
  options.settle_time_s = 2.0;
  LogPlayer player(team, options);
  sim::SensorOutput out;
  player.AdvanceTo(0, &out);
  REQUIRE(out.scans.size() == 1);  // Jade's first; Luna starts at 0.3 s
  CHECK(out.scans[0].robot == 0);
  CHECK(out.odometry.size() == 1);
  CHECK(out.ground_truth.size() == 1);
  out.clear();
  player.AdvanceTo(400000, &out);  // Jade at 0.35 s and Luna at 0.3 s: by time, then robot
  REQUIRE(out.scans.size() == 2);
  CHECK(out.scans[0].robot == 1);
  CHECK(out.scans[0].utime == 300000);
  CHECK(out.scans[1].robot == 0);
  CHECK(out.scans[1].utime == 350000);
  // The log's laser geometry and ranges, the drifting odometry, the reference pose.
  CHECK(out.scans[1].ranges.size() == 181);
  CHECK(out.scans[1].ranges[0] == Approx(4.0));
  CHECK(out.scans[1].range_max == Approx(50.0));
  CHECK(out.scans[1].angle_min == Approx(-M_PI / 2));
  CHECK(out.odometry[1].pose.x() == Approx(0.4));
  CHECK(out.ground_truth[1].pose.x() == Approx(5.5));
  CHECK(out.ground_truth[1].pose.angle() == Approx(0.1));
  CHECK(out.odometry[1].linear_velocity == Approx(0.5 / 0.35));
  CHECK(player.played(0) == 2);
  CHECK(player.distance(0) == Approx(0.5));
  out.clear();
  player.AdvanceTo(400000, &out);  // nothing is given twice
  CHECK(out.empty());
}

TEST_CASE("log player: finished once every stretch is played and the settle time passed") {
  LogPlayerOptions options;
  options.settle_time_s = 2.0;
  LogPlayer player({Robot("Jade", 0.0, {0.0, 1.0}, 0.0), Robot("Luna", 0.0, {0.0, 3.0}, 1.0)},
                   options);
  CHECK(player.end_utime() == 6000000);  // Luna's last scan at 4 s, plus 2 s
  sim::SensorOutput out;
  player.AdvanceTo(5900000, &out);
  CHECK(out.scans.size() == 4);
  CHECK_FALSE(player.Finished(5900000));
  CHECK(player.Finished(6000000));
  CHECK(player.last_pose(1).x() == Approx(5.5));
}

TEST_CASE("log player: its scenario section refuses unknown keys and bad values") {
  CHECK(ReadLogPlayerOptions(YAML::Load("{settle_time: 5}"), "s.yaml").settle_time_s ==
        Approx(5.0));
  const YAML::Node absent = YAML::Load("{}")["logplay"];
  CHECK(ReadLogPlayerOptions(absent, "s.yaml").settle_time_s > 0.0);
  CHECK_THROWS_WITH(ReadLogPlayerOptions(YAML::Load("{settle: 5}"), "s.yaml"),
                    Catch::Contains("s.yaml") && Catch::Contains("logplay.settle"));
  CHECK_THROWS_WITH(ReadLogPlayerOptions(YAML::Load("{settle_time: -1}"), "s.yaml"),
                    Catch::Contains("logplay.settle_time"));
}

TEST_CASE("reference map: walls where the beams end, free space along them") {
  slam::LaserScan scan;
  scan.angle_min = -0.2f;
  scan.angle_increment = 0.01f;
  scan.range_max = 50.0f;
  for (int i = 0; i <= 40; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    scan.ranges.push_back(static_cast<float>(4.0 / std::cos(a)));  // a wall at x = 4 m
  }
  scan.ranges.push_back(50.0f);  // no return: marks nothing
  const OccupancyGrid map = BuildReferenceMap({scan}, {Rigid2()});
  REQUIRE_FALSE(map.empty());
  const auto value = [&](double x, double y) {
    const Eigen::Vector2i c = map.geometry.CellOf(Eigen::Vector2d(x, y));
    return map.ValueOr(c.x(), c.y());
  };
  CHECK(value(4.01, 0.0) == kCellOccupied);
  CHECK(value(2.0, 0.0) == kCellFree);
  CHECK(value(-0.5, 0.0) == kCellUnknown);
}

// A plain-text CARMEN log of three scans 1 s apart, 1 m apart along y.
std::string WriteLog(const fs::path& dir) {
  const fs::path path = dir / "tiny.log";
  std::ofstream out(path);
  for (int k = 0; k < 3; ++k) {
    out << "FLASER 180";
    // Varied ranges: a log's most frequent largest reading would be its no-return value.
    for (int i = 0; i < 180; ++i) out << " " << 2.0 + 0.01 * i;
    const double y = 1.0 * k;
    out << " 1.0 " << y << " 0.5 1.0 " << y << " 0.5 " << 1000.0 + k << " host " << 1000.0 + k
        << "\n";
  }
  return path.string();
}

TEST_CASE("log team: starts at the stretches' reference poses and refuses empty stretches") {
  const fs::path dir = fs::temp_directory_path() / ("mrslam_log_team_" + std::to_string(getpid()));
  fs::create_directories(dir);
  WriteLog(dir);
  const fs::path scenario_path = dir / "s.yaml";
  std::ofstream(scenario_path) << "name: t\nrobots:\n  - {name: Jade, log: tiny.log, from: 1}\n"
                                  "  - {name: Luna, log: tiny.log, to: 1.5, start_delay: 4}\n";
  const sim::Scenario s = LoadScenarioWithLogs(scenario_path.string());
  CHECK(s.robots[0].start.y() == Approx(1.0));
  CHECK(s.robots[0].start.angle() == Approx(0.5));
  CHECK(s.robots[1].start.y() == Approx(0.0));
  CHECK_FALSE(s.floor_plan.empty());  // the reference map
  const std::vector<LogRobot> team = LoadLogTeam(sim::LoadScenario(scenario_path.string()), 1);
  REQUIRE(team.size() == 2);
  CHECK(team[0].scans.size() == 2);
  CHECK(team[1].scans.size() == 2);
  CHECK(team[1].start_delay_s == Approx(4.0));
  CHECK(team[0].odometry.front().translation().norm() == Approx(0.0));
  std::ofstream(scenario_path) << "name: t\nrobots:\n  - {name: Jade, log: tiny.log, from: 1.5, "
                                  "to: 1.8}\n";
  CHECK_THROWS_WITH(LoadScenarioWithLogs(scenario_path.string()),
                    Catch::Contains(scenario_path.string()) && Catch::Contains("robots[0].from"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrslam::datasets
