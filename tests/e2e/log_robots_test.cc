// Log robots in `mrslam run` (issue 18): mrslam-logplay plays stretches of a real log in place
// of the simulator, and the SLAM, merger and report run as for simulated robots.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "datasets/carmen_log.h"
#include "tests/data_dir.h"
#include "tests/e2e/run_scenario.h"

namespace {

namespace fs = std::filesystem;

constexpr char kLog[] = "logs/intel-corrected.log.gz";

// Two robots on overlapping minutes of the Intel log, the second starting 40 s of the log
// further on and 10 s later in the run.
std::string WriteScenario(const fs::path& dir) {
  fs::create_directories(dir);
  const std::string log = mrslam::testing::DataFile(kLog);
  std::ofstream(dir / "short_intel.yaml")
      << "name: short_intel\n"
      << "robots:\n"
      << "  - {name: Jade, log: " << log << ", from: 0, to: 80}\n"
      << "  - {name: Luna, log: " << log << ", from: 40, to: 120, start_delay: 10}\n"
      << "time_limit: 400\n"
      << "logplay: {settle_time: 15}\n";
  return (dir / "short_intel.yaml").string();
}

TEST_CASE("real log robots: two stretches of the Intel log play, map and end on their own") {
  if (mrslam::testing::SkipWithoutData(kLog)) return;
  const fs::path dir = fs::temp_directory_path() / ("mrslam_e2e_logs_" + std::to_string(getpid()));
  const std::string scenario = WriteScenario(dir);
  const mrslam::e2e::ScenarioRun run =
      mrslam::e2e::RunMrslam(scenario + " --without render", "mrslam_e2e_log_robots");
  INFO("launcher output: " << run.log_path);
  CHECK(run.exit_code == 0);
  REQUIRE(run.report.is_object());
  const auto& r = run.report;
  CHECK(r["end_reason"] == "finished");
  CHECK(r["controller"] == "log");
  // The run ends after the later stretch (Luna's: 10 s + its 80 s of log) plus the settle time.
  const mrslam::datasets::CarmenLog log =
      mrslam::datasets::ReadCarmenLog(mrslam::testing::DataFile(kLog));
  const auto jade = mrslam::datasets::SelectStretch(log, 0, 80);
  const auto luna = mrslam::datasets::SelectStretch(log, 40, 120);
  REQUIRE(luna.size() >= 2);
  const double luna_end = 10.0 + luna.back().time - luna.front().time;
  CHECK(r["sim_time_s"].get<double>() >= luna_end + 15.0 - 0.01);
  CHECK(r["sim_time_s"].get<double>() < luna_end + 15.0 + 0.2);
  // Every scan of each stretch went out once, and each robot's SLAM published maps.
  CHECK(r["channels"]["JADE_SCAN"]["messages"] == jade.size());
  CHECK(r["channels"]["LUNA_SCAN"]["messages"] == luna.size());
  CHECK(r["channels"]["JADE_MAP"]["messages"].get<int>() > 0);
  CHECK(r["channels"]["LUNA_MAP"]["messages"].get<int>() > 0);
  CHECK_FALSE(r["channels"].contains("JADE_CMD"));  // no navigation for log robots
  for (const auto& p : r["processes"]) {
    CHECK(p["name"].get<std::string>().rfind("nav_", 0) != 0);
    CHECK(p["name"] != "decide");
  }
  REQUIRE(r["robots"].size() == 2);
  const std::vector<mrslam::datasets::LogScan>* stretches[] = {&jade, &luna};
  for (size_t i = 0; i < 2; ++i) {
    const auto& robot = r["robots"][i];
    INFO("robot " << robot["name"]);
    // Its start is the reference pose of its stretch's first scan; it moved as the log did.
    const mrslam::Rigid2 start = stretches[i]->front().reference_pose;
    CHECK(robot["start_pose"][0].get<double>() == Approx(start.x()).margin(1e-9));
    CHECK(robot["start_pose"][1].get<double>() == Approx(start.y()).margin(1e-9));
    CHECK(robot["distance_m"].get<double>() > 1.0);
    CHECK(std::isfinite(robot["ate_rmse_m"].get<double>()));
    // A merged robot has a placement error, one that is not merged has none.
    CHECK(robot["merged"].get<bool>() == robot["placement_error_m"].is_number());
    if (robot["coverage"].is_number()) CHECK(robot["coverage"].get<double>() <= 1.0);
  }
  // Coverage is scored against the reference map of the stretches.
  REQUIRE(r["coverage"].is_number());
  CHECK(r["coverage"].get<double>() > 0.0);
  CHECK(r["coverage"].get<double>() <= 1.0);
  CHECK(r["merge"]["wrong_merges"].is_number());
  fs::remove_all(dir);
}

}  // namespace
