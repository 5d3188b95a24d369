#ifndef MRSLAM_LAUNCHER_REPLAY_COMMAND_H_
#define MRSLAM_LAUNCHER_REPLAY_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace mrslam::launcher {

struct ReplayArgs {
  std::string log_path;
  std::vector<std::string> only = {"merge"};  // processes to run again on the log
  double speed = 0.0;         // 0: lockstep (as fast as the processes allow), else pace
  std::string scenario_path;  // default: from the log's sidecar (LOG.json)
  std::string out_dir;        // the replayed processes' outputs are recorded here
  bool quiet = false;
  bool json = false;  // print the summary as one JSON object
};

// Which run a log holds and what it needs to be replayed.
struct ReplaySource {
  std::vector<std::string> robots;
  int64_t run_id = 0;
  std::string scenario;
};

// A log without mrslam's LOG.json (recorded by stock lcm-logger): the run id that most
// messages carry and, in order of first appearance, the robot of every laser scan on a
// <ROBOT>_SCAN channel of that run. Throws InputError naming the log when it holds no run.
ReplaySource InferReplaySource(const std::string& log_path);

void AddReplayOptions(CLI::App* command, ReplayArgs* args);
// `mrslam replay`: plays a recorded run into fresh merge/decide/... processes, in lockstep so
// that they see exactly what the live ones saw, and records what they publish into
// OUT/replay.lcmlog (plus OUT/replay.json with the last transforms).
int RunReplayCommand(const ReplayArgs& args, const std::string& bin_dir);

// Channels a component publishes: the replay leaves these out of the log it plays, since the
// re-run component produces them anew.
std::vector<std::string> ChannelsPublishedBy(const std::string& component,
                                             const std::vector<std::string>& robots);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_REPLAY_COMMAND_H_
