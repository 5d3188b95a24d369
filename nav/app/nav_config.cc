#include "nav/app/nav_config.h"

#include <algorithm>

#include "sim/scenario/scenario.h"

namespace mrslam::nav {

NavProcessOptions ReadNavOptions(Section& section) {
  NavProcessOptions options;
  NavigatorOptions& n = options.navigator;
  section.OptionalPositive("max_linear", &n.controller.max_linear, "m/s");
  section.OptionalPositive("max_angular", &n.controller.max_angular, "rad/s");
  section.OptionalPositive("safety_margin", &n.cost_map.safety_margin_m, "m");
  section.OptionalPositive("goal_tolerance", &n.goal_tolerance_m, "m");
  section.OptionalPositive("progress_timeout", &n.progress_timeout_s, "s");
  section.OptionalPositive("progress_step", &n.progress_step_m, "m");
  section.OptionalCount("max_plan_failures", &n.max_plan_failures, 1);
  section.OptionalNonNegative("relaxed_clearance", &n.relaxed_clearance_m, "m");
  section.OptionalPositive("replan_period", &n.replan_period_s, "s");
  section.OptionalPositive("blocked_replan", &n.blocked_replan_s, "s");
  section.OptionalPositive("scan_obstacle_range", &n.scan_obstacle_range_m, "m");
  section.OptionalPositive("backup_speed", &n.backup_speed, "m/s");
  section.OptionalNonNegative("backup_time", &n.backup_s, "s");
  section.OptionalNonNegative("crawl_speed", &n.controller.crawl_linear, "m/s");
  section.OptionalPositive("crawl_align", &n.controller.crawl_align_rad, "rad");
  section.OptionalPositive("mapped_return", &n.mapped_return_m, "m");
  section.OptionalPositive("input_timeout", &n.input_timeout_s, "s");
  section.OptionalPositive("max_pose_step", &n.max_pose_step_m, "m");
  section.OptionalNonNegative("look_around", &n.look_around_rad, "rad");
  section.OptionalPositive("look_around_speed", &n.look_around_speed, "rad/s");
  section.OptionalPositive("self_explore_after", &options.self_explore_after_s, "s");
  section.RejectUnknownKeys();
  return options;
}

NavProcessOptions NavOptionsFromScenario(const std::string& scenario_path) {
  if (scenario_path.empty()) return NavProcessOptions();
  const sim::Scenario scenario = sim::LoadScenario(scenario_path);
  Section section(scenario.path, "nav", scenario.nav);
  NavProcessOptions options = ReadNavOptions(section);
  NavigatorOptions& n = options.navigator;
  n.cost_map.robot_radius_m = scenario.robot.radius;
  n.controller.max_linear = std::min(n.controller.max_linear, scenario.robot.max_linear);
  n.controller.max_angular = std::min(n.controller.max_angular, scenario.robot.max_angular);
  n.controller.max_linear_accel = scenario.robot.max_linear_accel;
  for (const sim::FaultEvent& event : scenario.fault_options.events) {
    if (event.kind != sim::FaultEvent::Kind::kFail) continue;
    auto [it, inserted] = options.fail_at_s.emplace(event.target, event.at_s);
    if (!inserted) it->second = std::min(it->second, event.at_s);
  }
  return options;
}

}  // namespace mrslam::nav
