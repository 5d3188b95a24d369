// Reliability: whole runs on the small flat with one injected fault each (a robot killed or
// failing, message loss, merge or decide killed and restarted), over LCM inside this
// binary's own network namespace. Each must still end by itself with the flat explored, and
// its report must tell what happened. The promises are listed in README.md, "Faults".
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "run_scenario.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The documented timeout after which decide treats a silent robot as failed
// (decide/README.md; DeciderOptions::status_timeout_s).
constexpr double kStatusTimeoutS = 5.0;

json Run(const std::string& scenario, std::string* out_dir = nullptr) {
  const mrslam::e2e::ScenarioRun run = mrslam::e2e::RunScenarioFile(scenario, "mrslam_fault_");
  if (out_dir != nullptr) *out_dir = run.out_dir;
  INFO("log: " << run.log_path);
  CHECK(run.exit_code == 0);  // 0: the run finished by itself
  REQUIRE(run.report.is_object());
  return run.report;
}

void CheckFinished(const json& report) {
  CHECK(report["finished"] == true);
  CHECK(report["end_reason"] == "finished");
  REQUIRE(report["coverage"].is_number());
  CHECK(report["coverage"].get<double>() >= 0.95);
}

// The entry of report[list] whose "name" is `name` (robots, processes).
const json& Named(const json& report, const std::string& list, const std::string& name) {
  for (const auto& entry : report[list]) {
    if (entry["name"] == name) return entry;
  }
  FAIL("no " << name << " in the report's " << list);
  static const json none;
  return none;
}

const json& Robot(const json& report, const std::string& name) {
  return Named(report, "robots", name);
}

const json& Process(const json& report, const std::string& name) {
  return Named(report, "processes", name);
}

// The first fault event of this kind and subject, or null.
json Fault(const json& report, const std::string& kind, const std::string& subject) {
  for (const auto& f : report["faults"]) {
    if (f["kind"] == kind && f["subject"] == subject) return f;
  }
  return nullptr;
}

void CheckOthersHealthy(const json& report, const std::string& failed) {
  for (const auto& r : report["robots"]) {
    if (r["name"] == failed) continue;
    INFO(r.dump());
    CHECK(r["state"] != "failure");
  }
}

TEST_CASE("a killed robot is marked failed, its map stays merged, the others finish") {
  std::string out;
  const json report = Run("fault_robot_killed.yaml", &out);
  CheckFinished(report);
  INFO(report["faults"].dump());
  // Both of Luna's processes were killed at t = 8 s and stayed down.
  for (const std::string process : {"slam_Luna", "nav_Luna"}) {
    const json killed = Fault(report, "process_killed", process);
    REQUIRE(killed.is_object());
    CHECK(killed["t"].get<double>() == Approx(8.0).margin(0.11));
    CHECK(Process(report, process)["killed_by_fault"] == true);
    CHECK(Process(report, process)["restarts"] == 0);
  }
  // decide gave up on her once she was silent for its timeout (rounds are 1 s apart).
  const json failed = Fault(report, "robot_failed", "Luna");
  REQUIRE(failed.is_object());
  CHECK(failed["source"] == "decide");
  // Its last status may be from the tick before the kill (0.1 s).
  const double after = failed["t"].get<double>() - 8.0;
  CHECK(after >= kStatusTimeoutS - 0.11);
  CHECK(after <= kStatusTimeoutS + 1.5);
  CHECK(Robot(report, "Luna")["state"] == "failure");
  CheckOthersHealthy(report, "Luna");
  // What she mapped before is still placed in the global map.
  CHECK(Robot(report, "Luna")["merged"] == true);
  CHECK(fs::exists(out + "/maps/Luna.pgm"));
}

TEST_CASE("a robot whose status goes to failure is marked failed and the others finish") {
  const json report = Run("fault_robot_failed.yaml");
  CheckFinished(report);
  INFO(report["faults"].dump());
  CHECK(Fault(report, "failure_injected", "Luna").is_object());
  const json failed = Fault(report, "robot_failed", "Luna");
  REQUIRE(failed.is_object());
  // A reported failure needs no timeout: the next round after t = 8 s.
  CHECK(failed["t"].get<double>() >= 8.0);
  CHECK(failed["t"].get<double>() <= 9.5);
  CHECK(Robot(report, "Luna")["state"] == "failure");
  CheckOthersHealthy(report, "Luna");
  // Its processes stayed up to the end.
  CHECK(Process(report, "nav_Luna")["killed_by_fault"] == false);
  CHECK(Process(report, "slam_Luna")["killed_by_fault"] == false);
  CHECK(report["processes_ended_early"].empty());
}

