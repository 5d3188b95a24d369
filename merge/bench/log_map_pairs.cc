#include "merge/bench/log_map_pairs.h"

#include <algorithm>
#include <cstdio>

#include "common/errors.h"
#include "datasets/carmen_log.h"
#include "datasets/offline_slam.h"
#include "merge/map_matcher.h"
#include "slam/bench/trajectory_metrics.h"

namespace mrslam {
namespace merge {
namespace {

struct StretchMap {
  OccupancyGrid map;
  Rigid2 map_to_reference;  // the SLAM's map frame -> the log's frame, best fit
  double residual_m = 0.0;  // ATE after that fit
};

StretchMap MapStretch(const datasets::CarmenLog& log, double from, double to,
                      const LogMapPairOptions& options) {
  datasets::OfflineSlamOptions run_options;
  run_options.odometry.seed = options.odometry_seed;
  const std::vector<datasets::LogScan> scans = datasets::SelectStretch(log, from, to);
  const datasets::OfflineSlamRun run =
      datasets::RunOfflineSlam(scans, log.has_real_odometry, run_options);
  StretchMap s;
  s.map = run.map;
  const Rigid2 best_fit = datasets::BestRigidFit(run.estimate, run.reference);
  s.map_to_reference = best_fit * run.map_to_log;
  s.residual_m = slam::AbsoluteTrajectoryError(run.reference, run.estimate, best_fit).rmse;
  return s;
}

// Area (m^2) known in both maps when B's cells are taken into A's by cells_b_to_a.
double SharedArea(const OccupancyGrid& a, const OccupancyGrid& b, const Rigid2& cells_b_to_a) {
  size_t shared = 0;
  for (int y = 0; y < b.height(); ++y) {
    for (int x = 0; x < b.width(); ++x) {
      if (b.at(x, y) < 0) continue;
      const Eigen::Vector2d p = cells_b_to_a * Eigen::Vector2d(x, y);
      const int ax = static_cast<int>(std::lround(p.x())),
                ay = static_cast<int>(std::lround(p.y()));
      if (a.ValueOr(ax, ay) >= 0) ++shared;
    }
  }
  return static_cast<double>(shared) * a.resolution() * a.resolution();
}

void AddPairsOfLog(const std::string& path, const LogMapPairOptions& options,
                   std::vector<LogMapPair>* pairs) {
  const datasets::CarmenLog log = datasets::ReadCarmenLog(path);
  if (log.scans.empty()) return;
  const std::string name = datasets::CarmenLogName(path);
  const std::string short_name = name.substr(0, name.find('-'));
  const double span = log.scans.back().time;
  std::vector<StretchMap> maps;
  for (int k = 0; k < options.stretches; ++k) {
    maps.push_back(
        MapStretch(log, span * k / options.stretches, span * (k + 1) / options.stretches, options));
  }
  for (int i = 0; i < options.stretches; ++i) {
    for (int j = i + 1; j < options.stretches; ++j) {
      LogMapPair p;
      p.log = short_name;
      p.a = maps[i].map;
      p.b = maps[j].map;
      const Rigid2 frame_b_to_a = maps[i].map_to_reference.inverse() * maps[j].map_to_reference;
      p.truth = FrameToCellTransform(frame_b_to_a, p.a.geometry, p.b.geometry);
      p.shared_m2 = SharedArea(p.a, p.b, p.truth);
      p.truth_uncertainty_m = std::max(maps[i].residual_m, maps[j].residual_m);
      p.label = "log " + short_name + " " + std::to_string(i + 1) + "+" + std::to_string(j + 1);
      if (p.shared_m2 < options.min_shared_m2) {
        std::fprintf(stderr, "%s: %.1f m^2 shared, under %.0f: not a pair\n", p.label.c_str(),
                     p.shared_m2, options.min_shared_m2);
        continue;
      }
      pairs->push_back(std::move(p));
    }
  }
}

}  // namespace

std::vector<LogMapPair> MakeLogMapPairs(const std::string& logs_dir,
                                        const LogMapPairOptions& options) {
  std::vector<LogMapPair> pairs;
  for (const std::string& path : datasets::CarmenLogsIn(logs_dir)) {
    AddPairsOfLog(path, options, &pairs);
  }
  return pairs;
}

}  // namespace merge
}  // namespace mrslam
