#include "decide/bench/explore_model.h"

#include <catch2/catch.hpp>

#include "sim/scenario/scenario.h"
#include "tests/nav/test_grids.h"

namespace mrslam::decide {
namespace {

std::vector<ExploreModelRobot> Robots(const sim::Scenario& scenario, size_t n) {
  std::vector<ExploreModelRobot> robots;
  for (size_t i = 0; i < n && i < scenario.robots.size(); ++i) {
    robots.push_back({scenario.robots[i].name, scenario.robots[i].start});
  }
  return robots;
}

// Closed loop without LCM: real Navigator and Decider on kinematic robots with perfect poses
// that map by ray casting. The run must end by itself, with the flat explored.
TEST_CASE("team model explores the small scenario with 2 robots and ends by itself", "[decide]") {
  const sim::Scenario scenario = sim::LoadScenario(MRSLAM_SOURCE_DIR "/scenarios/small.yaml");
  for (const Policy policy : {Policy::kPaper, Policy::kNearest, Policy::kUtility}) {
    ExploreModelOptions options;
    options.policy = policy;
    options.time_limit_s = 300.0;
    const ExploreModelResult r = RunExploreModel(scenario.floor_plan, Robots(scenario, 2), options);
    INFO("policy " << PolicyName(policy) << ": time " << r.time_s << " coverage " << r.coverage);
    CHECK(r.finished);
    CHECK(r.reason == "no reachable frontier left");
    CHECK(r.coverage >= 0.95);
    CHECK(r.t90_s > 0.0);
    CHECK(r.t90_s <= r.time_s);
    CHECK(r.distance_m > 1.0);
    CHECK(r.collisions == 0);
  }
}

TEST_CASE("team model: one robot alone explores with its own frontiers", "[decide]") {
  const sim::Scenario scenario = sim::LoadScenario(MRSLAM_SOURCE_DIR "/scenarios/small.yaml");
  ExploreModelOptions options;
  options.time_limit_s = 300.0;
  const ExploreModelResult r = RunExploreModel(scenario.floor_plan, Robots(scenario, 1), options);
  CHECK(r.finished);
  CHECK(r.coverage >= 0.95);
  CHECK(r.overlap == Approx(r.coverage - 1.0));
}

}  // namespace
}  // namespace mrslam::decide
