// What the processes that own a run's clock (mrslam-sim, mrslam-logplay) share: their command
// line, their LCM node and clock set-up, the head of their end-of-run summary and its writing.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lcmio/node.h"
#include "sim/app/clock_server.h"
#include "sim/scenario/scenario.h"

namespace mrslam::sim {

struct ClockOwnerArgs {
  std::string scenario_path;
  std::optional<uint64_t> seed;
  std::optional<double> time_limit;
  double realtime_factor = 0.0;  // 0: lockstep
  std::vector<std::string> expect;
  std::string summary_path;
  lcmio::NodeOptions node;
};

// Adds the positional scenario and the options every clock owner takes.
void AddClockOwnerOptions(const std::string& seed_help, CLI::App* app, ClockOwnerArgs* args);

// The node is named "sim" whoever owns the clock, as the launcher and the monitor know it.
lcmio::NodeOptions ClockOwnerNodeOptions(const ClockOwnerArgs& args);

ClockServerOptions ClockOwnerClockOptions(const ClockOwnerArgs& args, const Scenario& scenario,
                                          const std::string& owner);

// The scenario's tick period and the run's time limit, in microseconds.
int64_t TickPeriodUs(const Scenario& scenario);
int64_t TimeLimitUs(const ClockOwnerArgs& args, const Scenario& scenario);

// The summary's fields that every clock owner writes, so that the launcher reads them alike.
nlohmann::json ClockOwnerSummary(const std::string& end_reason, double sim_time_s, int64_t ticks,
                                 const ClockServer& clock, const lcmio::Node& node);

// Throws std::runtime_error naming the path when the summary cannot be written.
void WriteSummary(const std::string& path, const nlohmann::json& summary);

// Runs a clock owner's body: an InputError exits kExitBadInput, any other error exits 1, each
// with the program's name and the message on stderr.
int RunClockOwner(const std::string& program, const std::function<int()>& body);

}  // namespace mrslam::sim
