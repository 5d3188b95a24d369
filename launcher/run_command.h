#ifndef MRSLAM_LAUNCHER_RUN_COMMAND_H_
#define MRSLAM_LAUNCHER_RUN_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrslam::launcher {

struct RunArgs {
  std::string scenario_path;
  std::string out_dir;
  std::optional<uint64_t> seed;
  std::optional<double> time_limit;
  std::optional<double> realtime;  // factor; 0 or unset: lockstep
  std::string lcm_url;
  std::optional<int64_t> run_id;     // unset: random, so two runs on one URL never mix; every
                                     // host of a run split over machines must share it
  std::string controller = "auto";   // auto, explore, wander, none
  std::vector<std::string> without;  // components to leave out: slam, merge, nav, decide, render
  bool quiet = false;
  bool json = false;               // the summary as one JSON object on stdout (implies quiet)
  std::string log_path;            // record every channel into this LCM log
  double snapshot_every_s = 10.0;  // renderer snapshots, simulated seconds
  bool video = false;
  std::string policy;  // passed to mrslam-decide (paper, nearest, utility)
  // Splitting one run over several machines (README "Running across real machines"):
  std::vector<std::string> only;    // start only these here (sim, slam, nav, merge, decide,
                                    // render); empty: all. The rest is expected from elsewhere
  std::vector<std::string> robots;  // slam/nav only for these robots here; empty: every robot
  double clock_silence_s = 10.0;    // without the sim here: the run is over once its clock
                                    // (resent every 0.25 s while it waits) is silent this long
};

// `mrslam run`: registers its options on a subcommand.
void AddRunOptions(CLI::App* command, RunArgs* args);
// Starts the run's processes, waits for its end, writes OUT/report.json. Returns 0 when the
// run finished, 1 when the time limit ended it first, 2 on bad input, 3 when a process could
// not be started or the simulator failed, 130 on Ctrl-C.
// Without the sim in --only, it only starts its share of a run whose clock is elsewhere and
// returns 0 once that clock has stopped (1 if one of its processes failed first, 3 if one
// could not be started).
int RunScenario(const RunArgs& args, const std::string& bin_dir);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_RUN_COMMAND_H_
