#include "nav/app/nav_config.h"

#include <catch2/catch.hpp>
#include <string>

#include "tests/section_reader_test_util.h"

namespace mrslam::nav {
namespace {

NavProcessOptions Read(const std::string& yaml) {
  return testing::ReadSectionText("nav", yaml, ReadNavOptions);
}

std::string ErrorOf(const std::string& yaml) {
  return testing::SectionErrorText("nav", yaml, ReadNavOptions);
}

TEST_CASE("nav options: an empty section gives the defaults") {
  const NavProcessOptions read = Read("{}");
  const NavProcessOptions defaults;
  CHECK(read.navigator.controller.max_linear == defaults.navigator.controller.max_linear);
  CHECK(read.navigator.goal_tolerance_m == defaults.navigator.goal_tolerance_m);
  CHECK(read.navigator.look_around_rad == defaults.navigator.look_around_rad);
  CHECK(read.self_explore_after_s == defaults.self_explore_after_s);
}

TEST_CASE("nav options: keys reach their fields") {
  const NavProcessOptions o = Read(
      "{max_linear: 0.5, safety_margin: 0.1, goal_tolerance: 0.4, max_plan_failures: 5,"
      " backup_time: 0, look_around: 0, self_explore_after: 8, crawl_speed: 0.05,"
      " crawl_align: 0.1, mapped_return: 0.12}");
  CHECK(o.navigator.controller.max_linear == 0.5);
  CHECK(o.navigator.cost_map.safety_margin_m == 0.1);
  CHECK(o.navigator.goal_tolerance_m == 0.4);
  CHECK(o.navigator.max_plan_failures == 5);
  CHECK(o.navigator.backup_s == 0.0);
  CHECK(o.navigator.look_around_rad == 0.0);
  CHECK(o.self_explore_after_s == 8.0);
  CHECK(o.navigator.controller.crawl_linear == 0.05);
  CHECK(o.navigator.controller.crawl_align_rad == 0.1);
  CHECK(o.navigator.mapped_return_m == 0.12);
}

TEST_CASE("nav options: a typo or a bad value names the file and key") {
  CHECK(ErrorOf("{goal_tolerence: 0.3}").find("s.yaml: key 'nav.goal_tolerence'") !=
        std::string::npos);
  CHECK(ErrorOf("{replan_period: -2}").find("s.yaml: key 'nav.replan_period'") !=
        std::string::npos);
  CHECK(ErrorOf("{max_plan_failures: 0}").find("s.yaml: key 'nav.max_plan_failures'") !=
        std::string::npos);
}

}  // namespace
}  // namespace mrslam::nav
