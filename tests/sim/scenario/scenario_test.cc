#include "sim/scenario/scenario.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/errors.h"

namespace mrslam::sim {
namespace {

namespace fs = std::filesystem;

// A scratch folder with a 10 m x 8 m floor plan (0.05 m/px): a closed outer wall one pixel
// thick, and a wall block at x in [5, 6) m.
class ScenarioDir {
 public:
  ScenarioDir() {
    dir_ = fs::temp_directory_path() /
           ("mrslam_scenario_test_" + std::to_string(getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(dir_);
    const int w = 200, h = 160;
    std::ofstream pgm(dir_ / "plan.pgm", std::ios::binary);
    pgm << "P5\n" << w << " " << h << "\n255\n";
    for (int row = 0; row < h; ++row) {
      for (int col = 0; col < w; ++col) {
        const bool border = row == 0 || col == 0 || row == h - 1 || col == w - 1;
        const bool block = col >= 100 && col < 120 && row >= 40 && row < 120;
        pgm.put(static_cast<char>(border || block ? 0 : 255));
      }
    }
  }
  ~ScenarioDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string Write(const std::string& text, const std::string& name = "s.yaml") const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  const fs::path& dir() const { return dir_; }

 private:
  static inline int counter_ = 0;
  fs::path dir_;
};

const char kMinimal[] = R"(name: office
floor_plan: {image: plan.pgm, resolution: 0.05}   # path relative to this file; dark = wall, light = free
robots:
  - {name: Jade, pose: [2.0, 3.0, 0.0]}             # x, y in metres from the image's bottom-left corner; theta in rad
  - {name: Luna, pose: [2.5, 3.0, 1.57], start_delay: 20}
time_limit: 900                                      # simulated seconds
seed: 1
)";

std::string ErrorOf(const ScenarioDir& dir, const std::string& text) {
  const std::string path = dir.Write(text);
  try {
    LoadScenario(path);
  } catch (const InputError& e) {
    const std::string message = e.what();
    // Every error names the file.
    CHECK(message.find(path) != std::string::npos);
    return message;
  }
  FAIL("scenario was accepted: " << text);
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

TEST_CASE("scenario: the minimal file from the spec loads with defaults") {
  ScenarioDir dir;
  const Scenario s = LoadScenario(dir.Write(kMinimal));
  CHECK(s.name == "office");
  CHECK(s.seed == 1);
  CHECK(s.time_limit == 900.0);
  REQUIRE(s.robots.size() == 2);
  CHECK(s.robots[0].name == "Jade");
  CHECK(s.robots[0].start.x() == Approx(2.0));
  CHECK(s.robots[1].start.angle() == Approx(1.57));
  CHECK(s.robots[1].start_delay == Approx(20.0));
  CHECK(s.floor_plan.width() == 200);
  CHECK(s.floor_plan.height() == 160);
  CHECK(s.floor_plan.resolution() == Approx(0.05));
  // Row 0 of the grid is the image's bottom row: the block spans rows 40..119 from the top,
  // i.e. y cells 40..119 from the bottom as well (it is symmetric), x cells 100..119.
  CHECK(s.floor_plan.at(110, 100) == kCellOccupied);
  CHECK(s.floor_plan.at(50, 50) == kCellFree);
  CHECK(s.laser.beams == 683);
  CHECK(s.laser.fov_deg == Approx(240.0));
  CHECK(s.robot.radius == Approx(0.177));
  CHECK(s.odometry_noise.theta == Approx(0.05));
  CHECK(s.sim.command_timeout == Approx(0.5));
}

TEST_CASE("scenario: optional sections override defaults") {
  ScenarioDir dir;
  const Scenario s =
      LoadScenario(dir.Write(std::string(kMinimal) + "laser: {beams: 360, noise: false}\n"
                                                     "robot: {max_linear: 0.5}\n"
                                                     "sim: {tick_period: 0.05}\n"
                                                     "slam: {resolution: 0.03}\n"));
  CHECK(s.laser.beams == 360);
  CHECK_FALSE(s.laser.noise);
  CHECK(s.robot.max_linear == Approx(0.5));
  CHECK(s.sim.tick_period == Approx(0.05));
  CHECK(s.slam["resolution"].as<double>() == Approx(0.03));
}

TEST_CASE("scenario: a ROS map_server yaml gives resolution and origin") {
  ScenarioDir dir;
  dir.Write(
      "image: plan.pgm\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
      "plan.yaml");
  const Scenario s = LoadScenario(dir.Write(
      "name: ros\nfloor_plan: {image: plan.yaml}\nrobots:\n  - {name: A, pose: [2.0, 3.0, 0]}\n"));
  CHECK(s.floor_plan.resolution() == Approx(0.1));
  CHECK(s.floor_plan.geometry.origin.x() == Approx(-1.0));
  CHECK(s.floor_plan.geometry.origin.y() == Approx(-2.0));
}

TEST_CASE("scenario: a missing key names the key") {
  ScenarioDir dir;
  const std::string e = ErrorOf(dir, Replace(kMinimal, "name: office\n", ""));
  CHECK(e.find("key 'name'") != std::string::npos);
  CHECK(e.find("missing") != std::string::npos);
  CHECK(ErrorOf(dir, "name: x\nrobots: [{name: A, pose: [1, 1, 0]}]\n").find("floor_plan") !=
        std::string::npos);
  CHECK(ErrorOf(dir, Replace(kMinimal, "pose: [2.0, 3.0, 0.0]", "start_delay: 1"))
            .find("robots[0].pose") != std::string::npos);
}

TEST_CASE("scenario: a wrong type names the key and what was expected") {
  ScenarioDir dir;
  std::string e = ErrorOf(dir, Replace(kMinimal, "time_limit: 900", "time_limit: soon"));
  CHECK(e.find("key 'time_limit'") != std::string::npos);
  CHECK(e.find("expected a number") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "[2.0, 3.0, 0.0]", "[2.0, 3.0]"));
  CHECK(e.find("robots[0].pose") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "start_delay: 20", "start_delay: [1]"));
  CHECK(e.find("robots[1].start_delay") != std::string::npos);
  e = ErrorOf(dir, std::string(kMinimal) + "laser: {beams: many}\n");
  CHECK(e.find("laser.beams") != std::string::npos);
  e = ErrorOf(dir, std::string(kMinimal) + "laser: 5\n");
  CHECK(e.find("laser") != std::string::npos);
}

TEST_CASE("scenario: an unknown key is reported as a likely typo") {
  ScenarioDir dir;
  std::string e = ErrorOf(dir, std::string(kMinimal) + "time_limt: 10\n");
  CHECK(e.find("key 'time_limt'") != std::string::npos);
  CHECK(e.find("typo") != std::string::npos);
  e = ErrorOf(dir, std::string(kMinimal) + "laser: {beems: 10}\n");
  CHECK(e.find("laser.beems") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "start_delay: 20", "start_dealy: 20"));
  CHECK(e.find("robots[1].start_dealy") != std::string::npos);
}

TEST_CASE("scenario: duplicate and malformed robot names are rejected") {
  ScenarioDir dir;
  std::string e = ErrorOf(dir, Replace(kMinimal, "name: Luna", "name: Jade"));
  CHECK(e.find("robots[1].name") != std::string::npos);
  CHECK(e.find("unique") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "name: Luna", "name: JADE"));
  CHECK(e.find("unique") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "name: Luna", "name: \"Lu na\""));
  CHECK(e.find("robots[1].name") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "name: Luna", "name: 9lives"));
  CHECK(e.find("robots[1].name") != std::string::npos);
}

