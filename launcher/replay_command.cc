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
#include "common/wall_clock.h"
#include "launcher/process_group.h"
#include "lcmio/channels.h"
#include "lcmio/node.h"
#include "sim/clock/lockstep_barrier.h"

namespace mrslam::launcher {
namespace {

namespace fs = std::filesystem;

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

namespace {

// The channels left out of the played log: what the re-run processes publish, and the old
// run's clock chatter.
std::set<std::string> SkippedChannels(const ReplayArgs& args,
                                      const std::vector<std::string>& robots) {
  std::set<std::string> skipped = {lcmio::kClockAckChannel, lcmio::kParticipantsChannel,
                                   "LCM_SELF_TEST"};
  for (const auto& component : args.only) {
    for (const auto& c : ChannelsPublishedBy(component, robots)) skipped.insert(c);
  }
  return skipped;
}

// The environment's URL, else a random port of its own, so that the replay meets no live run.
std::string ReplayLcmUrl() {
  std::random_device entropy;
  std::mt19937_64 rng(entropy());
  return lcmio::ResolveLcmUrl("") == lcmio::kDefaultLcmUrl
             ? "udpm://239.255.76.67:" + std::to_string(20000 + static_cast<int>(rng() % 40000)) +
                   "?ttl=0"
             : lcmio::ResolveLcmUrl("");
}

lcmio::NodeOptions ReplayNodeOptions(const std::string& url, int64_t run_id) {
  lcmio::NodeOptions node_options;
  node_options.name = "replay";
  node_options.lcm_url = url;
  node_options.run_id = run_id;
  node_options.lockstep = false;
  return node_options;
}

// The replay owns the clock: the re-run processes' hellos, byes and acks go to its barrier.
void FeedBarrier(lcmio::Node* node, sim::LockstepBarrier* barrier) {
  node->Subscribe<mrslam::participant_t>(lcmio::kParticipantsChannel,
                                         [barrier](const mrslam::participant_t& p) {
                                           if (p.kind == mrslam::participant_t::KIND_HELLO) {
                                             barrier->Hello(p.participant, WallSeconds());
                                           } else {
                                             barrier->Bye(p.participant);
                                           }
                                         });
  node->Subscribe<mrslam::clock_ack_t>(lcmio::kClockAckChannel,
                                       [barrier](const mrslam::clock_ack_t& a) {
                                         barrier->Ack(a.participant, a.tick, WallSeconds());
                                       });
}

// Records what the re-run processes publish (the skipped channels) into an LCM log, and
// keeps the last map transforms for replay.json.
class OutputRecorder {
 public:
  OutputRecorder(const std::string& log_path, const std::set<std::string>& produced)
      : log_(log_path, "w"), produced_(produced) {}

  void Record(const std::string& channel, const void* data, int size) {
    if (produced_.count(channel) == 0 || channel == lcmio::kClockAckChannel ||
        channel == lcmio::kParticipantsChannel || channel == "LCM_SELF_TEST") {
      return;
    }
    lcm::LogEvent event;
    event.eventnum = static_cast<int64_t>(recorded_++);
    event.timestamp = 0;
    event.channel = channel;
    event.datalen = size;
    event.data = const_cast<void*>(data);
    log_.writeEvent(&event);
    if (channel == lcmio::kMapTransformsChannel && last_transforms_.decode(data, 0, size) >= 0) {
      have_transforms_ = true;
    }
  }

  bool good() const { return log_.good(); }
  uint64_t recorded() const { return recorded_; }
  nlohmann::json TransformsJson() const {
    return have_transforms_ ? TransformsToJson(last_transforms_) : nlohmann::json(nullptr);
  }

