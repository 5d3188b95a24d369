#include "slam/multi_resolution_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrslam {
namespace slam {
namespace {

int CellIndex(double coordinate, double inverse_resolution) {
  return static_cast<int>(std::floor(coordinate * inverse_resolution));
}

}  // namespace

MultiResolutionMap::MultiResolutionMap(const MultiResolutionMapOptions& options)
    : options_(options) {
  if (options.num_levels < 1 || options.num_levels > 8) {
    throw std::invalid_argument("MultiResolutionMap: num_levels must be in [1, 8]");
  }
  double resolution = options.resolution;
  for (int k = 0; k < options.num_levels; ++k) {
    levels_.emplace_back(resolution, options.log_odds);
    resolution *= 2.0;
  }
}

void MultiResolutionMap::InsertScan(const Eigen::Vector2d& origin,
                                    const std::vector<Eigen::Vector2d>& hits,
                                    const std::vector<Eigen::Vector2d>& free_ends) {
  static const std::vector<Eigen::Vector2d> kNoMissEnds;
  InsertScan(origin, hits, kNoMissEnds, free_ends);
}

MultiResolutionMap::ScanBounds MultiResolutionMap::BoundsOf(
    const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& hits,
    const std::vector<Eigen::Vector2d>& free_ends) {
  ScanBounds bounds{origin, origin};
  for (const Eigen::Vector2d& p : hits) {
    bounds.low = bounds.low.cwiseMin(p);
    bounds.high = bounds.high.cwiseMax(p);
  }
  for (const Eigen::Vector2d& p : free_ends) {
    bounds.low = bounds.low.cwiseMin(p);
    bounds.high = bounds.high.cwiseMax(p);
  }
  return bounds;
}

int MultiResolutionMap::MarginCells(const LogOddsGrid& grid) const {
  return std::max(8, static_cast<int>(options_.growth_margin_m * (1.0 / grid.resolution())));
}

void MultiResolutionMap::ResetFor(const std::vector<ScanBounds>& scans) {
  for (LogOddsGrid& grid : levels_) {
    const double inv = 1.0 / grid.resolution();
    const int margin = MarginCells(grid);
    LogOddsGrid::Window window;
    for (const ScanBounds& b : scans) {
      window =
          LogOddsGrid::GrownWindow(window, CellIndex(b.low.x(), inv), CellIndex(b.low.y(), inv),
                                   CellIndex(b.high.x(), inv), CellIndex(b.high.y(), inv), margin);
    }
    grid.Reset(window);
  }
  empty_ = true;
}

void MultiResolutionMap::InsertScan(const Eigen::Vector2d& origin,
                                    const std::vector<Eigen::Vector2d>& hits,
                                    const std::vector<Eigen::Vector2d>& miss_ends,
                                    const std::vector<Eigen::Vector2d>& free_ends) {
  if (!miss_ends.empty() && miss_ends.size() != hits.size()) {
    throw std::invalid_argument("MultiResolutionMap::InsertScan: miss_ends size mismatch");
  }
  const std::vector<Eigen::Vector2d>& miss_to = miss_ends.empty() ? hits : miss_ends;
  // One bounding box for the whole scan, so a level grows at most once per scan.
  const ScanBounds bounds = BoundsOf(origin, hits, free_ends);
  const Eigen::Vector2d& low = bounds.low;
  const Eigen::Vector2d& high = bounds.high;
  for (LogOddsGrid& grid : levels_) {
    const double inv = 1.0 / grid.resolution();
    const int margin = MarginCells(grid);
    grid.GrowToContain(CellIndex(low.x(), inv), CellIndex(low.y(), inv), CellIndex(high.x(), inv),
                       CellIndex(high.y(), inv), margin);
    grid.BeginScan();
    const int ox = CellIndex(origin.x(), inv);
    const int oy = CellIndex(origin.y(), inv);
    // Hits first, so that a cell holding an endpoint is never also counted as a miss.
    for (const Eigen::Vector2d& p : hits) {
      grid.MarkHit(CellIndex(p.x(), inv), CellIndex(p.y(), inv));
    }
    for (const Eigen::Vector2d& p : miss_to) {
      grid.TraceMisses(ox, oy, CellIndex(p.x(), inv), CellIndex(p.y(), inv));
    }
    for (const Eigen::Vector2d& p : free_ends) {
      const int ex = CellIndex(p.x(), inv);
      const int ey = CellIndex(p.y(), inv);
      grid.TraceMisses(ox, oy, ex, ey);
      grid.MarkMiss(ex, ey);
    }
    grid.RefreshMatchField(CellIndex(low.x(), inv) - 1, CellIndex(low.y(), inv) - 1,
                           CellIndex(high.x(), inv) + 1, CellIndex(high.y(), inv) + 1);
  }
  empty_ = false;
}

}  // namespace slam
}  // namespace mrslam