TEST_CASE("scenario: start poses inside a wall or outside the map are rejected") {
  ScenarioDir dir;
  std::string e = ErrorOf(dir, Replace(kMinimal, "[2.5, 3.0, 1.57]", "[5.5, 3.0, 1.57]"));
  CHECK(e.find("robots[1].pose") != std::string::npos);
  CHECK(e.find("inside a wall") != std::string::npos);
  // Free centre, but the disc overlaps the block's edge at x = 5 m.
  e = ErrorOf(dir, Replace(kMinimal, "[2.5, 3.0, 1.57]", "[4.9, 3.0, 1.57]"));
  CHECK(e.find("inside a wall") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "[2.5, 3.0, 1.57]", "[25.0, 3.0, 1.57]"));
  CHECK(e.find("outside the map") != std::string::npos);
  e = ErrorOf(dir, Replace(kMinimal, "[2.5, 3.0, 1.57]", "[-1.0, 3.0, 1.57]"));
  CHECK(e.find("outside the map") != std::string::npos);
}

TEST_CASE("scenario: an unreadable floor plan or file is reported") {
  ScenarioDir dir;
  std::string e = ErrorOf(dir, Replace(kMinimal, "plan.pgm", "missing.png"));
  CHECK(e.find("floor_plan.image") != std::string::npos);
  CHECK(e.find("missing.png") != std::string::npos);
  std::ofstream(dir.dir() / "garbage.png") << "not an image";
  e = ErrorOf(dir, Replace(kMinimal, "plan.pgm", "garbage.png"));
  CHECK(e.find("floor_plan.image") != std::string::npos);
  CHECK_THROWS_AS(LoadScenario((dir.dir() / "nope.yaml").string()), InputError);
  e = ErrorOf(dir, "name: [unclosed\n");
  CHECK(e.find("YAML") != std::string::npos);
  e = ErrorOf(dir, "- just\n- a list\n");
  CHECK(e.find("mapping") != std::string::npos);
}

