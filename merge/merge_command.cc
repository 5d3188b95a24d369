#include "merge/merge_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "common/errors.h"
#include "common/map_image.h"
#include "merge/grid_fusion.h"
#include "merge/map_matcher.h"

namespace mrslam {
namespace {

LoadedMap LoadUsableMap(const std::string& path) {
  LoadedMap loaded = LoadMapImage(path);
  if (loaded.grid.width() == 0 || loaded.grid.height() == 0) {
    throw InputError(path + ": map image is empty (0 pixels)");
  }
  const CellCounts counts = CountCells(loaded.grid);
  if (counts.free + counts.occupied == 0) {
    throw InputError(path + ": map has no known cell (all unknown)");
  }
  return loaded;
}

// The image-pixel transform of the issue (x = column, y = row from the top, pixel centres at
// integers) from B's pixels to A's, given the metric transform of their frames.
void PixelTransform(const GridGeometry& a, const GridGeometry& b, const Rigid2& frame_b_to_a,
                    double* tx, double* ty, double* theta) {
  auto to_a_pixel = [&](double col, double row) {
    const double cx = col, cy = (b.height - 1) - row;  // B pixel -> B cell
    const Eigen::Vector2d p_b = b.origin + b.resolution * Eigen::Vector2d(cx + 0.5, cy + 0.5);
    const Eigen::Vector2d p_a = frame_b_to_a * p_b;
    const Eigen::Vector2d cell_a = (p_a - a.origin) / a.resolution - Eigen::Vector2d(0.5, 0.5);
    return Eigen::Vector2d(cell_a.x(), (a.height - 1) - cell_a.y());
  };
  const Eigen::Vector2d o = to_a_pixel(0.0, 0.0);
  const Eigen::Vector2d e = to_a_pixel(1.0, 0.0);
  *tx = o.x();
  *ty = o.y();
  *theta = std::atan2(e.y() - o.y(), e.x() - o.x());
}

// What the command prints of one estimate: the image-pixel transform and, when rejected, why.
struct Report {
  double tx = 0, ty = 0, theta = 0;
  std::string reason;
};

Report MakeReport(const LoadedMap& a, const LoadedMap& b, const merge::FrameEstimate& estimate) {
  const merge::MergeResult& r = estimate.result;
  Report report;
  // Without any estimate (rejected early) the transform fields are zero.
  if (r.has_transform) {
    PixelTransform(a.grid.geometry, b.grid.geometry, estimate.frame_b_to_a, &report.tx, &report.ty,
                   &report.theta);
  }
  if (!r.accepted) {
    report.reason = merge::RejectReasonName(r.reason);
    if (!r.detail.empty()) report.reason += ": " + r.detail;
  }
  return report;
}

void PrintJson(const merge::MergeResult& r, const Report& report) {
  nlohmann::json j;
  j["accepted"] = r.accepted;
  j["tx"] = report.tx;
  j["ty"] = report.ty;
  j["theta_deg"] = report.theta * 180.0 / M_PI;
  j["similarity"] = r.similarity;
  j["wall_agreement"] = r.wall_agreement;
  j["inliers"] = r.inliers;
  // The uniqueness check's least loss of wall support over its shifts; absent when not run.
  if (r.distinguishing_walls >= 0) j["distinguishing_walls"] = r.distinguishing_walls;
  if (r.conflicting_walls >= 0) j["conflicting_walls"] = r.conflicting_walls;
  j["time_ms"] = r.time_ms;
  // Which stage decided, and each stage's CPU ms (the fallback's is 0 when it did not run).
  if (!r.stage.empty()) j["stage"] = r.stage;
  j["stage_cpu_ms"] = {{"detect", r.stage_ms[0]},     {"describe", r.stage_ms[1]},
                       {"candidates", r.stage_ms[2]}, {"ransac", r.stage_ms[3]},
                       {"verify", r.stage_ms[4]},     {"fallback", r.stage_ms[5]},
                       {"dense", r.stage_ms[6]},      {"drift", r.stage_ms[7]}};
  if (!r.accepted) j["reason"] = report.reason;
  std::cout << j.dump() << std::endl;
}

void PrintText(const merge::MergeResult& r, const Report& report, const std::string& method) {
  std::cout << (r.accepted ? "accepted" : "rejected") << " (" << method << ")\n"
            << "tx " << report.tx << " ty " << report.ty << " theta_deg "
            << report.theta * 180.0 / M_PI << "\n"
            << "similarity " << r.similarity << " wall_agreement " << r.wall_agreement
            << " inliers " << r.inliers << " time_ms " << r.time_ms << "\n";
  if (!r.accepted) std::cout << "reason: " << report.reason << "\n";
}

void WriteMerged(const LoadedMap& a, const LoadedMap& b, const merge::FrameEstimate& estimate,
                 const std::string& out_path) {
  if (!estimate.result.accepted) {
    std::cerr << "not writing " << out_path << ": the maps were not merged\n";
    return;
  }
  const OccupancyGrid merged =
      merge::FuseGrids({{&a.grid, Rigid2::Identity()}, {&b.grid, estimate.frame_b_to_a}});
  SaveGridImage(merged, out_path);
}

}  // namespace

int RunMergeCommand(int argc, char** argv) {
  CLI::App app{"Estimates the rigid transform between two map images and merges them."};
  app.name(argc > 0 ? argv[0] : "merge");
  std::string path_a, path_b, method = "paper", out_path;
  bool json = false;
  app.add_option("A", path_a, "reference map image (PGM/PNG or ROS yaml)")->required();
  app.add_option("B", path_b, "map image to place into A")->required();
  app.add_option("--method", method, "paper, paper-first, paper-exact, akaze or orb")
      ->check(CLI::IsMember(merge::MatcherMethods()));
  app.add_flag("--json", json, "print one JSON object on stdout");
  app.add_option("--out", out_path, "write the merged map image (when accepted)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    const LoadedMap a = LoadUsableMap(path_a);
    const LoadedMap b = LoadUsableMap(path_b);
    cv::setNumThreads(1);
    const std::unique_ptr<merge::MapMatcher> matcher = merge::CreateMatcher(method);
    const merge::FrameEstimate estimate = merge::EstimateFrameTransform(*matcher, a.grid, b.grid);
    const Report report = MakeReport(a, b, estimate);
    if (json) {
      PrintJson(estimate.result, report);
    } else {
      PrintText(estimate.result, report, matcher->name());
    }
    if (!out_path.empty()) WriteMerged(a, b, estimate, out_path);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return kExitBadInput;
  }
  return 0;
}

}  // namespace mrslam
