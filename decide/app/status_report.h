#ifndef MRSLAM_DECIDE_APP_STATUS_REPORT_H_
#define MRSLAM_DECIDE_APP_STATUS_REPORT_H_

#include <mrslam/robot_status_t.hpp>
#include <string>

#include "decide/decider.h"

namespace mrslam::decide {

// A robot_status_t as the decider reads it: the state, the figures of the decision tree, the
// target and its outcome. `detail` is for people and is not read. A state or outcome outside
// the STATE_* or OUTCOME_* constants throws InputError naming the channel and the field.
RobotReport ReportFromWire(const mrslam::robot_status_t& message, const std::string& channel);

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_APP_STATUS_REPORT_H_
