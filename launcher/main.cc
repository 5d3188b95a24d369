// mrslam: the launcher and command-line front end.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "common/errors.h"
#include "launcher/experiment_command.h"
#include "launcher/inject_command.h"
#include "launcher/log_maps.h"
#include "launcher/monitor_command.h"
#include "launcher/replay_command.h"
#include "launcher/run_command.h"
#include "launcher/slam_command.h"
#include "launcher/spy_command.h"
#include "mrslam_version.h"
#ifdef MRSLAM_HAVE_MERGE_CLI
#include "merge/merge_command.h"
#endif

namespace {

std::string BinaryDir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

#ifdef MRSLAM_HAVE_MERGE_CLI
// `mrslam merge ...` has its own parser; hand it the arguments from "merge" on.
int RunMerge(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) != "--log") continue;
    try {
      return mrslam::launcher::RunMergeFromLog(argc - 1, argv + 1, &mrslam::RunMergeCommand);
    } catch (const mrslam::InputError& e) {
      std::cerr << e.what() << "\n";
      return mrslam::kExitBadInput;
    }
  }
  return mrslam::RunMergeCommand(argc - 1, argv + 1);
}
#endif

// Every subcommand's arguments, and its parser, which says whether it was the one given.
struct Commands {
  mrslam::launcher::RunArgs run_args;
  CLI::App* run = nullptr;
  mrslam::launcher::MonitorArgs monitor_args;
  CLI::App* monitor = nullptr;
  mrslam::launcher::SpyArgs spy_args;
  CLI::App* spy = nullptr;
  mrslam::launcher::ReplayArgs replay_args;
  CLI::App* replay = nullptr;
  mrslam::launcher::ExperimentArgs experiment_args;
  CLI::App* experiment = nullptr;
  mrslam::launcher::InjectArgs inject_args;
  CLI::App* inject = nullptr;
  mrslam::launcher::SlamArgs slam_args;
  CLI::App* slam = nullptr;
};

void AddCommands(CLI::App* app, Commands* c) {
  c->run = app->add_subcommand("run", "Run a scenario and write a report");
  mrslam::launcher::AddRunOptions(c->run, &c->run_args);
  c->monitor = app->add_subcommand("monitor", "Terminal view of a running run");
  mrslam::launcher::AddMonitorOptions(c->monitor, &c->monitor_args);
  c->spy = app->add_subcommand("spy", "Start lcm-spy with the mrslam types");
  mrslam::launcher::AddSpyOptions(c->spy, &c->spy_args);
  c->replay = app->add_subcommand("replay", "Re-run merge/decide/... on a recorded log");
  mrslam::launcher::AddReplayOptions(c->replay, &c->replay_args);
  c->experiment =
      app->add_subcommand("experiment", "Run robot counts x policies x trials and tabulate");
  mrslam::launcher::AddExperimentOptions(c->experiment, &c->experiment_args);
  c->inject = app->add_subcommand("inject", "Publish corrupt messages on every channel of a run");
  mrslam::launcher::AddInjectOptions(c->inject, &c->inject_args);
  c->slam = app->add_subcommand("slam", "Run the SLAM offline on a CARMEN laser log");
  mrslam::launcher::AddSlamOptions(c->slam, &c->slam_args);
}

int RunParsedCommand(const Commands& c) {
  if (c.run->parsed()) return mrslam::launcher::RunScenario(c.run_args, BinaryDir());
  if (c.monitor->parsed()) return mrslam::launcher::RunMonitorCommand(c.monitor_args);
  if (c.replay->parsed()) return mrslam::launcher::RunReplayCommand(c.replay_args, BinaryDir());
  if (c.experiment->parsed())
    return mrslam::launcher::RunExperimentCommand(c.experiment_args, BinaryDir());
  if (c.inject->parsed()) return mrslam::launcher::RunInjectCommand(c.inject_args);
  if (c.spy->parsed()) return mrslam::launcher::RunSpyCommand(c.spy_args, BinaryDir());
  if (c.slam->parsed()) return mrslam::launcher::RunSlamCommand(c.slam_args);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef MRSLAM_HAVE_MERGE_CLI
  if (argc >= 2 && std::string(argv[1]) == "merge") return RunMerge(argc, argv);
#endif
  CLI::App app{"mrslam: multi-robot SLAM with map merging and coordinated exploration"};
  app.require_subcommand(1);
  const std::string version =
      std::string("mrslam ") + MRSLAM_VERSION + " (" + MRSLAM_GIT_HASH + ")";
  app.set_version_flag("--version", version);
  Commands commands;
  AddCommands(&app, &commands);
  app.footer(
      "Also: mrslam merge A B [--method paper|akaze|orb] [--json] [--out merged.png]\n"
      "      mrslam merge --log FILE --robots A,B [--at T] [--method ...] [--json] [--out ...]");
  for (CLI::App* command : app.get_subcommands({})) command->set_version_flag("--version", version);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return RunParsedCommand(commands);
}
