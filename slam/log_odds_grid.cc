#include "slam/log_odds_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace mrslam {
namespace slam {
namespace {

int ToUnits(double log_odds) {
  return static_cast<int>(std::lround(log_odds * LogOddsGrid::kScale));
}

double LogOddsOf(double probability) { return std::log(probability / (1.0 - probability)); }

}  // namespace

LogOddsGrid::LogOddsGrid(double resolution, const LogOddsOptions& options)
    : resolution_(resolution), blur_(options.match_blur) {
  if (!(resolution > 0.0)) throw std::invalid_argument("LogOddsGrid: resolution must be > 0");
  if (!(options.hit_probability > 0.5 && options.hit_probability < 1.0) ||
      !(options.miss_probability > 0.0 && options.miss_probability < 0.5) ||
      !(options.min_log_odds < 0.0 && options.max_log_odds > 0.0)) {
    throw std::invalid_argument(
        "LogOddsGrid: need 0.5 < hit < 1, 0 < miss < 0.5, min_log_odds < 0 < max_log_odds");
  }
  hit_ = ToUnits(LogOddsOf(options.hit_probability));
  miss_ = ToUnits(LogOddsOf(options.miss_probability));
  min_ = ToUnits(options.min_log_odds);
  max_ = ToUnits(options.max_log_odds);
  occupied_threshold_ = ToUnits(options.occupied_log_odds);
  table_.resize(max_ - min_ + 1);
  for (int value = min_; value <= max_; ++value) {
    const double l = static_cast<double>(value) / kScale;
    table_[value - min_] =
        options.match_on_log_odds
            ? static_cast<float>(static_cast<double>(value - min_) / (max_ - min_))
            : static_cast<float>(1.0 - 1.0 / (1.0 + std::exp(l)));
  }
}

LogOddsGrid::Window LogOddsGrid::GrownWindow(const Window& current, int x0, int y0, int x1, int y1,
                                             int margin) {
  if (!current.empty() && current.Contains(x0, y0) && current.Contains(x1, y1)) return current;
  if (current.empty()) return {x0 - margin, y0 - margin, x1 + margin, y1 + margin};
  const int grow_x = std::max(margin, (current.max_x - current.min_x + 1) / 2);
  const int grow_y = std::max(margin, (current.max_y - current.min_y + 1) / 2);
  Window grown = current;
  if (x0 < current.min_x) grown.min_x = x0 - grow_x;
  if (y0 < current.min_y) grown.min_y = y0 - grow_y;
  if (x1 > current.max_x) grown.max_x = x1 + grow_x;
  if (y1 > current.max_y) grown.max_y = y1 + grow_y;
  return grown;
}

void LogOddsGrid::GrowToContain(int x0, int y0, int x1, int y1, int margin) {
  const Window old_window = width_ > 0 ? window() : Window{};
  const Window grown = GrownWindow(old_window, x0, y0, x1, y1, margin);
  if (!old_window.empty() && grown == old_window) return;
  const int new_width = grown.max_x - grown.min_x + 1;
  const int new_height = grown.max_y - grown.min_y + 1;
  const size_t count = static_cast<size_t>(new_width) * new_height;
  std::vector<float> probability(count, table_[0]);
  std::vector<int32_t> log_odds(count, 0);
  std::vector<float> blurred(blur_ ? count : 0, table_[0]);
  std::vector<uint32_t> stamp(count, 0);
  for (int row = 0; row < height_; ++row) {
    const size_t from = static_cast<size_t>(row) * width_;
    const size_t to =
        static_cast<size_t>(row + min_y_ - grown.min_y) * new_width + (min_x_ - grown.min_x);
    std::copy_n(probability_.begin() + from, width_, probability.begin() + to);
    std::copy_n(log_odds_.begin() + from, width_, log_odds.begin() + to);
    if (blur_) std::copy_n(blurred_.begin() + from, width_, blurred.begin() + to);
    std::copy_n(stamp_.begin() + from, width_, stamp.begin() + to);
  }
  probability_.swap(probability);
  log_odds_.swap(log_odds);
  blurred_.swap(blurred);
  stamp_.swap(stamp);
  min_x_ = grown.min_x;
  min_y_ = grown.min_y;
  width_ = new_width;
  height_ = new_height;
}

void LogOddsGrid::Reset(const Window& window) {
  const bool empty = window.empty();
  min_x_ = empty ? 0 : window.min_x;
  min_y_ = empty ? 0 : window.min_y;
  width_ = empty ? 0 : window.max_x - window.min_x + 1;
  height_ = empty ? 0 : window.max_y - window.min_y + 1;
  const size_t count = static_cast<size_t>(width_) * height_;
  probability_.assign(count, table_[0]);
  log_odds_.assign(count, 0);
  blurred_.assign(blur_ ? count : 0, table_[0]);
  stamp_.assign(count, 0);
  scan_stamp_ = 0;
}

void LogOddsGrid::MarkHit(int x, int y) {
  const size_t index = Index(x, y);
  if (stamp_[index] == scan_stamp_ + 1) return;
  // A miss from this scan is replaced, not added to: occupied wins within one scan.
  const int before = stamp_[index] == scan_stamp_ ? log_odds_[index] - miss_ : log_odds_[index];
  Set(index, std::clamp(before + hit_, min_, max_));
  stamp_[index] = scan_stamp_ + 1;
}

void LogOddsGrid::MarkMiss(int x, int y) {
  const size_t index = Index(x, y);
  if (stamp_[index] >= scan_stamp_) return;
  Set(index, std::max(log_odds_[index] + miss_, min_));
  stamp_[index] = scan_stamp_;
}

void LogOddsGrid::TraceMisses(int x0, int y0, int x1, int y1) {
  const int dx = std::abs(x1 - x0);
  const int dy = std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1;
  const int sy = y0 < y1 ? 1 : -1;
  // Walk in flat-index steps: one bounds-free loop per beam.
  const ptrdiff_t step_x = sx;
  const ptrdiff_t step_y = sy * static_cast<ptrdiff_t>(width_);
  ptrdiff_t index = static_cast<ptrdiff_t>(Index(x0, y0));
  const bool x_major = dx >= dy;
  const int steps = x_major ? dx : dy;
  const int minor = x_major ? dy : dx;
  const ptrdiff_t major_step = x_major ? step_x : step_y;
  const ptrdiff_t minor_step = x_major ? step_y : step_x;
  int error = steps / 2;
  for (int i = 0; i < steps; ++i) {
    if (stamp_[index] < scan_stamp_) {
      Set(index, std::max(log_odds_[index] + miss_, min_));
      stamp_[index] = scan_stamp_;
    }
    index += major_step;
    error -= minor;
    if (error < 0) {
      index += minor_step;
      error += steps;
    }
  }
}

void LogOddsGrid::RefreshMatchField(int x0, int y0, int x1, int y1) {
  if (!blur_ || width_ == 0) return;
  const int lx0 = std::max(x0 - min_x_, 0), ly0 = std::max(y0 - min_y_, 0);
  const int lx1 = std::min(x1 - min_x_, width_ - 1), ly1 = std::min(y1 - min_y_, height_ - 1);
  const float outside = table_[0];
  auto at = [&](int x, int y) {
    return (x < 0 || y < 0 || x >= width_ || y >= height_)
               ? outside
               : probability_[static_cast<size_t>(y) * width_ + x];
  };
  for (int y = ly0; y <= ly1; ++y) {
    const bool interior_y = y > 0 && y + 1 < height_;
    for (int x = lx0; x <= lx1; ++x) {
      float sum;
      if (interior_y && x > 0 && x + 1 < width_) {
        const float* c = probability_.data() + static_cast<size_t>(y) * width_ + x;
        const float* u = c + width_;
        const float* d = c - width_;
        sum = (d[-1] + 2.0f * d[0] + d[1]) + 2.0f * (c[-1] + 2.0f * c[0] + c[1]) +
              (u[-1] + 2.0f * u[0] + u[1]);
      } else {
        sum = (at(x - 1, y - 1) + 2.0f * at(x, y - 1) + at(x + 1, y - 1)) +
              2.0f * (at(x - 1, y) + 2.0f * at(x, y) + at(x + 1, y)) +
              (at(x - 1, y + 1) + 2.0f * at(x, y + 1) + at(x + 1, y + 1));
      }
      blurred_[static_cast<size_t>(y) * width_ + x] = sum * (1.0f / 16.0f);
    }
  }
}

bool LogOddsGrid::Known(int x, int y) const { return Contains(x, y) && stamp_[Index(x, y)] != 0; }

double LogOddsGrid::LogOdds(int x, int y) const {
  return Contains(x, y) ? static_cast<double>(log_odds_[Index(x, y)]) / kScale : 0.0;
}

float LogOddsGrid::Probability(int x, int y) const {
  return Contains(x, y) ? probability_[Index(x, y)] : table_[0];
}

OccupancyGrid LogOddsGrid::ToOccupancyGrid() const {
  GridGeometry geometry;
  geometry.width = width_;
  geometry.height = height_;
  geometry.resolution = resolution_;
  geometry.origin = Eigen::Vector2d(min_x_ * resolution_, min_y_ * resolution_);
  OccupancyGrid grid(geometry, kCellUnknown);
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    if (stamp_[i] == 0) continue;
    grid.cells[i] = log_odds_[i] > occupied_threshold_ ? kCellOccupied : kCellFree;
  }
  return grid;
}

}  // namespace slam
}  // namespace mrslam
