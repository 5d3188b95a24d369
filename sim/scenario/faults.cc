#include "sim/scenario/faults.h"

#include <algorithm>
#include <regex>

#include "common/options_section.h"

namespace mrslam::sim {
namespace {

// The lockstep clock and the fault accounting itself: dropping them would stall the run or
// hide the drops (see lcmtypes/README.md, "Lockstep protocol").
bool IsProtectedChannel(const std::string& name) {
  return name == "SIM_CLOCK" || name == "SIM_CLOCK_ACK" || name == "PARTICIPANTS" ||
         name == "FAULTS";
}

std::vector<std::string> ReadChannels(const Section& s, const YAML::Node& node) {
  const std::string key = s.Key("drop_channels");
  const char* expected = "a list of channel kinds (SCAN, MAP, STATUS, ...) or channel names";
  if (!node.IsSequence() || node.size() == 0) s.Fail(key, expected);
  static const std::regex kChannel("[A-Z][A-Z0-9_]*");
  std::vector<std::string> channels;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    if (!node[i].IsScalar()) s.Fail(item_key, expected);
    const std::string name = node[i].as<std::string>();
    if (name.size() > 64 || !std::regex_match(name, kChannel)) {
      s.Fail(item_key, "an upper-case channel kind or name, got '" + name + "'");
    }
    if (IsProtectedChannel(name)) {
      s.Fail(item_key, "a data channel; '" + name +
                           "' carries the lockstep clock or the fault accounting and is never "
                           "dropped");
    }
    channels.push_back(name);
  }
  return channels;
}

bool IsRobot(const std::vector<std::string>& robots, const std::string& name) {
  return std::find(robots.begin(), robots.end(), name) != robots.end();
}

bool IsProcess(const std::vector<std::string>& robots, const std::string& name) {
  if (name == "merge" || name == "decide" || name == "render") return true;
  for (const auto& r : robots) {
    if (name == "slam_" + r || name == "nav_" + r) return true;
  }
  return false;
}

FaultEvent ReadEvent(const std::string& file, const std::string& prefix, const YAML::Node& node,
                     const std::vector<std::string>& robots) {
  Section s(file, prefix, node);
  if (!node.IsMap()) s.Fail(prefix, "a mapping like {at: 40, kill: Luna}");
  FaultEvent event;
  event.at_s = s.Required<double>("at", "a number of simulated seconds");
  CheckNonNegative(s, "at", event.at_s);
  std::string kill, fail;
  s.Optional("kill", &kill, "a robot or process name");
  s.Optional("fail", &fail, "a robot name");
  double restart_after = -1.0;
  s.Optional("restart_after", &restart_after, "a number of simulated seconds");
  s.RejectUnknownKeys();
  if (kill.empty() == fail.empty()) {
    s.Fail(prefix, "exactly one of 'kill: NAME' or 'fail: ROBOT'");
  }
  if (!kill.empty()) {
    event.kind = FaultEvent::Kind::kKill;
    event.target = kill;
    event.target_is_robot = IsRobot(robots, kill);
    if (!event.target_is_robot && !IsProcess(robots, kill)) {
      s.Fail(s.Key("kill"),
             "a robot of this scenario or one of its processes (merge, decide, "
             "render, slam_ROBOT, nav_ROBOT), got '" +
                 kill + "'");
    }
  } else {
    event.kind = FaultEvent::Kind::kFail;
    event.target = fail;
    event.target_is_robot = true;
    if (!IsRobot(robots, fail)) {
      s.Fail(s.Key("fail"), "a robot of this scenario, got '" + fail + "'");
    }
  }
  if (node["restart_after"]) {
    if (event.kind != FaultEvent::Kind::kKill) {
      s.Fail(s.Key("restart_after"), "no restart_after on a 'fail' event (nothing was stopped)");
    }
    CheckPositive(s, "restart_after", restart_after);
    event.restart_after_s = restart_after;
  }
  return event;
}

}  // namespace

FaultOptions ParseFaults(const std::string& file, const YAML::Node& faults,
                         const YAML::Node& launcher, const std::vector<std::string>& robots) {
  FaultOptions options;
  // An absent section and an empty one mean the same: nothing injected.
  const auto or_empty = [](const YAML::Node& n) { return n && !n.IsNull() ? n : YAML::Load("{}"); };
  Section s(file, "faults", or_empty(faults));
  s.Optional("drop_rate", &options.drop_rate, "a probability in [0, 1]");
  if (!(options.drop_rate >= 0.0 && options.drop_rate <= 1.0)) {
    s.Fail(s.Key("drop_rate"), "a probability in [0, 1]");
  }
  const YAML::Node channels = s.Raw("drop_channels");
  if (channels) options.drop_channels = ReadChannels(s, channels);
  const YAML::Node events = s.Raw("events");
  if (events) {
    if (!events.IsSequence())
      s.Fail(s.Key("events"), "a list of {at: T, kill: NAME} or {at: T, fail: ROBOT}");
    for (size_t i = 0; i < events.size(); ++i) {
      options.events.push_back(
          ReadEvent(file, "faults.events[" + std::to_string(i) + "]", events[i], robots));
    }
  }
  s.RejectUnknownKeys();

  Section l(file, "launcher", or_empty(launcher));
  std::string restart = "never";
  l.Optional("restart", &restart, "never or on-failure");
  if (restart == "never") {
    options.restart = RestartPolicy::kNever;
  } else if (restart == "on-failure") {
    options.restart = RestartPolicy::kOnFailure;
  } else {
    l.Fail(l.Key("restart"), "never or on-failure, got '" + restart + "'");
  }
  l.Optional("max_restarts", &options.max_restarts, "an integer >= 0");
  if (options.max_restarts < 0) l.Fail(l.Key("max_restarts"), "an integer >= 0");
  l.RejectUnknownKeys();
  return options;
}

std::vector<std::string> EventProcesses(const FaultEvent& event) {
  if (event.target_is_robot) return {"slam_" + event.target, "nav_" + event.target};
  return {event.target};
}

}  // namespace mrslam::sim
