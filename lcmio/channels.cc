#include "lcmio/channels.h"

#include <cctype>
#include <cstdlib>
#include <mrslam/robot_status_t.hpp>

namespace mrslam::lcmio {

std::string RobotChannel(const std::string& robot, const std::string& kind) {
  std::string channel;
  channel.reserve(robot.size() + kind.size() + 1);
  for (const char c : robot) channel.push_back(static_cast<char>(std::toupper(c)));
  channel.push_back('_');
  channel += kind;
  return channel;
}

const char* RobotStateName(int state) {
  switch (state) {
    case mrslam::robot_status_t::STATE_OPERATION:
      return "operation";
    case mrslam::robot_status_t::STATE_PAUSE:
      return "pause";
    case mrslam::robot_status_t::STATE_STOPPED:
      return "stopped";
    case mrslam::robot_status_t::STATE_FAILURE:
      return "failure";
    default:
      return "unknown";
  }
}

std::string ResolveLcmUrl(const std::string& flag_value) {
  if (!flag_value.empty()) return flag_value;
  for (const char* variable : {"MRSLAM_LCM_URL", "LCM_DEFAULT_URL"}) {
    const char* env = std::getenv(variable);
    if (env != nullptr && env[0] != '\0') return env;
  }
  return kDefaultLcmUrl;
}

}  // namespace mrslam::lcmio
