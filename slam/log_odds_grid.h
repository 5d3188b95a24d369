#ifndef MRSLAM_SLAM_LOG_ODDS_GRID_H_
#define MRSLAM_SLAM_LOG_ODDS_GRID_H_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/occupancy_grid.h"

namespace mrslam {
namespace slam {

// How one beam changes the cells it crosses. Log-odds are l = ln(p / (1 - p)).
struct LogOddsOptions {
  // Probability that a cell holding a beam's endpoint is occupied: Hector's 0.9 (+2.197
  // in log-odds). Weaker hits (0.7) leave too little contrast for matching against a map
  // built from few scans.
  double hit_probability = 0.9;
  // Probability that a cell a beam passes through is occupied: Hector's 0.4 (-0.405).
  double miss_probability = 0.4;
  // Clamping keeps cells responsive to change (e.g. a robot that drove through): a wall
  // at the upper clamp is cleared after (max - 0) / 0.405 misses.
  double min_log_odds = -2.0;  // p = 0.12
  double max_log_odds = 3.5;   // p = 0.97
  // What the matcher reads from a cell: its probability (Hector), or, when true, its
  // log-odds mapped linearly from [min, max] to [0, 1]. Probabilities saturate near 1 after
  // a few hits, so a wall blurred by range noise becomes a flat plateau several cells wide;
  // linear log-odds keep the most-hit cells on top.
  bool match_on_log_odds = false;
  // When true, the matcher reads the values smoothed with a 3 x 3 binomial kernel (the
  // bilinear surface of raw cells has flat tops on walls that noise made thick). Off by
  // default: on the office and MIT benchmarks it doubled the trajectory error.
  bool match_blur = false;
  // Export: a known cell is occupied when its log-odds exceed this, free otherwise.
  double occupied_log_odds = 0.0;
};

// One resolution level of the map: a log-odds grid that grows to hold whatever is inserted.
// Cells are addressed by absolute indices: cell (i, j) covers [i, i+1) x [j, j+1) times the
// resolution in the map frame, so growing never moves a cell and levels nest exactly.
//
// Log-odds are stored as integers in thousandths, so updates are exact and deterministic,
// and each cell also keeps its probability, read by the scan matcher without exp().
class LogOddsGrid {
 public:
  static constexpr int kScale = 1000;  // log-odds units per 1.0

  LogOddsGrid(double resolution, const LogOddsOptions& options);

