#include "launcher/slam_command.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/options_section.h"
#include "datasets/carmen_log.h"
#include "datasets/offline_figures_json.h"
#include "datasets/offline_outputs.h"
#include "datasets/offline_slam.h"
#include "slam/app/slam_config.h"

namespace mrslam::launcher {
namespace {

void PrintSummary(const datasets::OfflineSlamFigures& f) {
  std::printf(
      "%d scans | ATE %.3f m | RPE 1 m %.3f m %.4f rad | RPE 10 m %.3f m (%.2f %%) %.4f rad | "
      "walls %.1f %% (best fit %.1f %%) | %.2f ms median, %.2f ms p95 per scan\n",
      f.scans, f.ate.rmse, f.rpe_1m.translation, f.rpe_1m.rotation, f.rpe_10m.translation,
      f.rpe_10m_percent, f.rpe_10m.rotation, 100.0 * f.wall_agreement,
      100.0 * f.wall_agreement_aligned, f.ms_median, f.ms_p95);
}

// The `slam:` section of a YAML file, read as mrslam-slam reads a scenario's, so that a
// scenario that runs log robots gives `mrslam slam` the same SLAM. Throws InputError naming
// the file (and the key).
slam::SlamOptions ReadSlamOptionsFile(const std::string& path) {
  const YAML::Node root = LoadYamlMapping(path, "the SLAM options file");
  if (!root["slam"] || !root["slam"].IsMap()) {
    throw InputError(path + ": expected a 'slam:' mapping at the top level");
  }
  Section section(path, "slam", root["slam"]);
  return slam::ReadSlamProcessOptions(section).slam;
}

}  // namespace

void AddSlamOptions(CLI::App* command, SlamArgs* args) {
  command->add_option("log", args->log_path, "CARMEN log (gzip or plain)")->required();
  command->add_option("--from", args->from, "start, s since the log's first scan");
  command->add_option("--to", args->to, "end, s since the log's first scan (< 0: the end)");
  command->add_option("--seed", args->seed, "seed of the odometry drift");
  command
      ->add_option("--odometry-noise", args->odometry_noise,
                   "fractions of x, y and angle motion (Stage's odom_error; 0,0,0: none)")
      ->delimiter(',')
      ->expected(3)
      ->check(CLI::NonNegativeNumber);
  command->add_option("--slam-options", args->slam_options_path,
                      "YAML file whose 'slam:' section sets the SLAM's options (a scenario's will "
                      "do); other keys are ignored");
  command->add_option("--out", args->out_dir,
                      "write map.pgm/yaml, trajectory.tum, reference.tum, final.png here");
  command->add_flag("--json", args->json, "print the figures as JSON");
}

int RunSlamCommand(const SlamArgs& args) {
  datasets::CarmenLog log;
  std::vector<datasets::LogScan> scans;
  datasets::OfflineSlamOptions options;
  try {
    if (!args.slam_options_path.empty()) options.slam = ReadSlamOptionsFile(args.slam_options_path);
    log = datasets::ReadCarmenLog(args.log_path);
    scans = datasets::SelectStretch(log, args.from, args.to);
  } catch (const InputError& e) {
    std::cerr << "mrslam slam: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (scans.empty()) {
    std::cerr << "mrslam slam: " << args.log_path << ": no scans between --from and --to\n";
    return kExitBadInput;
  }
  options.odometry.seed = args.seed;
  options.odometry.noise.error_x = args.odometry_noise[0];
  options.odometry.noise.error_y = args.odometry_noise[1];
  options.odometry.noise.error_angle = args.odometry_noise[2];
  const datasets::OfflineSlamRun run =
      datasets::RunOfflineSlam(scans, log.has_real_odometry, options);
  const datasets::OfflineSlamFigures figures = datasets::EvaluateOfflineSlam(run, options);
  if (!args.out_dir.empty()) {
    try {
      datasets::WriteOfflineOutputs(args.out_dir, run);
    } catch (const std::exception& e) {
      std::cerr << "mrslam slam: " << e.what() << "\n";
      return 1;
    }
  }
  if (args.json) {
    std::cout << datasets::OfflineFiguresJson(log, figures).dump(2) << "\n";
  } else {
    PrintSummary(figures);
  }
  return 0;
}

}  // namespace mrslam::launcher