TEST_CASE("scenario: bad numbers are rejected") {
  ScenarioDir dir;
  CHECK(ErrorOf(dir, Replace(kMinimal, "time_limit: 900", "time_limit: -5")).find("time_limit") !=
        std::string::npos);
  CHECK(ErrorOf(dir, Replace(kMinimal, "resolution: 0.05", "resolution: 0")).find("resolution") !=
        std::string::npos);
  CHECK(ErrorOf(dir, std::string(kMinimal) + "laser: {range_min: 6}\n").find("range_min") !=
        std::string::npos);
  CHECK(ErrorOf(dir, Replace(kMinimal, "start_delay: 20", "start_delay: -1")).find("start_delay") !=
        std::string::npos);
  CHECK(ErrorOf(dir, Replace(kMinimal, "[2.0, 3.0, 0.0]", "[.nan, 3.0, 0.0]")).find("pose") !=
        std::string::npos);
}

TEST_CASE("scenario: hostile input found by fuzzing is rejected cleanly") {
  ScenarioDir dir;
  // A NaN origin would be undefined behaviour in every cell lookup.
  CHECK(ErrorOf(dir, Replace(kMinimal, "resolution: 0.05}", "resolution: 0.05, origin_x: .nan}"))
            .find("floor_plan.origin_x") != std::string::npos);
  // A very long name overflowed libstdc++'s recursive regex.
  CHECK(ErrorOf(dir, Replace(kMinimal, "name: Luna", "name: " + std::string(50000, 'a')))
            .find("robots[1].name") != std::string::npos);
  // A key that is itself a mapping.
  CHECK(ErrorOf(dir, std::string(kMinimal) + "? {a: 1}\n: 2\n").find("plain words") !=
        std::string::npos);
}

TEST_CASE("scenario: robots list must be a non-empty list of mappings") {
  ScenarioDir dir;
  const std::string head = "name: x\nfloor_plan: {image: plan.pgm}\n";
  CHECK(ErrorOf(dir, head + "robots: []\n").find("robots") != std::string::npos);
  CHECK(ErrorOf(dir, head + "robots: Jade\n").find("robots") != std::string::npos);
  CHECK(ErrorOf(dir, head + "robots: [Jade]\n").find("robots[0]") != std::string::npos);
}

// Log robots (issue 18): a scenario of robots that replay stretches of a real log.
const char kLogTeam[] = R"(name: real
robots:
  - {name: Jade, log: run.log, from: 10, to: 70}
  - {name: Luna, log: run.log, from: 40, start_delay: 15}
)";

