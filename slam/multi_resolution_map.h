#ifndef MRSLAM_SLAM_MULTI_RESOLUTION_MAP_H_
#define MRSLAM_SLAM_MULTI_RESOLUTION_MAP_H_

#include <Eigen/Core>
#include <vector>

#include "common/occupancy_grid.h"
#include "slam/log_odds_grid.h"

namespace mrslam {
namespace slam {

struct MultiResolutionMapOptions {
  double resolution = 0.05;      // m per cell of the finest level
  int num_levels = 3;            // level k has resolution * 2^k; at least 3
  LogOddsOptions log_odds;       // how hits and misses change a cell
  double growth_margin_m = 4.0;  // room added on a side that grows
};

// Hector mapping's map pyramid: the same beams are inserted into every level, each with
// half the resolution of the one below. Level 0 is the finest.
class MultiResolutionMap {
 public:
  explicit MultiResolutionMap(const MultiResolutionMapOptions& options);

  int num_levels() const { return static_cast<int>(levels_.size()); }
  const LogOddsGrid& level(int k) const { return levels_[k]; }
  double resolution() const { return levels_[0].resolution(); }
  bool empty() const { return empty_; }

  // Inserts one scan taken from `origin` (map frame): each hit marks the cells on the way
  // free and its own cell occupied; each free-only end (a beam without a return, cut to a
  // clearing distance) marks the cells on the way free and nothing at its end.
  void InsertScan(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& hits,
                  const std::vector<Eigen::Vector2d>& free_ends);
  // The same, but the misses of hit i stop at miss_ends[i] (short of the hit, so that cells
  // within the range noise of a wall are not cleared by beams that happen to end behind
  // them: otherwise walls drift away from the sensor by a fraction of the noise).
  // miss_ends is empty (misses up to each hit) or as long as hits.
  void InsertScan(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& hits,
                  const std::vector<Eigen::Vector2d>& miss_ends,
                  const std::vector<Eigen::Vector2d>& free_ends);

  // The map-frame box a scan's insertion must hold: its origin, hits and free-only ends.
  struct ScanBounds {
    Eigen::Vector2d low, high;
  };
  static ScanBounds BoundsOf(const Eigen::Vector2d& origin,
                             const std::vector<Eigen::Vector2d>& hits,
                             const std::vector<Eigen::Vector2d>& free_ends);
  // Empties the map and sizes every level as inserting scans with these bounds, in this
  // order, would grow it: a rebuild then allocates once, not once per growth, and its
  // cells, windows and results are the same as when grown scan by scan.
  void ResetFor(const std::vector<ScanBounds>& scans);

  // The finest level as a three-valued grid.
  OccupancyGrid ToOccupancyGrid() const { return levels_[0].ToOccupancyGrid(); }

 private:
  // Room added on a side that grows, in cells of `grid`.
  int MarginCells(const LogOddsGrid& grid) const;

  MultiResolutionMapOptions options_;
  std::vector<LogOddsGrid> levels_;
  bool empty_ = true;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_MULTI_RESOLUTION_MAP_H_