  double resolution() const { return resolution_; }
  // The stored window, in absolute cell indices.
  int min_x() const { return min_x_; }
  int min_y() const { return min_y_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool Contains(int x, int y) const {
    return x >= min_x_ && y >= min_y_ && x < min_x_ + width_ && y < min_y_ + height_;
  }

  // A window of absolute cell indices, bounds inclusive; empty when max_x < min_x.
  struct Window {
    int min_x = 0, min_y = 0, max_x = -1, max_y = -1;
    bool empty() const { return max_x < min_x; }
    bool Contains(int x, int y) const {
      return x >= min_x && y >= min_y && x <= max_x && y <= max_y;
    }
    bool operator==(const Window& o) const {
      return min_x == o.min_x && min_y == o.min_y && max_x == o.max_x && max_y == o.max_y;
    }
  };
  Window window() const { return {min_x_, min_y_, min_x_ + width_ - 1, min_y_ + height_ - 1}; }
  // The window GrowToContain leaves when `current` must hold [x0, x1] x [y0, y1]: a pure
  // function, so that a whole rebuild can be sized before its first scan.
  static Window GrownWindow(const Window& current, int x0, int y0, int x1, int y1, int margin);

  // Makes the window hold cells [x0, x1] x [y0, y1], adding `margin` cells on each side
  // that grows (and at least half the current size, so growth is amortised). Keeps every
  // cell's state.
  void GrowToContain(int x0, int y0, int x1, int y1, int margin);
  // Forgets every cell and makes the window `window`, reusing the storage already held.
  void Reset(const Window& window);

  // Starts one scan's update: within it each cell changes at most once, and a hit wins
  // over a miss (as in Hector mapping), so overlapping beams don't count twice.
  void BeginScan() { scan_stamp_ += 2; }
  // Applies a hit to the cell unless this scan already hit it. The cell must be inside.
  void MarkHit(int x, int y);
  // Applies a miss unless this scan already changed the cell. The cell must be inside.
  void MarkMiss(int x, int y);
  // Marks every cell from (x0, y0) up to, but excluding, (x1, y1) as missed (Bresenham).
  // Both cells must be inside.
  void TraceMisses(int x0, int y0, int x1, int y1);

  // Cell state; outside the window cells are unknown (log-odds 0). For matching, unknown
  // cells read as the least probability, as free space does (as in Cartographer): Hector's
  // 0.5 makes every wall a step up into unexplored space, which pulls scans towards it
  // while the robot explores, and flattens the top of walls seen from one side.
  bool Known(int x, int y) const;
  double LogOdds(int x, int y) const;
  float Probability(int x, int y) const;
  // The window's probabilities, row by row (width() per row), for loops that check their
  // bounds once rather than per cell.
  const float* probabilities() const { return probability_.data(); }

  // Bilinear interpolation of the probabilities at continuous cell coordinates (u, v), in
  // which cell (i, j)'s value sits at (i, j), i.e. u = x / resolution - 0.5. Writes the
  // gradient (per cell) and returns true, or returns false when the four cells are not all
  // inside the window.
  bool Interpolate(double u, double v, double* value, double* du, double* dv) const {
    const double fu = std::floor(u);
    const double fv = std::floor(v);
    const int ix = static_cast<int>(fu) - min_x_;
    const int iy = static_cast<int>(fv) - min_y_;
    if (ix < 0 || iy < 0 || ix + 1 >= width_ || iy + 1 >= height_) return false;
    const double ax = u - fu;
    const double ay = v - fv;
    const float* field = blur_ ? blurred_.data() : probability_.data();
    const float* row0 = field + static_cast<size_t>(iy) * width_ + ix;
    const float* row1 = row0 + width_;
    const double m00 = row0[0], m10 = row0[1], m01 = row1[0], m11 = row1[1];
    const double bottom = m00 + ax * (m10 - m00);
    const double top = m01 + ax * (m11 - m01);
    *value = bottom + ay * (top - bottom);
    *du = (1.0 - ay) * (m10 - m00) + ay * (m11 - m01);
    *dv = top - bottom;
    return true;
  }

  // Recomputes the matcher's field over cells [x0, x1] x [y0, y1] (absolute, clipped to
  // the window) after their probabilities changed. A no-op without match_blur.
  void RefreshMatchField(int x0, int y0, int x1, int y1);

  // The three-valued grid of the stored window: -1 never updated, 100 above the
  // occupied threshold, 0 otherwise.
  OccupancyGrid ToOccupancyGrid() const;

  int hit_increment() const { return hit_; }
  int miss_increment() const { return miss_; }
  int min_value() const { return min_; }
  int max_value() const { return max_; }

 private:
  size_t Index(int x, int y) const {
    return static_cast<size_t>(y - min_y_) * width_ + (x - min_x_);
  }
  void Set(size_t index, int value) {
    log_odds_[index] = value;
    probability_[index] = table_[value - min_];
  }

  double resolution_;
  int hit_, miss_, min_, max_, occupied_threshold_;
  std::vector<float> table_;  // probability of each log-odds value in [min_, max_]
  int min_x_ = 0, min_y_ = 0, width_ = 0, height_ = 0;
  std::vector<float> probability_;
  bool blur_ = true;
  std::vector<float> blurred_;  // the smoothed field, when blur_
  std::vector<int32_t> log_odds_;
  // 0: never updated; scan_stamp_: missed in the current scan; scan_stamp_ + 1: hit.
  std::vector<uint32_t> stamp_;
  uint32_t scan_stamp_ = 0;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_LOG_ODDS_GRID_H_
