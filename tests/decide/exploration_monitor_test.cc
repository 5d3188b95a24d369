#include "decide/exploration_monitor.h"

#include <catch2/catch.hpp>

namespace mrslam::decide {
namespace {

RoundSummary Round(double t, int live, int with_maps, int frontiers) {
  RoundSummary r;
  r.time_s = t;
  r.live_robots = live;
  r.live_robots_with_maps = with_maps;
  r.reachable_frontiers = frontiers;
  return r;
}

TEST_CASE("end detection: no reachable frontier for confirm_rounds rounds ends exploration",
          "[decide]") {
  ExplorationMonitorOptions options;
  options.min_time_s = 5.0;
  options.confirm_rounds = 3;
  ExplorationMonitor monitor(options);
  CHECK_FALSE(monitor.Update(Round(1.0, 2, 2, 0)));  // too early: maps are still empty
  CHECK_FALSE(monitor.Update(Round(6.0, 2, 2, 4)));
  CHECK_FALSE(monitor.Update(Round(7.0, 2, 2, 0)));
  CHECK_FALSE(monitor.Update(Round(8.0, 2, 2, 0)));
  CHECK_FALSE(monitor.Update(Round(9.0, 2, 2, 1)));  // one came back: start again
  CHECK_FALSE(monitor.Update(Round(10.0, 2, 2, 0)));
  CHECK_FALSE(monitor.Update(Round(11.0, 2, 2, 0)));
  CHECK(monitor.Update(Round(12.0, 2, 2, 0)));
  CHECK(monitor.reason() == "no reachable frontier left");
  CHECK(monitor.Update(Round(13.0, 2, 2, 5)));  // ended stays ended
}

TEST_CASE("end detection waits for every live robot's map", "[decide]") {
  ExplorationMonitorOptions options;
  options.min_time_s = 0.0;
  options.confirm_rounds = 1;
  ExplorationMonitor monitor(options);
  CHECK_FALSE(monitor.Update(Round(1.0, 3, 2, 0)));  // a late robot has no map yet
  CHECK(monitor.Update(Round(2.0, 3, 3, 0)));
}

TEST_CASE("end detection: failed robots do not hold it up, all failed ends it", "[decide]") {
  ExplorationMonitorOptions options;
  options.min_time_s = 0.0;
  options.confirm_rounds = 2;
  ExplorationMonitor monitor(options);
  CHECK_FALSE(monitor.Update(Round(1.0, 0, 0, 0)));
  CHECK(monitor.Update(Round(2.0, 0, 0, 0)));
  CHECK(monitor.reason() == "every robot is in failure");
}

}  // namespace
}  // namespace mrslam::decide
