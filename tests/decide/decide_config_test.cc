#include "decide/app/decide_config.h"

#include <catch2/catch.hpp>
#include <string>

#include "tests/section_reader_test_util.h"

namespace mrslam::decide {
namespace {

DecideProcessOptions Read(const std::string& yaml) {
  return testing::ReadSectionText("decide", yaml, ReadDecideOptions);
}

std::string ErrorOf(const std::string& yaml) {
  return testing::SectionErrorText("decide", yaml, ReadDecideOptions);
}

TEST_CASE("decide options: an empty section gives the defaults") {
  const DecideProcessOptions read = Read("{}");
  const DecideProcessOptions defaults;
  CHECK(read.decider.policy == defaults.decider.policy);
  CHECK(read.period_s == defaults.period_s);
  CHECK(read.decider.status_timeout_s == defaults.decider.status_timeout_s);
  CHECK(read.decider.end.confirm_rounds == defaults.decider.end.confirm_rounds);
  CHECK(read.decider.narrow_view_range_m == 0.0);
  CHECK_FALSE(read.decider.narrow_through_own_maps);
  CHECK(read.decider.decision.isolation_gain == 0.0);
}

TEST_CASE("decide options: keys reach their fields") {
  const DecideProcessOptions o = Read(
      "{policy: nearest, period: 2, min_frontier_size: 0.6, status_timeout: 4,"
      " blacklist_ttl: 30, adopt_grace: 2, end_min_time: 5, end_confirm_rounds: 2,"
      " narrow_view_range: 1.5, isolation_gain: 2, isolation_cap: 6, clear_robot_trail: 20,"
      " narrow_through_own_maps: true}");
  CHECK(o.decider.policy == Policy::kNearest);
  CHECK(o.period_s == 2.0);
  CHECK(o.decider.frontiers.min_size_m == 0.6);
  CHECK(o.decider.status_timeout_s == 4.0);
  CHECK(o.decider.blacklist_ttl_s == 30.0);
  CHECK(o.decider.adopt_grace_s == 2.0);
  CHECK(o.decider.end.min_time_s == 5.0);
  CHECK(o.decider.end.confirm_rounds == 2);
  CHECK(o.decider.narrow_view_range_m == 1.5);
  CHECK(o.decider.decision.isolation_gain == 2.0);
  CHECK(o.decider.decision.isolation_cap_m == 6.0);
  CHECK(o.decider.clear_robot_trail_m == 20.0);
  CHECK(o.decider.narrow_through_own_maps);
}

TEST_CASE("decide options: a typo or a bad value names the file and key") {
  CHECK(ErrorOf("{polcy: paper}").find("s.yaml: key 'decide.polcy'") != std::string::npos);
  CHECK(ErrorOf("{policy: greedy}").find("s.yaml: key 'decide.policy'") != std::string::npos);
  CHECK(ErrorOf("{period: fast}").find("s.yaml: key 'decide.period'") != std::string::npos);
}

}  // namespace
}  // namespace mrslam::decide