 private:
  lcm::LogFile log_;
  std::set<std::string> produced_;
  mrslam::map_transform_set_t last_transforms_;
  bool have_transforms_ = false;
  uint64_t recorded_ = 0;
};

// Starts the components of --only (merge and decide once, slam and nav per robot) and
// returns the participants the clock waits for. Throws when one cannot be started.
std::vector<std::string> StartComponents(const ReplayArgs& args, const ReplaySource& source,
                                         const std::string& url, const std::string& bin_dir,
                                         ProcessGroup* group) {
  std::vector<std::string> expected;
  std::string robot_list;
  for (const auto& r : source.robots) robot_list += (robot_list.empty() ? "" : ",") + r;
  const std::string url_flag = "--lcm-url=" + url;
  const std::string run_flag = "--run-id=" + std::to_string(source.run_id);
  for (const auto& component : args.only) {
    if (component == "merge" || component == "decide") {
      group->Start({component,
                    {bin_dir + "/mrslam-" + component, "--robots", robot_list, source.scenario,
                     url_flag, run_flag},
                    {}});
      expected.push_back(component);
    } else {
      for (const auto& r : source.robots) {
        const std::string name = component + "_" + r;
        group->Start(
            {name,
             {bin_dir + "/mrslam-" + component, "--robot", r, source.scenario, url_flag, run_flag},
             {}});
        expected.push_back(name);
      }
    }
  }
  return expected;
}

// Waits up to 30 s for every expected participant's hello.
void AwaitParticipants(lcmio::Node* node, const sim::LockstepBarrier& barrier,
                       const std::vector<std::string>& expected) {
  const double deadline = WallSeconds() + 30.0;
  auto all_present = [&] {
    const auto present = barrier.Participants();
    for (const auto& e : expected) {
      if (std::find(present.begin(), present.end(), e) == present.end()) return false;
    }
    return true;
  };
  while (!all_present() && WallSeconds() < deadline) node->SpinOnce(20);
}

struct PlayedCounts {
  uint64_t played = 0;
  uint64_t ticks = 0;
};

// Plays the log's messages of the run, except the skipped channels, into the re-run
// processes: in lockstep as fast as they acknowledge the clock, else paced to the log's
// timestamps at --speed.
class LogPlayer {
 public:
  LogPlayer(const ReplayArgs& args, int64_t run_id, const std::set<std::string>& skipped,
            lcmio::Node* node, sim::LockstepBarrier* barrier)
      : args_(args),
        run_id_(run_id),
        skipped_(skipped),
        node_(node),
        barrier_(barrier),
        lockstep_(args.speed <= 0.0) {}

  PlayedCounts Play(lcm::LogFile* log) {
    int64_t first_stamp = -1;
    const double wall_start = WallSeconds();
    while (const lcm::LogEvent* event = log->readNextEvent()) {
      if (lcmio::StopSignalReceived()) break;
      if (skipped_.count(event->channel)) continue;
      int64_t utime = 0, event_run = 0;
      if (!lcmio::PeekHeader(event->data, event->datalen, &utime, &event_run) ||
          event_run != run_id_) {
        continue;
      }
      if (!lockstep_) {
        if (first_stamp < 0) first_stamp = event->timestamp;
        const double due = wall_start + (event->timestamp - first_stamp) * 1e-6 / args_.speed;
        while (WallSeconds() < due) node_->SpinOnce(1);
      }
      if (event->channel == lcmio::kClockChannel) {
        if (!PlayTick(*event)) continue;
      } else {
        node_->lcm().publish(event->channel, event->data, static_cast<unsigned>(event->datalen));
      }
      ++counts_.played;
      while (node_->lcm().handleTimeout(0) > 0) {
      }
    }
    return counts_;
  }

 private:
  // Publishes a logged tick to the replay's participants; in lockstep waits for all their
  // acks, resending it every 0.25 s. False when the tick does not decode.
  bool PlayTick(const lcm::LogEvent& event) {
    mrslam::clock_tick_t tick;
    if (tick.decode(event.data, 0, event.datalen) < 0) return false;
    tick.lockstep = lockstep_;
    tick.participants = barrier_->Participants();
    tick.num_participants = static_cast<int32_t>(tick.participants.size());
    barrier_->OpenTick(tick.tick, WallSeconds());
    node_->Publish(lcmio::kClockChannel, &tick);
    ++counts_.ticks;
    double last_sent = WallSeconds();
    while (lockstep_ && !barrier_->Ready() && !lcmio::StopSignalReceived()) {
      node_->SpinOnce(5);
      barrier_->DropSilent(WallSeconds());
      if (!barrier_->Ready() && WallSeconds() - last_sent > 0.25) {
        node_->Publish(lcmio::kClockChannel, &tick);
        last_sent = WallSeconds();
      }
    }
    return true;
  }