TEST_CASE("scenario: log robots load without a floor plan, logs relative to the scenario") {
  ScenarioDir dir;
  dir.Write("FLASER\n", "run.log");
  const Scenario s = LoadScenario(dir.Write(kLogTeam));
  CHECK(s.log_robots());
  CHECK(s.floor_plan.empty());
  REQUIRE(s.robots.size() == 2);
  CHECK(s.robots[0].is_log());
  CHECK(fs::equivalent(s.robots[0].log_path, dir.dir() / "run.log"));
  CHECK(s.robots[0].log_from == Approx(10.0));
  CHECK(s.robots[0].log_to == Approx(70.0));
  CHECK(s.robots[1].log_to < 0.0);  // to the log's end
  CHECK(s.robots[1].start_delay == Approx(15.0));
}

TEST_CASE("scenario: a data: log path is read from MRSLAM_DATA_DIR") {
  ScenarioDir dir;
  fs::create_directories(dir.dir() / "data" / "logs");
  std::ofstream(dir.dir() / "data" / "logs" / "x.log") << "FLASER\n";
  const std::string old = std::getenv("MRSLAM_DATA_DIR") ? std::getenv("MRSLAM_DATA_DIR") : "";
  setenv("MRSLAM_DATA_DIR", (dir.dir() / "data").c_str(), 1);
  const Scenario s =
      LoadScenario(dir.Write("name: real\nrobots:\n  - {name: Jade, log: data:logs/x.log}\n"));
  CHECK(fs::equivalent(s.robots[0].log_path, dir.dir() / "data" / "logs" / "x.log"));
  const std::string missing =
      ErrorOf(dir, "name: real\nrobots:\n  - {name: Jade, log: data:logs/none.log}\n");
  CHECK(missing.find("robots[0].log") != std::string::npos);
  CHECK(missing.find("none.log") != std::string::npos);
  if (old.empty()) {
    unsetenv("MRSLAM_DATA_DIR");
  } else {
    setenv("MRSLAM_DATA_DIR", old.c_str(), 1);
  }
}

TEST_CASE("scenario: malformed log robots are refused, naming the file and the key") {
  ScenarioDir dir;
  dir.Write("FLASER\n", "run.log");
  const std::string head = "name: real\nrobots:\n  - {name: Jade, log: run.log";
  const auto error = [&](const std::string& robot) { return ErrorOf(dir, head + robot + "}\n"); };
  CHECK(error(", form: 3").find("robots[0].form") != std::string::npos);  // unknown key
  CHECK(error(", pose: [1, 2, 0]").find("robots[0].pose") != std::string::npos);
  CHECK(error(", route: [[1, 2]]").find("robots[0].route") != std::string::npos);
  CHECK(error(", from: -1").find("robots[0].from") != std::string::npos);
  CHECK(error(", from: abc").find("robots[0].from") != std::string::npos);
  CHECK(error(", from: 20, to: 10").find("robots[0].to") != std::string::npos);
  const std::string missing =
      ErrorOf(dir, "name: real\nrobots:\n  - {name: Jade, log: missing.log}\n");
  CHECK(missing.find("robots[0].log") != std::string::npos);
  CHECK(missing.find("missing.log") != std::string::npos);
  CHECK(ErrorOf(dir, "name: real\nrobots:\n  - {name: Jade, log: [a]}\n").find("robots[0].log") !=
        std::string::npos);
}

TEST_CASE("scenario: a team mixing log and simulated robots is refused, only logs skip the plan") {
  ScenarioDir dir;
  dir.Write("FLASER\n", "run.log");
  const std::string mixed =
      "name: m\nfloor_plan: {image: plan.pgm, resolution: 0.05}\nrobots:\n"
      "  - {name: Jade, pose: [2.0, 3.0, 0.0]}\n  - {name: Mars, log: run.log}\n";
  CHECK(ErrorOf(dir, mixed).find("'robots'") != std::string::npos);
  const std::string simulated = "name: sim\nrobots:\n  - {name: Jade, pose: [1, 1, 0]}\n";
  CHECK(ErrorOf(dir, simulated).find("floor_plan") != std::string::npos);
}

}  // namespace
}  // namespace mrslam::sim
