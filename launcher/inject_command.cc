#include "launcher/inject_command.h"

#include <chrono>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <thread>

#include "common/errors.h"
#include "common/wall_clock.h"
#include "lcmio/channels.h"
#include "lcmio/corrupt_message.h"
#include "lcmio/message_types.h"
#include "lcmio/node.h"

namespace mrslam::launcher {
namespace {

// Waits for a clock tick of the run: by then every participant has said hello, so every
// subscriber is listening. Raw, without lcmio::Node, so that the injector itself never
// shows up among the run's processes.
bool WaitForClock(lcm::LCM& lcm, int64_t run_id, double timeout_s) {
  struct Seen {
    int64_t run_id;
    bool tick = false;
  } seen{run_id};
  lcm::Subscription* sub = lcm.subscribeFunction(
      lcmio::kClockChannel,
      +[](const lcm::ReceiveBuffer* buffer, const std::string&, Seen* s) {
        int64_t utime = 0, id = 0;
        if (lcmio::PeekHeader(buffer->data, static_cast<int>(buffer->data_size), &utime, &id) &&
            id == s->run_id) {
          s->tick = true;
        }
      },
      &seen);
  const double deadline = WallSeconds() + timeout_s;
  while (!seen.tick && WallSeconds() < deadline && !lcmio::StopSignalReceived()) {
    lcm.handleTimeout(100);
  }
  lcm.unsubscribe(sub);
  return seen.tick;
}

}  // namespace

void AddInjectOptions(CLI::App* command, InjectArgs* args) {
  command->add_option("--lcm-url", args->lcm_url, "The run's LCM URL (mrslam run prints it)");
  command->add_option("--run-id", args->run_id, "The run's id (mrslam run prints it)")->required();
  command->add_option("--robots", args->robots, "The run's robots, e.g. Jade,Luna")
      ->delimiter(',')
      ->required();
  command
      ->add_option("--kinds", args->kinds,
                   "Corruptions: truncated,wrong_fingerprint,bad_length,random (default: all)")
      ->delimiter(',');
  command->add_option("--rounds", args->rounds, "Rounds; each sends every kind on every channel")
      ->check(CLI::PositiveNumber);
  command->add_option("--period", args->period_s, "Wall seconds between rounds")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--seed", args->seed, "Seed of the random bytes");
  command->add_flag("!--no-wait", args->wait_for_clock,
                    "Start at once instead of at the run's first clock tick");
  command
      ->add_option("--wait-timeout", args->wait_timeout_s,
                   "Wall seconds to wait for the run's clock")
      ->check(CLI::PositiveNumber);
}

int RunInjectCommand(const InjectArgs& args) {
  std::vector<lcmio::CorruptKind> kinds;
  try {
    for (const auto& name : args.kinds) kinds.push_back(lcmio::CorruptKindFromName(name));
  } catch (const std::invalid_argument& e) {
    std::cerr << "mrslam inject: --kinds: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (kinds.empty()) kinds = lcmio::AllCorruptKinds();
  const std::string url = lcmio::ResolveLcmUrl(args.lcm_url);
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "mrslam inject: cannot open LCM at " << url << "\n";
    return 1;
  }
  lcmio::InstallStopSignalHandlers();
  if (args.wait_for_clock && !WaitForClock(lcm, args.run_id, args.wait_timeout_s)) {
    std::cerr << "mrslam inject: no clock tick of run " << args.run_id << " on " << url
              << " within " << args.wait_timeout_s << " s\n";
    return 1;
  }
  std::mt19937_64 rng(args.seed);
  const std::vector<std::string> channels = lcmio::RunChannels(args.robots);
  std::map<std::string, uint64_t> per_channel;
  std::map<std::string, uint64_t> per_kind;
  uint64_t total = 0;
  for (int round = 0; round < args.rounds && !lcmio::StopSignalReceived(); ++round) {
    if (round > 0) std::this_thread::sleep_for(std::chrono::duration<double>(args.period_s));
    for (const auto& channel : channels) {
      const lcmio::MessageType* type = lcmio::ChannelType(channel);
      for (const lcmio::CorruptKind kind : kinds) {
        const std::vector<uint8_t> bytes = lcmio::CorruptMessage(kind, *type, args.run_id, rng);
        if (bytes.empty()) continue;
        if (lcm.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size())) != 0) {
          continue;
        }
        ++per_channel[channel];
        ++per_kind[lcmio::CorruptKindName(kind)];
        ++total;
      }
    }
  }
  const nlohmann::json summary = {{"lcm_url", url},
                                  {"run_id", args.run_id},
                                  {"injected", total},
                                  {"per_channel", per_channel},
                                  {"per_kind", per_kind}};
  std::cout << summary.dump(2) << "\n";
  return 0;
}

}  // namespace mrslam::launcher