TEST_CASE(
    "10 % message loss on scans, maps and statuses: the run finishes, counts it, repeats it") {
  const json report = Run("fault_drops.yaml");
  CheckFinished(report);
  const json& messages = report["messages"];
  INFO(messages.dump());
  const std::set<std::string> expected = {"JADE_SCAN", "JADE_MAP", "JADE_STATUS",
                                          "LUNA_SCAN", "LUNA_MAP", "LUNA_STATUS"};
  uint64_t dropped = 0, recovered = 0, delivered = 0;
  for (const auto& [channel, counts] : messages["by_channel"].items()) {
    CHECK(expected.count(channel) == 1);  // no other channel loses anything
    const uint64_t d = counts["dropped"];
    const uint64_t r = counts["recovered"];
    CHECK(r <= d);  // only drops after the channel's last message can stay unrecovered
    dropped += d;
    recovered += r;
    delivered += report["channels"][channel]["messages"].get<uint64_t>();
  }
  CHECK(messages["by_channel"].size() == expected.size());
  CHECK(messages["dropped"] == dropped);
  CHECK(messages["recovered"] == recovered);
  CHECK(recovered > 0);
  // The share lost is the configured 10 %, within binomial noise on several hundred messages.
  REQUIRE(dropped + delivered > 0);
  const double share = static_cast<double>(dropped) / static_cast<double>(dropped + delivered);
  CHECK(share > 0.05);
  CHECK(share < 0.15);
  CHECK(report["sim"]["dropped_participants"].empty());  // lockstep never gave up on anyone
  // Drops are seeded: the same scenario and seed lose the same messages.
  const json again = Run("fault_drops.yaml");
  CHECK(again["messages"] == messages);
  CHECK(again["sim_time_s"] == report["sim_time_s"]);
}

void CheckRestarted(const json& report, const std::string& process, double killed_at,
                    double restart_after) {
  INFO(report["faults"].dump());
  const json killed = Fault(report, "process_killed", process);
  const json restarted = Fault(report, "process_restarted", process);
  REQUIRE(killed.is_object());
  REQUIRE(restarted.is_object());
  CHECK(killed["t"].get<double>() == Approx(killed_at).margin(0.11));
  CHECK(restarted["t"].get<double>() >= killed_at + restart_after - 1e-6);
  CHECK(Process(report, process)["restarts"] == 1);
  CHECK(Process(report, process)["cpu_s"].get<double>() > 0.0);  // both of its runs, summed
  CHECK(report["sim"]["dropped_participants"].empty());          // it rejoined with a hello
}

TEST_CASE("merge killed and restarted mid-run: it merges again and the run finishes") {
  const json report = Run("fault_merge_restart.yaml");
  CheckFinished(report);
  CheckRestarted(report, "merge", 6.0, 4.0);
  // The new merger placed both robots again from the maps it received after its start.
  CHECK(Robot(report, "Jade")["merged"] == true);
  CHECK(Robot(report, "Luna")["merged"] == true);
}

TEST_CASE("merge restarted after a robot died: the dead robot's map stays merged") {
  const json report = Run("fault_dead_robot_merge_restart.yaml");
  CheckFinished(report);
  CheckRestarted(report, "merge", 14.0, 3.0);
  INFO(report["robots"].dump());
  // Luna sent her last map before t = 8 s; the restarted merger has it from its checkpoint.
  for (const std::string robot : {"Jade", "Luna", "Mars"}) {
    INFO(robot);
    CHECK(Robot(report, robot)["merged"] == true);
    REQUIRE(Robot(report, robot)["placement_error_m"].is_number());
    CHECK(Robot(report, robot)["placement_error_m"].get<double>() < 0.3);
  }
  CHECK(report["merge"]["wrong_merges"] == 0);
}

