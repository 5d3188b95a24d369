// RunMonitor on a live LCM (own network namespace): what it cannot use is counted, not lost.
#include "launcher/run_monitor.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>
#include <mrslam/fault_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <mrslam/robot_status_t.hpp>

#include "lcmio/channels.h"
#include "lcmio/message_counts.h"

namespace mrslam::launcher {
namespace {

constexpr int64_t kRunId = 4242;

// Publishes the messages under test, then a status: the monitor has handled them all once it
// knows the robot's state (one sender, one socket: they arrive in order).
void PublishThenStatus(lcm::LCM* lcm, RunMonitor* monitor,
                       const std::function<void(lcm::LCM*)>& publish) {
  publish(lcm);
  mrslam::robot_status_t status{};
  status.run_id = kRunId;
  status.robot = "Jade";
  status.state = mrslam::robot_status_t::STATE_OPERATION;
  // Repeated until handled: a datagram may be lost.
  while (monitor->Summary(1.0)["robots"]["Jade"]["state"].is_null()) {
    lcm->publish(lcmio::StatusChannel("Jade"), &status);
    usleep(20000);
  }
}

TEST_CASE("run monitor: a bad map or counts report is counted as a handler error") {
  RunMonitor::Config config;
  config.run_id = kRunId;
  config.lockstep = false;
  config.robots = {"Jade"};
  config.starts = {Rigid2()};
  RunMonitor monitor(config);
  monitor.Start();
  lcm::LCM lcm(lcmio::ResolveLcmUrl(""));
  REQUIRE(lcm.good());
  PublishThenStatus(&lcm, &monitor, [](lcm::LCM* out) {
    mrslam::occupancy_grid_t map{};
    map.run_id = kRunId;
    map.robot = "Jade";
    map.width = 2;
    map.height = 2;
    map.resolution = 0.05f;
    // 3 raw bytes for 4 cells: a valid LCM message that GridFromMessage refuses.
    map.num_bytes = 3;
    map.data = {0, 0, 0};
    out->publish(lcmio::MapChannel("Jade"), &map);
    out->publish(lcmio::kMergedMapChannel, &map);
    mrslam::fault_t counts{};
    counts.run_id = kRunId;
    counts.source = "slam_Jade";
    counts.kind = lcmio::kMessageCountsFault;
    counts.detail = "not json";
    out->publish(lcmio::kFaultChannel, &counts);
  });
  monitor.Stop();
  const nlohmann::json summary = monitor.Summary(1.0);
  INFO(summary["messages"].dump());
  CHECK(summary["messages"]["handler_errors"] == 3);
  CHECK(summary["messages"]["by_process"]["launcher"]["handler_errors"] == 3);
  CHECK(summary["channels"][lcmio::MapChannel("Jade")]["messages"] == 1);
}

TEST_CASE("time near the start runs until the robot first leaves the radius") {
  std::map<int64_t, Rigid2> truth;
  // Starts at (1, 1), wanders within 2 m for 40 s, leaves at 41 s, comes back at 60 s.
  for (int t = 0; t <= 40; ++t) truth[(5 + t) * 1000000LL] = Rigid2(1.0 + 0.04 * t, 1.0, 0.0);
  truth[46 * 1000000LL] = Rigid2(3.5, 1.0, 0.0);
  truth[65 * 1000000LL] = Rigid2(1.0, 1.0, 0.0);
  const NearStart near = TimeNearStart(truth, 2.0);
  CHECK(near.left);
  CHECK(near.seconds == Approx(41.0));  // from its first pose at 5 s
  CHECK(TimeNearStart(truth, 2.4).seconds == Approx(41.0));
  CHECK_FALSE(TimeNearStart(truth, 3.0).left);
  CHECK_FALSE(TimeNearStart(truth, 5.0).left);
  CHECK(TimeNearStart(truth, 5.0).seconds == Approx(60.0));
  CHECK(TimeNearStart({}, 2.0).seconds == 0.0);
}

}  // namespace
}  // namespace mrslam::launcher
