#ifndef MRSLAM_SLAM_CORRELATIVE_SEARCH_H_
#define MRSLAM_SLAM_CORRELATIVE_SEARCH_H_

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "common/rigid2.h"
#include "slam/log_odds_grid.h"

namespace mrslam {
namespace slam {

// The poses searched around an initial pose: translations by whole cells of the grid within
// +-linear metres on each axis, rotations by +-angular in steps of angular_step.
struct SearchWindow {
  double linear = 0.4;         // m
  double angular = 0.12;       // rad
  double angular_step = 0.01;  // rad
};

// One pose of the window and the mean probability of the grid at the points placed there.
struct SearchCandidate {
  double score = -1.0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // m, added to the initial translation
  double angle = 0.0;                                // absolute heading, rad
  bool found() const { return score >= 0.0; }
};

// The exact result of scoring every pose of a window (each point's cell probability, summed),
// found by branch and bound (Olson 2009; Cartographer's fast correlative scan matcher):
// max-pooled copies of the grid bound the score of a whole square of offsets, so that most
// squares are never opened and a window of metres costs about what one of decimetres did.
// Ties go to the pose an exhaustive scan meets first (rotation, then y, then x, ascending).
// Keeps its pooled grids between calls to reuse their storage: not for use by two threads.
class CorrelativeSearch {
 public:
  // Prepares the pooled grids of `grid` for `points` (robot frame) placed near `initial`.
  void Prepare(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
               const Rigid2& initial, const SearchWindow& window);
  // The best pose of the window; not found() when there are no points or none scores at
  // least `floor` (a score known to be reached, e.g. in a smaller window, prunes early).
  SearchCandidate Best(double floor = 0.0) const;
  // Whether a pose further than `distance` (m, by offset) from `best` scores more than
  // best.score / ratio, i.e. whether best.score < ratio * that score: a place nearly as good.
  bool HasRival(const SearchCandidate& best, double distance, double ratio) const;

 private:
  struct Square {  // offsets [dx, dx + 2^depth) x [dy, dy + 2^depth) at one rotation
    int rotation, dx, dy, depth;
    double bound;
  };
  double SumAt(int depth, int rotation, int dx, int dy) const;
  std::vector<Square> TopSquares() const;
  std::vector<Square> Children(const Square& square) const;
  SearchCandidate ToCandidate(int rotation, int dx, int dy, double sum) const;
  void PoolLevels(const LogOddsGrid& grid);

  double resolution_ = 0.05;
  int steps_ = 0;  // offsets within +-steps_ cells
  int depth_ = 0;  // squares at the top are 2^depth_ cells wide
  std::vector<double> angles_;
  size_t num_points_ = 0;
  // Every rotation's points as flat indices into the region, at offset (0, 0).
  std::vector<std::vector<ptrdiff_t>> flat_;
  // The region held: absolute cells [origin_x_, origin_x_ + width_) x [origin_y_, ...).
  int origin_x_ = 0, origin_y_ = 0, width_ = 0, height_ = 0;
  // levels_[d]: at each cell the largest probability over the 2^d x 2^d cells from it up.
  std::vector<std::vector<float>> levels_;
  std::vector<float> row_max_;  // scratch of PoolLevels
  float outside_ = 0.0f;        // the least probability: every cell outside the grid
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_CORRELATIVE_SEARCH_H_
