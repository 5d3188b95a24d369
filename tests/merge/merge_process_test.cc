// Runs the online merger process over LCM (inside a private network namespace): three maps
// go in on <ROBOT>_MAP, the clock ticks, and the transforms it publishes must be the truth.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <lcm/lcm-cpp.hpp>
#include <mrslam/clock_tick_t.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/merge_attempt_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>

#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "test_maps.h"

namespace mrslam {
namespace {

class Listener {
 public:
  void OnTransforms(const lcm::ReceiveBuffer*, const std::string&, const map_transform_set_t* m) {
    last = *m;
    ++count;
  }
  void OnAttempt(const lcm::ReceiveBuffer*, const std::string&, const merge_attempt_t*) {
    ++attempts;
  }
  void OnMerged(const lcm::ReceiveBuffer*, const std::string&, const occupancy_grid_t* m) {
    merged_owner = m->robot;
  }
  map_transform_set_t last;
  int count = 0;
  int attempts = 0;
  std::string merged_owner;
};

bool AllValid(const map_transform_set_t& set) {
  if (set.num_transforms != 3) return false;
  for (const map_transform_t& t : set.transforms) {
    if (!t.valid) return false;
  }
  return true;
}

TEST_CASE("online merger process publishes the transforms of three maps over LCM") {
  if (mrslam::merge::testing::TestMapsMissing()) return;
  const char* url = std::getenv("MRSLAM_LCM_URL");
  REQUIRE(url != nullptr);
  const merge::testing::ThreeMaps three = merge::testing::MakeThreeMaps();
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Listener listener;
  lcm.subscribe(lcmio::kMapTransformsChannel, &Listener::OnTransforms, &listener);
  lcm.subscribe(lcmio::kMergeAttemptChannel, &Listener::OnAttempt, &listener);
  lcm.subscribe(lcmio::kMergedMapChannel, &Listener::OnMerged, &listener);

  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    execl(MRSLAM_MERGE_PROCESS, MRSLAM_MERGE_PROCESS, "--robots", "R1,R2,R3", "--no-lockstep",
          "--period", "0.5", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  int64_t utime = 0;
  int64_t tick = 0;
  while (!AllValid(listener.last) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    // The maps grow, as a robot's do: the merger wants agreeing estimates of changed maps.
    const double revealed = std::min(1.0, 0.7 + 0.05 * tick);
    for (const merge::NamedGrid& m : three.maps) {
      OccupancyGrid grid = m.grid;
      for (int y = static_cast<int>(revealed * grid.height()); y < grid.height(); ++y) {
        for (int x = 0; x < grid.width(); ++x) grid.at(x, y) = kCellUnknown;
      }
      occupancy_grid_t msg = lcmio::GridToMessage(grid, m.name, m.name + "_map", utime);
      msg.run_id = 0;
      lcm.publish(lcmio::MapChannel(m.name), &msg);
    }
    clock_tick_t t{};
    t.utime = utime;
    t.tick = tick++;
    t.period_us = 500000;
    t.lockstep = false;
    lcm.publish(lcmio::kClockChannel, &t);
    utime += 500000;
    lcm.handleTimeout(200);
  }
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  CHECK(WIFEXITED(status));

  REQUIRE(AllValid(listener.last));
  CHECK(listener.attempts >= 3);
  CHECK(listener.merged_owner == "R1_R3_R2");
  CHECK(listener.last.global_frame == "global");
  const Rigid2 source_to_r1 = three.frame_to_source.at("R1").inverse();
  for (const map_transform_t& t : listener.last.transforms) {
    INFO(t.robot);
    CHECK(t.group == "R1_R3_R2");
    const Rigid2 truth = source_to_r1 * three.frame_to_source.at(t.robot);
    CHECK(std::hypot(t.x - truth.x(), t.y - truth.y()) < 0.1);
    CHECK(std::fabs(NormalizeAngle(t.theta - truth.angle())) < 0.5 * M_PI / 180.0);
  }
}

}  // namespace
}  // namespace mrslam
