#ifndef MRSLAM_DECIDE_APP_DECIDE_CONFIG_H_
#define MRSLAM_DECIDE_APP_DECIDE_CONFIG_H_

#include <string>

#include "common/options_section.h"
#include "decide/decider.h"

namespace mrslam::decide {

struct DecideProcessOptions {
  DeciderOptions decider;
  double period_s = 1.0;  // simulation seconds between decision rounds
};

// The scenario's `decide:` section over the defaults. Keys (DeciderOptions,
// decide/decider.h, without the unit suffix of the field names):
//   policy                    paper, nearest or utility
//   period                    sim s between decision rounds
//   min_frontier_size         m; smaller frontier clusters are ignored
//   status_timeout, order_settle, blacklist_radius, blacklist_ttl, revisit_grace,
//   clear_robot_footprint
//   end_min_time, end_confirm_rounds   when the end of the exploration may be declared
// Throws InputError naming the file and key on a bad value or an unknown key.
DecideProcessOptions ReadDecideOptions(Section& section);

// Options from a scenario file: the robot radius and the optional `decide:` section
// (ReadDecideOptions). Throws InputError naming the file and key on a bad value or an
// unknown key.
DecideProcessOptions DecideOptionsFromScenario(const std::string& scenario_path);

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_APP_DECIDE_CONFIG_H_
