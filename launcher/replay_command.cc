#include "launcher/replay_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <mrslam/clock_ack_t.hpp>
#include <mrslam/clock_tick_t.hpp>
#include <mrslam/laser_scan_t.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/participant_t.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "common/errors.h"
#include "launcher/process_group.h"
#include "lcmio/channels.h"
#include "lcmio/node.h"
#include "sim/clock/lockstep_barrier.h"

namespace mrslam::launcher {
namespace {

namespace fs = std::filesystem;

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

nlohmann::json TransformsToJson(const mrslam::map_transform_set_t& set) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& t : set.transforms) {
    list.push_back({{"robot", t.robot},
                    {"group", t.group},
                    {"valid", t.valid},
                    {"x", t.x},
                    {"y", t.y},
                    {"theta", t.theta},
                    {"similarity", t.similarity},
                    {"inliers", t.inliers}});
  }
  return {{"utime", set.utime}, {"transforms", list}};
}

}  // namespace

std::vector<std::string> ChannelsPublishedBy(const std::string& component,
                                             const std::vector<std::string>& robots) {
  std::vector<std::string> channels;
  if (component == "merge") {
    channels = {lcmio::kMergedMapChannel, lcmio::kMapTransformsChannel,
                lcmio::kMergeAttemptChannel};
  } else if (component == "decide") {
    channels = {lcmio::kFrontiersChannel, lcmio::kExplorationStatusChannel};
    for (const auto& r : robots) channels.push_back(lcmio::TargetChannel(r));
  } else if (component == "slam") {
    for (const auto& r : robots) {
      channels.push_back(lcmio::PoseChannel(r));
      channels.push_back(lcmio::MapChannel(r));
    }
  } else if (component == "nav") {
    for (const auto& r : robots) {
      channels.push_back(lcmio::CmdChannel(r));
      channels.push_back(lcmio::StatusChannel(r));
      channels.push_back(lcmio::PathChannel(r));
    }
  }
  return channels;
}

void AddReplayOptions(CLI::App* command, ReplayArgs* args) {
  command
      ->add_option("log", args->log_path,
                   "LCM log recorded by mrslam run --log, or by lcm-logger (then --scenario)")
      ->required();
  command->add_option("--only", args->only, "Processes to run again: merge,decide,slam,nav")
      ->delimiter(',')
      ->check(CLI::IsMember({"merge", "decide", "slam", "nav"}));
  command->add_option("--speed", args->speed,
                      "Pace to the log's timestamps at this factor (default: lockstep)");
  command->add_option("--scenario", args->scenario_path,
                      "Scenario (default: from LOG.json; required without it)");
  command->add_option("--out", args->out_dir, "Output folder (default: LOG.replay)");
  command->add_flag("--quiet", args->quiet, "Don't echo the processes' output");
  command->add_flag("--json", args->json, "Print the summary as one JSON object");
}

namespace {

// mrslam run --log writes LOG.json beside the log: the scenario, robots and run id.
ReplaySource ReadSidecar(const std::string& sidecar_path) {
  std::ifstream in(sidecar_path);
  nlohmann::json sidecar;
  try {
    in >> sidecar;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(sidecar_path + ": " + e.what());
  }
  if (!sidecar.contains("robots") || !sidecar.contains("run_id") ||
      !sidecar.contains("scenario_file")) {
    throw InputError(sidecar_path + ": expected keys 'robots', 'run_id' and 'scenario_file'");
  }
  ReplaySource source;
  source.robots = sidecar["robots"].get<std::vector<std::string>>();
  source.run_id = sidecar["run_id"].get<int64_t>();
  source.scenario = sidecar["scenario_file"].get<std::string>();
  return source;
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The sidecar when there is one, else what the log itself tells; --scenario wins.
ReplaySource ResolveReplaySource(const ReplayArgs& args) {
  const std::string sidecar_path = args.log_path + ".json";
  if (fs::exists(sidecar_path)) {
    ReplaySource source = ReadSidecar(sidecar_path);
    if (!args.scenario_path.empty()) source.scenario = args.scenario_path;
    return source;
  }
  if (args.scenario_path.empty()) {
    throw InputError(args.log_path + ": no " + sidecar_path +
                     " (written by mrslam run --log); for a log from another recorder, such "
                     "as lcm-logger, name the run's scenario with --scenario");
  }
  ReplaySource source = InferReplaySource(args.log_path);
  source.scenario = args.scenario_path;
  return source;
}

}  // namespace

ReplaySource InferReplaySource(const std::string& log_path) {
  lcm::LogFile log(log_path, "r");
  if (!log.good()) throw InputError(log_path + ": cannot read LCM log");
  std::map<int64_t, uint64_t> messages_per_run;
  std::vector<std::pair<int64_t, std::string>> scan_robots;  // (run id, robot), first seen
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    int64_t utime = 0, run_id = 0;
    if (!lcmio::PeekHeader(event->data, event->datalen, &utime, &run_id)) continue;
    ++messages_per_run[run_id];
    mrslam::laser_scan_t scan;
    if (!EndsWith(event->channel, "_SCAN") || scan.decode(event->data, 0, event->datalen) < 0 ||
        lcmio::ScanChannel(scan.robot) != event->channel) {
      continue;
    }
    const std::pair<int64_t, std::string> key(run_id, scan.robot);
    if (std::find(scan_robots.begin(), scan_robots.end(), key) == scan_robots.end()) {
      scan_robots.push_back(key);
    }
  }
  if (messages_per_run.empty()) throw InputError(log_path + ": holds no mrslam message");
  ReplaySource source;
  source.run_id = std::max_element(messages_per_run.begin(), messages_per_run.end(),
                                   [](const auto& a, const auto& b) { return a.second < b.second; })
                      ->first;
  for (const auto& [run_id, robot] : scan_robots) {
    if (run_id == source.run_id) source.robots.push_back(robot);
  }
  if (source.robots.empty()) {
    throw InputError(log_path + ": no laser_scan_t on a <ROBOT>_SCAN channel of run " +
                     std::to_string(source.run_id) + ", so its robots are unknown");
  }
  return source;
}

