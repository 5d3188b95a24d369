// End-to-end runs of `mrslam run` over LCM, inside this binary's own network namespace.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_scenario.h"

namespace {

namespace fs = std::filesystem;

using RunResult = mrslam::e2e::ScenarioRun;

RunResult RunMrslam(const std::string& arguments, const std::string& tag) {
  return mrslam::e2e::RunMrslam(arguments, "mrslam_e2e_" + tag);
}

std::string Scenario(const std::string& name) { return mrslam::e2e::ScenarioPath(name); }

TEST_CASE("wander run on the small scenario writes a complete report") {
  // The launcher gets a fresh port of its own: clear the namespace's URL so it picks one.
  unsetenv("MRSLAM_LCM_URL");
  const RunResult run = RunMrslam(Scenario("small.yaml") +
                                      " --controller wander --time-limit 20 "
                                      "--without slam,merge",
                                  "wander");
  // The wanderer never finishes exploring, so the time limit ends the run: exit code 1.
  CHECK(run.exit_code == 1);
  REQUIRE(run.report.is_object());
  const auto& r = run.report;
  CHECK(r["scenario"] == "small");
  CHECK(r["seed"] == 1);
  CHECK(r["finished"] == false);
  CHECK(r["end_reason"] == "time_limit");
  CHECK(r["sim_time_s"].get<double>() == Approx(20.0));
  CHECK(r["realtime_factor"].get<double>() > 0.0);
  CHECK(r["wall_time_s"].get<double>() > 0.0);
  CHECK(r["sim"]["ticks"] == 201);
  CHECK(r["sim"]["dropped_participants"].empty());
  // Every tick's wait is timed, and each participant acknowledged every tick it was asked.
  const nlohmann::json& lockstep = r["sim"]["lockstep"];
  CHECK(lockstep["ticks"] == 201);
  CHECK(lockstep["wait_s"].get<double>() > 0.0);
  CHECK(lockstep["wait_s"].get<double>() < r["wall_time_s"].get<double>());
  double last_shares = 0.0;
  for (const auto& p : lockstep["participants"]) {
    INFO("participant " << p["name"]);
    CHECK(p["acks"].get<int>() > 150);
    CHECK(p["p95_ms"].get<double>() >= p["median_ms"].get<double>());
    last_shares += p["last_share"].get<double>();
  }
  CHECK(last_shares == Approx(1.0));
  REQUIRE(r["robots"].size() == 3);
  for (const auto& robot : r["robots"]) {
    INFO("robot " << robot["name"]);
    CHECK(robot["distance_m"].get<double>() > 2.0);  // everyone drove
    CHECK(robot["collisions"].get<int>() >= 0);
    REQUIRE(robot["final_pose"].size() == 3);
  }
  // The launcher listens in lockstep, so it heard every scan: 10 Hz for 20 s, plus t = 0.
  CHECK(r["channels"]["JADE_SCAN"]["messages"] == 201);
  CHECK(r["channels"]["MARS_ODOM"]["messages"] == 1001);
  // A tick not acknowledged in time is sent again (a loaded machine), so the clock channel
  // carries each tick once plus the re-sent ones.
  CHECK(r["channels"]["SIM_CLOCK"]["messages"].get<int>() ==
        201 + r["sim"]["resent_ticks"].get<int>());
  CHECK(r["lcm_url"].get<std::string>().find("ttl=0") != std::string::npos);
  CHECK(fs::exists(run.out_dir + "/logs/sim.log"));
  // No decide ran: there is no last round to report frontiers of.
  CHECK(r["frontiers_at_end"].is_null());
}

TEST_CASE("two lockstep runs with the same seed end in the same poses") {
  unsetenv("MRSLAM_LCM_URL");
  const std::string args = Scenario("small.yaml") +
                           " --controller wander --time-limit 8 "
                           "--without slam,merge";
  const RunResult a = RunMrslam(args, "det_a");
  const RunResult b = RunMrslam(args, "det_b");
  const RunResult c = RunMrslam(args + " --seed 2", "det_c");
  REQUIRE(a.report.is_object());
  REQUIRE(b.report.is_object());
  REQUIRE(c.report.is_object());
  CHECK(a.report["run_id"] != b.report["run_id"]);
  for (size_t i = 0; i < 3; ++i) {
    CHECK(a.report["robots"][i]["final_pose"] == b.report["robots"][i]["final_pose"]);
    CHECK(a.report["robots"][i]["distance_m"] == b.report["robots"][i]["distance_m"]);
  }
  CHECK(a.report["robots"][0]["final_pose"] != c.report["robots"][0]["final_pose"]);
}

TEST_CASE("a bad scenario exits 2 with an error naming the file") {
  unsetenv("MRSLAM_LCM_URL");
  const std::string dir =
      (fs::temp_directory_path() / ("mrslam_e2e_input_" + std::to_string(getpid()))).string();
  fs::create_directories(dir);
  fs::copy_file(Scenario("small.png"), dir + "/small.png", fs::copy_options::overwrite_existing);
  std::ofstream(dir + "/bad.yaml")
      << "name: bad\nfloor_plan: {image: small.png, resolution: 0.05}\n"
         "robots:\n  - {name: Jade, pose: [1.0, 1.0, 0.0]}\n"
         "time_limt: 10\n";
  const RunResult run = RunMrslam(dir + "/bad.yaml", "bad");
  CHECK(run.exit_code == 2);
  std::ifstream log(run.out_dir + ".log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(text.find("bad.yaml") != std::string::npos);
  CHECK(text.find("time_limt") != std::string::npos);
}

}  // namespace

namespace {

// Processes whose command line mentions `needle`.
int CountProcessesMentioning(const std::string& needle) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(needle) != std::string::npos) ++count;
  }
  return count;
}

TEST_CASE("Ctrl-C stops every process of the run and still writes the report") {
  unsetenv("MRSLAM_LCM_URL");
  const std::string out =
      (fs::temp_directory_path() / ("mrslam_e2e_sigint_" + std::to_string(getpid()))).string();
  fs::remove_all(out);
  const std::string launcher = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam";
  const std::string scenario = Scenario("small.yaml");
  const pid_t pid = fork();
  if (pid == 0) {
    execl(launcher.c_str(), launcher.c_str(), "run", scenario.c_str(), "--controller", "wander",
          "--realtime", "1", "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the sim is up (it writes its log), then interrupt.
  for (int i = 0; i < 200 && CountProcessesMentioning(out + "/logs/sim_summary") == 0; ++i) {
    usleep(50000);
  }
  CHECK(CountProcessesMentioning(out + "/logs/sim_summary") == 1);
  usleep(300000);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK(CountProcessesMentioning(out) == 0);  // no orphans
  std::ifstream in(out + "/report.json");
  REQUIRE(in);
  nlohmann::json report;
  in >> report;
  CHECK(report["end_reason"] == "interrupted");
  CHECK(report["finished"] == false);
}

}  // namespace
