// mrslam-sim's lockstep clock over real LCM (inside this binary's own network namespace),
// against a fake participant that is slow and then silent.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mrslam/laser_scan_t.hpp>
#include <mrslam/odometry_t.hpp>
#include <mrslam/velocity_cmd_t.hpp>
#include <nlohmann/json.hpp>
#include <thread>

#include "lcmio/channels.h"
#include "lcmio/node.h"
#include "tests/child_process.h"

namespace {

namespace lcmio = mrslam::lcmio;

namespace fs = std::filesystem;

using mrslam::testing::StartProgram;
using mrslam::testing::WaitExit;

// A fresh folder with s.yaml: Jade at (1, 1) facing +x in the small flat, plus `extra` keys.
fs::path OneRobotScenario(const std::string& tag, const std::string& name,
                          const std::string& extra) {
  const fs::path dir =
      fs::temp_directory_path() / ("mrslam_" + tag + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(std::string(MRSLAM_SOURCE_DIR) + "/scenarios/small.png", dir / "small.png",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "s.yaml") << "name: " << name
                                << "\n"
                                   "floor_plan: {image: small.png, resolution: 0.05}\n"
                                   "robots: [{name: Jade, pose: [1.0, 1.0, 0.0]}]\n"
                                << extra;
  return dir;
}

TEST_CASE("lockstep: the sim waits for a slow participant and drops a silent one") {
  const fs::path dir = OneRobotScenario("lockstep", "lockstep",
                                        "time_limit: 3\n"
                                        "sim: {participant_timeout: 1.0}\n");
  const std::string url = lcmio::ResolveLcmUrl("");
  const std::string summary = (dir / "summary.json").string();
  const pid_t sim =
      StartProgram({std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam-sim", (dir / "s.yaml").string(),
                    "--expect=fake", "--summary=" + summary, "--lcm-url=" + url, "--run-id=5",
                    "--controller=wander"});

  lcmio::NodeOptions options;
  options.name = "fake";
  options.lcm_url = url;
  options.run_id = 5;
  lcmio::Node fake(options);
  std::vector<int64_t> ticks_seen;
  std::vector<int64_t> scan_utimes;
  bool scan_after_tick = false;
  constexpr int kSlowTicks = 8;
  fake.Subscribe<mrslam::laser_scan_t>(
      lcmio::ScanChannel("Jade"), [&](const mrslam::laser_scan_t& scan) {
        scan_utimes.push_back(scan.utime);
        // A scan stamped after the last tick while we hold it
        // back would mean the sim did not wait.
        if (!ticks_seen.empty() && ticks_seen.size() <= kSlowTicks &&
            scan.utime > (ticks_seen.back() + 1) * 100000) {
          scan_after_tick = true;
        }
      });
  fake.OnTick([&](const mrslam::clock_tick_t& tick) {
    ticks_seen.push_back(tick.tick);
    // Slow: 0.2 s per tick (well below the 1 s timeout) for the first ticks.
    if (ticks_seen.size() <= kSlowTicks)
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
  });
  // Take part until kSlowTicks ticks, then go silent (stop handling and acking).
  fake.SendHello();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (ticks_seen.size() < kSlowTicks && std::chrono::steady_clock::now() < give_up) {
    fake.SpinOnce(20);
  }
  const int exit_code = WaitExit(sim);
  CHECK(exit_code == 0);

  // While it answered, the fake saw every tick in order, none skipped: the sim waited.
  REQUIRE(ticks_seen.size() >= kSlowTicks);
  for (size_t i = 0; i < ticks_seen.size(); ++i) CHECK(ticks_seen[i] == static_cast<int64_t>(i));
  CHECK_FALSE(scan_after_tick);

  std::ifstream in(summary);
  REQUIRE(in);
  nlohmann::json s;
  in >> s;
  CHECK(s["end_reason"] == "time_limit");
  CHECK(s["ticks"] == 31);  // 3 s at 0.1 s per tick, and t = 0
  REQUIRE(s["dropped_participants"].size() == 1);
  CHECK(s["dropped_participants"][0] == "fake");
  fs::remove_all(dir);
}

TEST_CASE("run isolation: messages of another run never reach the sim") {
  const fs::path dir = OneRobotScenario("lockstep_run", "isolation", "time_limit: 1.5\n");
  const std::string url = lcmio::ResolveLcmUrl("");
  const std::string summary = (dir / "summary.json").string();
  // An intruder of run 99 that says hello and would stall the clock if it were listed.
  lcmio::NodeOptions options;
  options.name = "intruder";
  options.lcm_url = url;
  options.run_id = 99;
  lcmio::Node intruder(options);
  const pid_t sim =
      StartProgram({std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam-sim", (dir / "s.yaml").string(),
                    "--summary=" + summary, "--lcm-url=" + url, "--run-id=6", "--realtime=1"});
  // The intruder talks for as long as the sim runs, however slowly it starts.
  int status = 0;
  while (waitpid(sim, &status, WNOHANG) == 0) {
    intruder.SendHello();
    intruder.SpinOnce(20);
  }
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  std::ifstream in(summary);
  REQUIRE(in);
  nlohmann::json s;
  in >> s;
  CHECK(s["end_reason"] == "time_limit");
  CHECK(s["foreign_messages"].get<int>() > 0);
  CHECK(s["dropped_participants"].empty());
  // The intruder heard nothing of run 6 either.
  CHECK(intruder.counters().received == 0);
  CHECK(intruder.counters().foreign_run > 0);
  fs::remove_all(dir);
}

TEST_CASE("robot isolation: the sim obeys commands of its own run and robot name only") {
  const fs::path dir = OneRobotScenario("cmd_iso", "command_isolation", "time_limit: 3\n");
  const std::string url = lcmio::ResolveLcmUrl("");
  const std::string summary = (dir / "summary.json").string();
  lcmio::NodeOptions options;
  options.name = "driver";
  options.lcm_url = url;
  options.run_id = 6;
  options.lockstep = false;
  lcmio::Node driver(options);
  std::map<int64_t, double> x_at;  // ground truth x by utime
  driver.Subscribe<mrslam::odometry_t>(lcmio::GroundTruthChannel("Jade"),
                                       [&](const mrslam::odometry_t& m) { x_at[m.utime] = m.x; });
  const pid_t sim =
      StartProgram({std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam-sim", (dir / "s.yaml").string(),
                    "--summary=" + summary, "--lcm-url=" + url, "--run-id=6", "--realtime=1"});
  // Until 1.5 s, orders the robot must ignore: its name from another run, and another
  // robot's name from this run on its channel. Then its own orders, which it must obey.
  constexpr int64_t kSwitchUtime = 1500000;
  int status = 0;
  while (waitpid(sim, &status, WNOHANG) == 0) {
    driver.SpinOnce(20);
    mrslam::velocity_cmd_t cmd{};
    cmd.utime = driver.utime();
    cmd.robot = "Jade";
    cmd.linear = 0.5;
    if (driver.utime() < kSwitchUtime) {
      cmd.run_id = 99;
      driver.lcm().publish(lcmio::CmdChannel("Jade"), &cmd);
      cmd.robot = "Luna";
    }
    driver.Publish(lcmio::CmdChannel("Jade"), &cmd);
  }
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  REQUIRE_FALSE(x_at.empty());
  const double start_x = x_at.begin()->second;
  auto before_switch = x_at.lower_bound(kSwitchUtime);
  REQUIRE(before_switch != x_at.begin());
  --before_switch;
  CHECK(before_switch->second == Approx(start_x).margin(1e-6));
  CHECK(x_at.rbegin()->second - start_x > 0.2);  // its own orders move it
  std::ifstream in(summary);
  REQUIRE(in);
  nlohmann::json s;
  in >> s;
  CHECK(s["foreign_messages"].get<int>() > 0);
  CHECK(s["wrong_robot_messages"].get<int>() > 0);
  fs::remove_all(dir);
}

TEST_CASE("a summary the sim cannot write fails the sim, naming the path") {
  const fs::path dir = OneRobotScenario("lockstep_summary", "summary", "time_limit: 0.5\n");
  // A directory where the summary file must go cannot be written, even by root.
  const fs::path summary = dir / "summary.json";
  fs::create_directories(summary);
  const std::string command = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam-sim '" +
                              (dir / "s.yaml").string() + "' --summary='" + summary.string() +
                              "' --lcm-url='" + lcmio::ResolveLcmUrl("") + "' --run-id=7 2> '" +
                              (dir / "stderr.txt").string() + "'";
  const int code = WaitExit(StartProgram({"/bin/sh", "-c", command}));
  CHECK(code == 1);
  std::ifstream err(dir / "stderr.txt");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  CHECK(text.find("mrslam-sim: cannot write the summary " + summary.string()) != std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
