#include "slam/bench/log_cases.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "common/errors.h"
#include "datasets/carmen_log.h"
#include "datasets/offline_figures_json.h"
#include "datasets/offline_slam.h"

namespace mrslam {
namespace slam {
namespace {

namespace fs = std::filesystem;

// "intel" selects intel-corrected.log.gz as well as a log named intel.log.
bool Selected(const std::string& name, const std::vector<std::string>& only) {
  if (only.empty()) return true;
  return std::any_of(only.begin(), only.end(), [&](const std::string& wanted) {
    return name == wanted || name.rfind(wanted + "-", 0) == 0;
  });
}

std::vector<fs::path> FindLogs(const LogCaseOptions& options) {
  std::vector<fs::path> logs;
  for (const std::string& path : datasets::CarmenLogsIn(options.logs_dir)) {
    if (Selected(datasets::CarmenLogName(path), options.only)) logs.push_back(path);
  }
  if (logs.empty()) {
    throw InputError(options.logs_dir + ": no CARMEN log (*.log, *.log.gz, *.clf) here" +
                     (options.only.empty() ? "" : " of those --only names"));
  }
  return logs;
}

// amortised_ms: every scan's CPU over the scans, loop closures and map rebuilds included.
void PrintRow(const std::string& name, uint64_t seed, const datasets::OfflineSlamFigures& f,
              double amortised_ms) {
  std::printf(
      "%-15s seed %2lu %4d scans | ATE rmse %.3f m | RPE(1 m) %.3f m | RPE(10 m) %.3f m "
      "(%.2f %%) | walls within 10 cm %.1f %% (best fit %.1f %%) | scan amortised %.2f ms median "
      "%.2f ms p95 %.2f ms | %ld loop closures\n",
      name.c_str(), static_cast<unsigned long>(seed), f.scans, f.ate.rmse, f.rpe_1m.translation,
      f.rpe_10m.translation, f.rpe_10m_percent, 100.0 * f.wall_agreement,
      100.0 * f.wall_agreement_aligned, amortised_ms, f.ms_median, f.ms_p95,
      static_cast<long>(f.loop_closures));
  std::fflush(stdout);
}

}  // namespace

nlohmann::json RunLogCases(const LogCaseOptions& options) {
  nlohmann::json results = nlohmann::json::array();
  for (const fs::path& path : FindLogs(options)) {
    const datasets::CarmenLog log = datasets::ReadCarmenLog(path.string());
    const std::vector<datasets::LogScan> scans = datasets::SelectStretch(log, 0.0, -1.0);
    for (const uint64_t seed : options.seeds) {
      datasets::OfflineSlamOptions run_options;
      run_options.odometry.seed = seed;
      run_options.slam = options.slam;
      const datasets::OfflineSlamRun run =
          datasets::RunOfflineSlam(scans, log.has_real_odometry, run_options);
      const datasets::OfflineSlamFigures figures = datasets::EvaluateOfflineSlam(run, run_options);
      const double amortised_ms =
          run.scan_ms.empty()
              ? 0.0
              : std::accumulate(run.scan_ms.begin(), run.scan_ms.end(), 0.0) / run.scan_ms.size();
      if (options.print)
        PrintRow(datasets::CarmenLogName(path.string()), seed, figures, amortised_ms);
      nlohmann::json row = datasets::OfflineFiguresJson(log, figures);
      row["scenario"] = "log:" + datasets::CarmenLogName(path.string());
      row["seed"] = seed;
      results.push_back(std::move(row));
    }
  }
  return results;
}

}  // namespace slam
}  // namespace mrslam
