#include "sim/app/clock_owner.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "common/errors.h"

namespace mrslam::sim {

void AddClockOwnerOptions(const std::string& seed_help, CLI::App* app, ClockOwnerArgs* args) {
  app->add_option("scenario", args->scenario_path, "Scenario YAML file")->required();
  app->add_option("--seed", args->seed, seed_help);
  app->add_option("--time-limit", args->time_limit, "Override the scenario's time limit (sim s)");
  app->add_option("--realtime", args->realtime_factor,
                  "Pace to the wall clock at this factor instead of lockstep");
  app->add_option("--expect", args->expect, "Participants to wait for before the first tick")
      ->delimiter(',');
  app->add_option("--summary", args->summary_path, "Write a JSON summary here at the end");
  lcmio::AddNodeOptions(*app, &args->node);
}

lcmio::NodeOptions ClockOwnerNodeOptions(const ClockOwnerArgs& args) {
  lcmio::NodeOptions o = args.node;
  o.name = "sim";
  o.lockstep = false;  // the clock, not a participant
  return o;
}

ClockServerOptions ClockOwnerClockOptions(const ClockOwnerArgs& args, const Scenario& scenario,
                                          const std::string& owner) {
  ClockServerOptions o;
  o.owner = owner;
  o.participant_timeout_s = scenario.sim.participant_timeout;
  o.startup_timeout_s = scenario.sim.startup_timeout;
  o.realtime_factor = args.realtime_factor;
  o.period_us = TickPeriodUs(scenario);
  o.expect = args.expect;
  return o;
}

int64_t TickPeriodUs(const Scenario& scenario) {
  return static_cast<int64_t>(std::llround(scenario.sim.tick_period * 1e6));
}

int64_t TimeLimitUs(const ClockOwnerArgs& args, const Scenario& scenario) {
  return static_cast<int64_t>(std::llround(args.time_limit.value_or(scenario.time_limit) * 1e6));
}

nlohmann::json ClockOwnerSummary(const std::string& end_reason, double sim_time_s, int64_t ticks,
                                 const ClockServer& clock, const lcmio::Node& node) {
  nlohmann::json summary;
  summary["end_reason"] = end_reason;
  summary["sim_time_s"] = sim_time_s;
  summary["ticks"] = ticks;
  summary["resent_ticks"] = clock.resent_ticks();
  summary["dropped_participants"] = clock.dropped();
  summary["foreign_messages"] = node.counters().foreign_run;
  summary["decode_errors"] = node.counters().decode_errors;
  summary["wrong_robot_messages"] = node.counters().wrong_robot;
  const LockstepTimingSummary timing = clock.timing().Summary();
  nlohmann::json participants = nlohmann::json::array();
  for (const ParticipantTiming& p : timing.participants) {
    participants.push_back({{"name", p.name},
                            {"acks", p.acks},
                            {"median_ms", p.median_ms},
                            {"p95_ms", p.p95_ms},
                            {"total_s", p.total_s},
                            {"last_share", p.last_share}});
  }
  summary["lockstep"] = {{"ticks", timing.ticks},
                         {"wait_s", timing.wait_s},
                         {"owner_s", timing.owner_s},
                         {"participants", participants}};
  return summary;
}

void WriteSummary(const std::string& path, const nlohmann::json& summary) {
  std::ofstream out(path);
  out << summary.dump(2) << "\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write the summary " + path);
}

int RunClockOwner(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace mrslam::sim