int RunReplayCommand(const ReplayArgs& args, const std::string& bin_dir) {
  ReplaySource source;
  try {
    source = ResolveReplaySource(args);
  } catch (const InputError& e) {
    std::cerr << "mrslam replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::vector<std::string>& robots = source.robots;
  const int64_t run_id = source.run_id;
  const std::string& scenario = source.scenario;
  lcm::LogFile log(args.log_path, "r");
  if (!log.good()) {
    std::cerr << "mrslam replay: " << args.log_path << ": cannot read LCM log\n";
    return kExitBadInput;
  }
  const std::string out_dir = args.out_dir.empty() ? args.log_path + ".replay" : args.out_dir;
  fs::create_directories(fs::path(out_dir) / "logs");

  // Leave out what the re-run processes publish, and the old run's clock chatter.
  std::set<std::string> skipped = {lcmio::kClockAckChannel, lcmio::kParticipantsChannel,
                                   "LCM_SELF_TEST"};
  for (const auto& component : args.only) {
    for (const auto& c : ChannelsPublishedBy(component, robots)) skipped.insert(c);
  }

  std::random_device entropy;
  std::mt19937_64 rng(entropy());
  const std::string url =
      lcmio::ResolveLcmUrl("") == lcmio::kDefaultLcmUrl
          ? "udpm://239.255.76.67:" + std::to_string(20000 + static_cast<int>(rng() % 40000)) +
                "?ttl=0"
          : lcmio::ResolveLcmUrl("");
  lcmio::NodeOptions node_options;
  node_options.name = "replay";
  node_options.lcm_url = url;
  node_options.run_id = run_id;
  node_options.lockstep = false;
  lcmio::Node node(node_options);
  sim::LockstepBarrier barrier({30.0});
  node.Subscribe<mrslam::participant_t>(lcmio::kParticipantsChannel,
                                        [&](const mrslam::participant_t& p) {
                                          if (p.kind == mrslam::participant_t::KIND_HELLO) {
                                            barrier.Hello(p.participant, WallSeconds());
                                          } else {
                                            barrier.Bye(p.participant);
                                          }
                                        });
  node.Subscribe<mrslam::clock_ack_t>(lcmio::kClockAckChannel, [&](const mrslam::clock_ack_t& a) {
    barrier.Ack(a.participant, a.tick, WallSeconds());
  });
  // Record what the re-run processes publish.
  lcm::LogFile out_log((fs::path(out_dir) / "replay.lcmlog").string(), "w");
  mrslam::map_transform_set_t last_transforms;
  bool have_transforms = false;
  std::set<std::string> produced(skipped.begin(), skipped.end());
  uint64_t recorded = 0;
  node.SubscribeRaw(".*", [&](const std::string& channel, const void* data, int size) {
    if (produced.count(channel) == 0 || channel == lcmio::kClockAckChannel ||
        channel == lcmio::kParticipantsChannel || channel == "LCM_SELF_TEST") {
      return;
    }
    lcm::LogEvent event;
    event.eventnum = static_cast<int64_t>(recorded++);
    event.timestamp = 0;
    event.channel = channel;
    event.datalen = size;
    event.data = const_cast<void*>(data);
    out_log.writeEvent(&event);
    if (channel == lcmio::kMapTransformsChannel && last_transforms.decode(data, 0, size) >= 0) {
      have_transforms = true;
    }
  });

  ProcessGroupOptions group_options;
  group_options.log_dir = (fs::path(out_dir) / "logs").string();
  group_options.echo = !args.quiet;
  ProcessGroup group(group_options);
  std::vector<std::string> expected;
  std::string robot_list;
  for (const auto& r : robots) robot_list += (robot_list.empty() ? "" : ",") + r;
  const std::string url_flag = "--lcm-url=" + url;
  const std::string run_flag = "--run-id=" + std::to_string(run_id);
  try {
    for (const auto& component : args.only) {
      if (component == "merge" || component == "decide") {
        group.Start({component,
                     {bin_dir + "/mrslam-" + component, "--robots", robot_list, scenario, url_flag,
                      run_flag},
                     {}});
        expected.push_back(component);
      } else {
        for (const auto& r : robots) {
          const std::string name = component + "_" + r;
          group.Start(
              {name,
               {bin_dir + "/mrslam-" + component, "--robot", r, scenario, url_flag, run_flag},
               {}});
          expected.push_back(name);
        }
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "mrslam replay: " << e.what() << "\n";
    return 3;  // failure to start, as for mrslam run
  }
  lcmio::InstallStopSignalHandlers();
  const bool lockstep = args.speed <= 0.0;
  if (lockstep) {
    const double deadline = WallSeconds() + 30.0;
    auto all_present = [&] {
      const auto present = barrier.Participants();
      for (const auto& e : expected) {
        if (std::find(present.begin(), present.end(), e) == present.end()) return false;
      }
      return true;
    };
    while (!all_present() && WallSeconds() < deadline) node.SpinOnce(20);
  }

  uint64_t played = 0, ticks = 0;
  int64_t first_stamp = -1;
  const double wall_start = WallSeconds();
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    if (lcmio::StopSignalReceived()) break;
    if (skipped.count(event->channel)) continue;
    int64_t utime = 0, event_run = 0;
    if (!lcmio::PeekHeader(event->data, event->datalen, &utime, &event_run) ||
        event_run != run_id) {
      continue;
    }
    if (!lockstep) {
      if (first_stamp < 0) first_stamp = event->timestamp;
      const double due = wall_start + (event->timestamp - first_stamp) * 1e-6 / args.speed;
      while (WallSeconds() < due) node.SpinOnce(1);
    }
    if (event->channel == lcmio::kClockChannel) {
      mrslam::clock_tick_t tick;
      if (tick.decode(event->data, 0, event->datalen) < 0) continue;
      tick.lockstep = lockstep;
      tick.participants = barrier.Participants();
      tick.num_participants = static_cast<int32_t>(tick.participants.size());
      barrier.OpenTick(tick.tick, WallSeconds());
      node.Publish(lcmio::kClockChannel, &tick);
      ++ticks;
      double last_sent = WallSeconds();
      while (lockstep && !barrier.Ready() && !lcmio::StopSignalReceived()) {
        node.SpinOnce(5);
        barrier.DropSilent(WallSeconds());
        if (!barrier.Ready() && WallSeconds() - last_sent > 0.25) {
          node.Publish(lcmio::kClockChannel, &tick);
          last_sent = WallSeconds();
        }
      }
    } else {
      node.lcm().publish(event->channel, event->data, static_cast<unsigned>(event->datalen));
    }
    ++played;
    while (node.lcm().handleTimeout(0) > 0) {
    }
  }
  // Let the last outputs arrive.
  const double settle = WallSeconds() + 0.5;
  while (WallSeconds() < settle) node.SpinOnce(20);
  group.StopAll();

  nlohmann::json result = {{"log", args.log_path},
                           {"only", args.only},
                           {"events_played", played},
                           {"ticks", ticks},
                           {"outputs_recorded", recorded}};
  result["map_transforms"] = have_transforms ? TransformsToJson(last_transforms) : nullptr;
  result["run_id"] = run_id;
  result["robots"] = robots;
  result["out"] = out_dir;
  std::ofstream replay_json(fs::path(out_dir) / "replay.json");
  replay_json << result.dump(2) << "\n";
  if (!replay_json.flush()) {
    std::cerr << "mrslam replay: cannot write " << (fs::path(out_dir) / "replay.json") << "\n";
    return 1;
  }
  if (args.json) {
    std::cout << result.dump() << "\n";
    return 0;
  }
  std::cout << "mrslam replay: played " << played << " messages (" << ticks << " ticks) into "
            << robots.size() << " robots' " << args.only.size() << " component(s); outputs in "
            << out_dir << "\n";
  return 0;
}

}  // namespace mrslam::launcher
