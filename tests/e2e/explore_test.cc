// Whole runs: SLAM, merging, navigation and the decision-maker exploring the small scenarios
// by themselves, over LCM inside this binary's own network namespace.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "run_scenario.h"
#include "tests/data_dir.h"

namespace {

namespace fs = std::filesystem;

nlohmann::json Explore(const std::string& scenario, std::string* out_dir) {
  const mrslam::e2e::ScenarioRun run = mrslam::e2e::RunScenarioFile(scenario, "mrslam_explore_");
  *out_dir = run.out_dir;
  INFO("log: " << run.log_path);
  CHECK(run.exit_code == 0);  // 0: the run finished by itself
  return run.report;
}

void CheckExplored(const nlohmann::json& report, size_t robots) {
  REQUIRE(report.is_object());
  CHECK(report["finished"] == true);
  CHECK(report["end_reason"] == "finished");
  REQUIRE(report["coverage"].is_number());
  CHECK(report["coverage"].get<double>() >= 0.95);
  CHECK(report["exploration_time_s"].get<double>() < report["time_limit_s"].get<double>());
  CHECK(report["robots"].size() == robots);
  // No robot was ever placed in the global map more than 0.5 m or 5 degrees from the truth
  // beyond what its and the reference robot's SLAM drift explain.
  CHECK(report["merge"]["wrong_merges"] == 0);
  for (const auto& robot : report["robots"]) {
    INFO(robot.dump());
    CHECK(robot["state"].is_string());
    CHECK(robot["state"] != "failure");
  }
}

TEST_CASE("one robot explores the small flat by itself") {
  std::string out;
  const auto report = Explore("small_one.yaml", &out);
  CheckExplored(report, 1);
}

TEST_CASE("two robots explore the small flat") {
  std::string out;
  const auto report = Explore("small_two.yaml", &out);
  CheckExplored(report, 2);
}

TEST_CASE("three robots explore the small flat") {
  std::string out;
  const auto report = Explore("small.yaml", &out);
  CheckExplored(report, 3);
  CHECK(fs::exists(out + "/report.md"));
  CHECK(fs::exists(out + "/maps/Jade.pgm"));
  CHECK(fs::exists(out + "/maps/transforms.json"));
}

TEST_CASE("a robot that starts late still joins the exploration") {
  std::string out;
  const auto report = Explore("small_delayed.yaml", &out);
  CheckExplored(report, 2);
  // Luna started 15 s late; it still drove, and its map joined Jade's.
  CHECK(report["robots"][1]["distance_m"].get<double>() > 0.5);
  CHECK(report["robots"][1]["merged"] == true);
}

TEST_CASE("robots in different rooms facing opposite ways explore the flat") {
  std::string out;
  const auto report = Explore("small_opposite.yaml", &out);
  CheckExplored(report, 2);
  // Their maps met: both are in the global map, each within 0.3 m of where it truly is.
  for (const auto& robot : report["robots"]) {
    INFO(robot.dump());
    CHECK(robot["merged"] == true);
    REQUIRE(robot["placement_error_m"].is_number());
    CHECK(robot["placement_error_m"].get<double>() < 0.3);
  }
}

TEST_CASE("two separate buildings finish with two maps and no merge") {
  std::string out;
  const auto report = Explore("two_buildings.yaml", &out);
  CheckExplored(report, 2);
  for (const auto& robot : report["robots"]) CHECK(robot["merged"] == false);
  CHECK(report["merge"]["global_group"] == "");
  CHECK(fs::exists(out + "/maps/Jade.pgm"));
  CHECK(fs::exists(out + "/maps/Luna.pgm"));
  CHECK_FALSE(fs::exists(out + "/maps/merged.pgm"));
}

TEST_CASE("a closet behind a slot too narrow for the robots is left, and the run still ends") {
  std::string out;
  const auto report = Explore("small_narrow.yaml", &out);
  CheckExplored(report, 2);
  CHECK(report["stuck_near_start"]["robots"] == 0);
  // The end came with no frontier offered, and the closet's (x 6.6..8, y 4.4..6 m in the
  // world, tools/make_floor_plans.py) listed as too narrow for the disc.
  const auto& frontiers = report["frontiers_at_end"];
  INFO(frontiers.dump());
  CHECK(frontiers["offered"] == 0);
  bool closet_left = false;
  for (const auto& f : frontiers["left_items"]) {
    const double x = f["world_x"].get<double>(), y = f["world_y"].get<double>();
    if (x > 6.6 && x < 8.0 && y > 4.4 && y < 6.0) closet_left = f["reason"] == "too_narrow";
  }
  CHECK(closet_left);
  CHECK(frontiers["left"].get<size_t>() == frontiers["left_items"].size());
  std::ifstream md(out + "/report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  CHECK(text.find("## Frontiers at the end") != std::string::npos);
}

TEST_CASE("a robot that starts boxed in at a desk crawls out and explores") {
  std::string out;
  const auto report = Explore("small_clutter.yaml", &out);
  CheckExplored(report, 2);
  CHECK(report["stuck_near_start"]["robots"] == 0);
  const auto& jade = report["robots"][0];
  INFO(jade.dump());
  CHECK(jade["left_start"] == true);
  CHECK(jade["distance_m"].get<double>() > 2.0);
  CHECK(jade["merged"] == true);
}

// Two robots started far apart on a floor plan made from a real map (as
// scenarios/real_plans/ makes them), run for `seconds` of simulated time.
nlohmann::json TwoRobotsFarApart(const std::string& name, const std::string& map, double seconds) {
  const fs::path scenario =
      fs::temp_directory_path() / (name + "_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(scenario) << "name: " << name << "\n"
                          << "floor_plan: {image: data:" << map
                          << ", unknown_as_wall: true, despeckle_cells: 40}\n"
                          << "robots:\n"
                          << "  - {name: Jade, pose: far_apart}\n"
                          << "  - {name: Luna, pose: far_apart}\n"
                          << "time_limit: " << seconds << "\n"
                          << "seed: 1\n";
  setenv("MRSLAM_DATA_DIR", mrslam::testing::DataDir().c_str(), 1);
  const mrslam::e2e::ScenarioRun run =
      mrslam::e2e::RunMrslam(scenario.string() + " --without render", "mrslam_far_" + name);
  fs::remove(scenario);
  INFO("log: " << run.log_path);
  CHECK(run.exit_code == 1);  // 1: ended by the time limit
  REQUIRE(run.report.is_object());
  CHECK(run.report["end_reason"] == "time_limit");
  return run.report;
}

// Every robot whose own map shares at least 10 m^2 with a teammate's (at the true
// placements) is in the global map, near where it truly is, and no merge was ever wrong.
void CheckOverlappingMapsMerged(const nlohmann::json& report) {
  CHECK(report["merge"]["wrong_merges"] == 0);
  int overlapping = 0;
  for (const auto& robot : report["robots"]) {
    INFO(robot.dump());
    REQUIRE(robot["overlap_with_team_m2"].is_number());
    if (robot["overlap_with_team_m2"].get<double>() < 10.0) continue;
    ++overlapping;
    CHECK(robot["merged"] == true);
    REQUIRE(robot["placement_error_m"].is_number());
    CHECK(robot["placement_error_m"].get<double>() < 0.5);
  }
  // Else the run proves nothing: the two maps must have met.
  CHECK(overlapping == 2);
}

TEST_CASE("two robots started far apart on a real floor plan of corridors merge their maps") {
  const std::string map = "maps/mit_building31/building_31.yaml";
  if (mrslam::testing::SkipWithoutData(map)) return;
  CheckOverlappingMapsMerged(TwoRobotsFarApart("mit_building31_two", map, 200.0));
}

TEST_CASE("two robots started far apart on a real floor plan of a lab merge their maps") {
  const std::string map = "maps/intel_lab/intel.yaml";
  if (mrslam::testing::SkipWithoutData(map)) return;
  CheckOverlappingMapsMerged(TwoRobotsFarApart("intel_lab_two", map, 480.0));
}

// Opt-in (ctest -L large): about ten minutes of wall time on two cores.
TEST_CASE("six robots explore a 400 square metre real floor plan", "[.][large]") {
  if (mrslam::testing::SkipWithoutData("maps/ut_gdc3/3.yaml")) return;
  std::string out;
  const auto report = Explore("real_plans/ut_gdc3_despeckled.yaml", &out);
  CheckExplored(report, 6);
  CHECK(report["coverage"].get<double>() >= 0.97);
  CHECK(report["stuck_near_start"]["robots"] == 0);
  for (const auto& robot : report["robots"]) {
    INFO(robot["name"]);
    CHECK(robot["merged"] == true);
  }
}

}  // namespace
