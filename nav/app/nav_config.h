#ifndef MRSLAM_NAV_APP_NAV_CONFIG_H_
#define MRSLAM_NAV_APP_NAV_CONFIG_H_

#include <map>
#include <string>

#include "common/options_section.h"
#include "nav/navigator.h"

namespace mrslam::nav {

struct NavProcessOptions {
  NavigatorOptions navigator;
  // Without any <ROBOT>_TARGET for this long (simulation s), the robot explores on its own
  // with its own frontiers.
  double self_explore_after_s = 5.0;
  // Fault injection (scenario `faults.events`, `fail: ROBOT`): from this simulation time on
  // the robot reports state failure and stands still, with its process still up. Per robot.
  std::map<std::string, double> fail_at_s;
};

// The scenario's `nav:` section over the defaults. Keys (NavigatorOptions, nav/navigator.h,
// without the unit suffix of the field names):
//   max_linear, max_angular   speed limits (m/s, rad/s; the robot section's cap them)
//   safety_margin             m of clearance the cost map adds to the robot radius
//   goal_tolerance, progress_timeout, progress_step, max_plan_failures, replan_period,
//   blocked_replan, scan_obstacle_range, backup_speed, backup_time, input_timeout,
//   max_pose_step, look_around, look_around_speed
//   self_explore_after        s without targets before the robot explores alone
// Throws InputError naming the file and key on a bad value or an unknown key.
NavProcessOptions ReadNavOptions(Section& section);

// Options from a scenario file: the robot section (radius, speed limits), the optional
// `nav:` section (ReadNavOptions) and the `fail:` events of `faults:`. Throws InputError
// naming the file and key on a bad value or an unknown key.
NavProcessOptions NavOptionsFromScenario(const std::string& scenario_path);

}  // namespace mrslam::nav

#endif  // MRSLAM_NAV_APP_NAV_CONFIG_H_
