#include "decide/app/decide_config.h"

#include "common/errors.h"
#include "sim/scenario/scenario.h"

namespace mrslam::decide {

DecideProcessOptions ReadDecideOptions(Section& section) {
  DecideProcessOptions options;
  DeciderOptions& d = options.decider;
  std::string policy = PolicyName(d.policy);
  section.Optional("policy", &policy, "paper, nearest or utility");
  try {
    d.policy = ParsePolicy(policy);
  } catch (const InputError& e) {
    throw InputError(section.file() + ": key '" + section.Key("policy") + "': " + e.what());
  }
  section.OptionalPositive("period", &options.period_s, "s");
  section.OptionalPositive("min_frontier_size", &d.frontiers.min_size_m, "m");
  section.OptionalPositive("status_timeout", &d.status_timeout_s, "s");
  section.OptionalNonNegative("order_settle", &d.order_settle_s, "s");
  section.OptionalNonNegative("blacklist_radius", &d.blacklist_radius_m, "m");
  section.OptionalNonNegative("blacklist_ttl", &d.blacklist_ttl_s, "s");
  section.OptionalNonNegative("revisit_grace", &d.revisit_grace_s, "s");
  section.OptionalNonNegative("clear_robot_footprint", &d.clear_robot_footprint_m, "m");
  section.OptionalNonNegative("clear_robot_trail", &d.clear_robot_trail_m, "m");
  section.OptionalNonNegative("adopt_grace", &d.adopt_grace_s, "s");
  section.OptionalNonNegative("relaxed_clearance", &d.relaxed_clearance_m, "m");
  section.OptionalNonNegative("narrow_view_range", &d.narrow_view_range_m, "m");
  section.OptionalSwitch("narrow_through_own_maps", &d.narrow_through_own_maps);
  section.OptionalNonNegative("isolation_gain", &d.decision.isolation_gain, "m per m");
  section.OptionalPositive("isolation_cap", &d.decision.isolation_cap_m, "m");
  section.OptionalNonNegative("end_min_time", &d.end.min_time_s, "s");
  section.OptionalCount("end_confirm_rounds", &d.end.confirm_rounds, 1);
  section.RejectUnknownKeys();
  return options;
}

DecideProcessOptions DecideOptionsFromScenario(const std::string& scenario_path) {
  if (scenario_path.empty()) return DecideProcessOptions();
  const sim::Scenario scenario = sim::LoadScenario(scenario_path);
  Section section(scenario.path, "decide", scenario.decide);
  DecideProcessOptions options = ReadDecideOptions(section);
  options.decider.cost_map.robot_radius_m = scenario.robot.radius;
  return options;
}

}  // namespace mrslam::decide