  const ReplayArgs& args_;
  const int64_t run_id_;
  const std::set<std::string>& skipped_;
  lcmio::Node* node_;
  sim::LockstepBarrier* barrier_;
  const bool lockstep_;
  PlayedCounts counts_;
};

// OUT/replay.json and the summary on stdout.
int ReportReplay(const ReplayArgs& args, const ReplaySource& source, const std::string& out_dir,
                 const PlayedCounts& counts, const OutputRecorder& recorder) {
  nlohmann::json result = {{"log", args.log_path},
                           {"only", args.only},
                           {"events_played", counts.played},
                           {"ticks", counts.ticks},
                           {"outputs_recorded", recorder.recorded()}};
  result["map_transforms"] = recorder.TransformsJson();
  result["run_id"] = source.run_id;
  result["robots"] = source.robots;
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
  std::cout << "mrslam replay: played " << counts.played << " messages (" << counts.ticks
            << " ticks) into " << source.robots.size() << " robots' " << args.only.size()
            << " component(s); outputs in " << out_dir << "\n";
  return 0;
}

}  // namespace

int RunReplayCommand(const ReplayArgs& args, const std::string& bin_dir) {
  ReplaySource source;
  try {
    source = ResolveReplaySource(args);
  } catch (const InputError& e) {
    std::cerr << "mrslam replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  lcm::LogFile log(args.log_path, "r");
  if (!log.good()) {
    std::cerr << "mrslam replay: " << args.log_path << ": cannot read LCM log\n";
    return kExitBadInput;
  }
  const std::string out_dir = args.out_dir.empty() ? args.log_path + ".replay" : args.out_dir;
  std::error_code error;
  fs::create_directories(fs::path(out_dir) / "logs", error);
  if (error) {
    std::cerr << "mrslam replay: cannot create output folder " << out_dir << ": " << error.message()
              << "\n";
    return kExitBadInput;
  }
  const std::set<std::string> skipped = SkippedChannels(args, source.robots);
  const std::string url = ReplayLcmUrl();
  lcmio::Node node(ReplayNodeOptions(url, source.run_id));
  sim::LockstepBarrier barrier({30.0});
  FeedBarrier(&node, &barrier);
  const std::string recording = (fs::path(out_dir) / "replay.lcmlog").string();
  OutputRecorder recorder(recording, skipped);
  if (!recorder.good()) {
    std::cerr << "mrslam replay: cannot write " << recording << "\n";
    return 1;
  }
  node.SubscribeRaw(".*", [&recorder](const std::string& channel, const void* data, int size) {
    recorder.Record(channel, data, size);
  });
  ProcessGroupOptions group_options;
  group_options.log_dir = (fs::path(out_dir) / "logs").string();
  group_options.echo = !args.quiet;
  ProcessGroup group(group_options);
  std::vector<std::string> expected;
  try {
    expected = StartComponents(args, source, url, bin_dir, &group);
  } catch (const std::exception& e) {
    std::cerr << "mrslam replay: " << e.what() << "\n";
    return 3;  // failure to start, as for mrslam run
  }
  lcmio::InstallStopSignalHandlers();
  if (args.speed <= 0.0) AwaitParticipants(&node, barrier, expected);
  const PlayedCounts counts = LogPlayer(args, source.run_id, skipped, &node, &barrier).Play(&log);
  // Let the last outputs arrive.
  const double settle = WallSeconds() + 0.5;
  while (WallSeconds() < settle) node.SpinOnce(20);
  group.StopAll();
  return ReportReplay(args, source, out_dir, counts, recorder);
}

}  // namespace mrslam::launcher
