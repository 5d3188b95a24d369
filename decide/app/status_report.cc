#include "decide/app/status_report.h"

#include "common/errors.h"

namespace mrslam::decide {
namespace {

NavState StateFromWire(int8_t state, const std::string& channel) {
  switch (state) {
    case mrslam::robot_status_t::STATE_OPERATION:
      return NavState::kOperation;
    case mrslam::robot_status_t::STATE_PAUSE:
      return NavState::kPause;
    case mrslam::robot_status_t::STATE_STOPPED:
      return NavState::kStopped;
    case mrslam::robot_status_t::STATE_FAILURE:
      return NavState::kFailure;
  }
  throw InputError(channel + ": field 'state': unknown value " + std::to_string(state));
}

nav::TargetOutcome OutcomeFromWire(int8_t outcome, const std::string& channel) {
  switch (outcome) {
    case mrslam::robot_status_t::OUTCOME_NONE:
      return nav::TargetOutcome::kNone;
    case mrslam::robot_status_t::OUTCOME_ACTIVE:
      return nav::TargetOutcome::kActive;
    case mrslam::robot_status_t::OUTCOME_REACHED:
      return nav::TargetOutcome::kReached;
    case mrslam::robot_status_t::OUTCOME_GAVE_UP_NO_PATH:
      return nav::TargetOutcome::kGaveUpNoPath;
    case mrslam::robot_status_t::OUTCOME_GAVE_UP_NO_PROGRESS:
      return nav::TargetOutcome::kGaveUpNoProgress;
    case mrslam::robot_status_t::OUTCOME_CANCELLED:
      return nav::TargetOutcome::kCancelled;
  }
  throw InputError(channel + ": field 'outcome': unknown value " + std::to_string(outcome));
}

}  // namespace

RobotReport ReportFromWire(const mrslam::robot_status_t& message, const std::string& channel) {
  RobotReport report;
  report.state = StateFromWire(message.state, channel);
  report.drest = message.drest;
  report.mapkno = message.mapkno;
  report.dtrav = message.dtrav;
  report.has_target = message.has_target;
  report.target_id = message.target_id;
  report.target = {message.target_x, message.target_y};
  report.outcome = OutcomeFromWire(message.outcome, channel);
  return report;
}

}  // namespace mrslam::decide
