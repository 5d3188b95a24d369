// mrslam-sim + mrslam-slam for one robot over LCM (inside this binary's own network
// namespace): the published map must match the floor plan.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <lcm/lcm-cpp.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <mrslam/pose2d_cov_t.hpp>
#include <string>
#include <vector>

#include "lcmio/grid_message.h"
#include "sim/scenario/scenario.h"
#include "slam/bench/route_planner.h"

namespace mrslam {
namespace slam {
namespace {

pid_t Spawn(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int fd = ::creat(log.c_str(), 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

struct Listener {
  occupancy_grid_t last_map;
  int maps = 0;
  int poses = 0;
  std::string pose_frame;
  void OnMap(const lcm::ReceiveBuffer*, const std::string&, const occupancy_grid_t* msg) {
    last_map = *msg;
    ++maps;
  }
  void OnPose(const lcm::ReceiveBuffer*, const std::string&, const pose2d_cov_t* msg) {
    pose_frame = msg->frame;
    ++poses;
  }
};

TEST_CASE("sim and slam over LCM: the published map matches the floor plan", "[slam][process]") {
  const char* url = std::getenv("MRSLAM_LCM_URL");
#ifdef MRSLAM_NETNS_RUN
  if (url == nullptr) {
    // Not in a namespace yet (the shared main did not re-exec): run this very test case
    // again inside one; its exit code is this test's result.
    char self[4096] = {};
    if (readlink("/proc/self/exe", self, sizeof(self) - 1) <= 0) FAIL("cannot find own binary");
    const std::string name = Catch::getResultCapture().getCurrentTestName();
    execl(MRSLAM_NETNS_RUN, MRSLAM_NETNS_RUN, self, name.c_str(), nullptr);
  }
#endif
  REQUIRE(url != nullptr);
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Listener listener;
  lcm.subscribe("JADE_MAP", &Listener::OnMap, &listener);
  lcm.subscribe("JADE_POSE", &Listener::OnPose, &listener);

  const std::string scenario_path = std::string(MRSLAM_SOURCE_DIR) + "/scenarios/small_one.yaml";
  const std::string bin = std::string(MRSLAM_BINARY_DIR) + "/bin/";
  const std::string logs = std::string(MRSLAM_BINARY_DIR) + "/slam_process_test_";
  const pid_t slam = Spawn({bin + "mrslam-slam", "--robot", "Jade", scenario_path, "--run-id=7"},
                           logs + "slam.log");
  const pid_t sim = Spawn({bin + "mrslam-sim", scenario_path, "--controller=wander",
                           "--time-limit=60", "--expect=slam_Jade", "--run-id=7"},
                          logs + "sim.log");
  int sim_status = 0;
  for (int waited_ms = 0; waited_ms < 300000; waited_ms += 20) {
    lcm.handleTimeout(20);
    if (waitpid(sim, &sim_status, WNOHANG) == sim) break;
  }
  for (int i = 0; i < 10; ++i) lcm.handleTimeout(20);  // the last messages in flight
  kill(slam, SIGTERM);
  int slam_status = 0;
  waitpid(slam, &slam_status, 0);
  CHECK(WIFEXITED(sim_status));
  CHECK(WEXITSTATUS(sim_status) == 0);
  CHECK(WIFEXITED(slam_status));
  CHECK(WEXITSTATUS(slam_status) == 0);

  // 60 s of simulation: a pose per scan (10 Hz), a map per simulated second.
  CHECK(listener.poses >= 550);
  CHECK(listener.maps >= 55);
  CHECK(listener.pose_frame == "Jade_map");
  REQUIRE(listener.maps > 0);
  CHECK(listener.last_map.frame == "Jade_map");
  CHECK(static_cast<int>(listener.last_map.encoding) == static_cast<int>(GridEncoding::kZstd));
  const OccupancyGrid map = lcmio::GridFromMessage(listener.last_map, "JADE_MAP");

  // The map frame is the robot's start pose; compare occupied cells with the true walls.
  const sim::Scenario scenario = sim::LoadScenario(scenario_path);
  const Rigid2 start = scenario.robots.at(0).start;
  const OccupancyGrid& plan = scenario.floor_plan;
  const std::vector<float> wall_distance = WallDistanceField(plan);
  size_t occupied = 0, near_wall = 0, free_cells = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.at(x, y) == kCellFree) ++free_cells;
      if (map.at(x, y) != kCellOccupied) continue;
      ++occupied;
      const Eigen::Vector2i cell = plan.geometry.CellOf(start * map.geometry.CellCenter(x, y));
      const double d = plan.geometry.Contains(cell.x(), cell.y())
                           ? wall_distance[plan.geometry.Index(cell.x(), cell.y())]
                           : 0.0;
      if (d <= 2.0 * map.resolution()) ++near_wall;
    }
  }
  INFO(near_wall << " of " << occupied << " occupied cells within 2 cells of a wall; " << free_cells
                 << " free cells");
  CHECK(occupied > 200);
  CHECK(free_cells > 2000);
  CHECK(static_cast<double>(near_wall) >= 0.9 * occupied);
}

// Each malformed `slam:` section ends mrslam-slam with exit code 2 (before any LCM) and a
// message that names the file and the key.
TEST_CASE("mrslam-slam rejects a malformed slam section, naming the file and key",
          "[slam][process]") {
  struct BadSection {
    std::string yaml, key;
  };
  const std::vector<BadSection> cases = {
      {"slam: {resolutoin: 0.05}", "slam.resolutoin"},
      {"slam: {resolution: -0.05}", "slam.resolution"},
      {"slam: {update_angle: wide}", "slam.update_angle"},
      {"slam: {loop_closure: maybe}", "slam.loop_closure"},
      {"slam: {line_smoothing: [true]}", "slam.line_smoothing"},
      {"slam: {wall_landmarks: 2}", "slam.wall_landmarks"},
      {"slam: [resolution, 0.05]", "'slam'"},
  };
  const std::string bin = std::string(MRSLAM_BINARY_DIR) + "/bin/";
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string path =
        std::string(MRSLAM_BINARY_DIR) + "/slam_bad_section_" + std::to_string(i) + ".yaml";
    {
      std::ofstream file(path);
      file << "name: bad\nfloor_plan: {image: " << MRSLAM_SOURCE_DIR
           << "/scenarios/small.png, resolution: 0.05}\nrobots:\n  - {name: Jade, pose: [1.0, "
              "1.0, 0.0]}\n"
           << cases[i].yaml << "\n";
    }
    const std::string log = path + ".log";
    const pid_t slam = Spawn({bin + "mrslam-slam", "--robot", "Jade", path}, log);
    int status = 0;
    waitpid(slam, &status, 0);
    std::ifstream in(log);
    const std::string message((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
    INFO(cases[i].yaml << " -> " << message);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    CHECK(message.find(path) != std::string::npos);
    CHECK(message.find(cases[i].key) != std::string::npos);
  }
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