TEST_CASE("a robot's SLAM killed and restarted continues in its frame: its figures stay true") {
  std::string out_dir;
  const json report = Run("fault_slam_restart.yaml", &out_dir);
  CheckFinished(report);
  CheckRestarted(report, "slam_Luna", 12.0, 2.0);
  std::ifstream log(fs::path(out_dir) / "logs" / "slam_Luna.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(text.find("slam_Luna: restored ") != std::string::npos);
  // Scored against ground truth from her start: a new map frame at the restart would be metres
  // off (she had driven away from her start), and a wrong merge would show in placement.
  const json& luna = Robot(report, "Luna");
  INFO(luna.dump());
  CHECK(luna["merged"] == true);
  REQUIRE(luna["ate_rmse_m"].is_number());
  CHECK(luna["ate_rmse_m"].get<double>() < 0.1);
  REQUIRE(luna["placement_error_m"].is_number());
  CHECK(luna["placement_error_m"].get<double>() < 0.1);
  CHECK(report["merge"]["wrong_merges"] == 0);
}

// The combined faults of issue #25 on the office: 30 % loss, a robot killed, then the merger,
// decide and a SLAM killed and restarted. Nothing any robot mapped may be lost, and the report
// must stay true to ground truth for every robot.
TEST_CASE("combined faults on the office: every robot merged, figures true, 97 % covered") {
  std::string out_dir;
  const json report = Run("fault_combined_office.yaml", &out_dir);
  CheckFinished(report);
  CHECK(report["coverage"].get<double>() >= 0.97);
  CheckRestarted(report, "merge", 60.0, 5.0);
  CheckRestarted(report, "decide", 80.0, 3.0);
  INFO(report["faults"].dump());
  CHECK(Fault(report, "process_restarted", "slam_Mars").is_object());
  CHECK(report["merge"]["wrong_merges"] == 0);
  const std::string group = report["merge"]["global_group"].get<std::string>();
  INFO("final global group " << group << "; robots " << report["robots"].dump());
  for (const std::string robot : {"Jade", "Luna", "Mars"}) {
    INFO(robot);
    // Luna died at 40 s, before the merger's restart: only its checkpoint still has her map.
    CHECK(group.find(robot) != std::string::npos);
    CHECK(Robot(report, robot)["merged"] == true);
    REQUIRE(Robot(report, robot)["ate_rmse_m"].is_number());
    REQUIRE(Robot(report, robot)["placement_error_m"].is_number());
    // A run without faults places and tracks each robot within a few cm; a SLAM that came back
    // in a new frame, or a wrong merge, would be metres off.
    CHECK(Robot(report, robot)["ate_rmse_m"].get<double>() < 0.1);
    CHECK(Robot(report, robot)["placement_error_m"].get<double>() < 0.1);
  }
  std::ifstream log(fs::path(out_dir) / "logs" / "slam_Mars.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(text.find("slam_Mars: restored ") != std::string::npos);
}

TEST_CASE("decide killed and restarted mid-run: it decides again and the run finishes") {
  const json report = Run("fault_decide_restart.yaml");
  // Only the restarted decide can have declared the end.
  CheckFinished(report);
  CheckRestarted(report, "decide", 6.0, 4.0);
  CHECK(Fault(report, "robot_failed", "Jade").is_null());
  CHECK(Fault(report, "robot_failed", "Luna").is_null());
}

TEST_CASE("restart on-failure starts killed merge and decide again and the run finishes") {
  const json report = Run("fault_restart_on_failure.yaml");
  CheckFinished(report);
  INFO(report["faults"].dump());
  for (const std::string process : {"merge", "decide"}) {
    const json restarted = Fault(report, "process_restarted", process);
    REQUIRE(restarted.is_object());
    CHECK(restarted["detail"].get<std::string>().find("on-failure") != std::string::npos);
    CHECK(Process(report, process)["restarts"] == 1);
  }
  CHECK(report["sim"]["dropped_participants"].empty());
}

TEST_CASE("a bad faults section stops the run before it starts, naming the key") {
  const fs::path dir = fs::temp_directory_path() / ("mrslam_fault_bad_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path scenario = dir / "bad.yaml";
  std::ofstream(scenario) << "name: bad\nfloor_plan: {image: " << MRSLAM_SOURCE_DIR
                          << "/scenarios/small.png, resolution: 0.05}\n"
                             "robots:\n  - {name: Jade, pose: [1.0, 1.0, 0.0]}\n"
                             "faults:\n  events:\n    - {at: 5, kill: Jade}\n    - {at: soon, "
                             "fail: Jade}\n";
  const mrslam::e2e::ScenarioRun run =
      mrslam::e2e::RunMrslam(scenario.string(), "mrslam_fault_bad_run");
  CHECK(run.exit_code == 2);
  const std::string log = run.log_path;
  std::ifstream in(log);
  const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(output.find(scenario.string() + ": key 'faults.events[1].at': expected") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out" / "report.json"));
  fs::remove_all(dir);
}

}  // namespace
