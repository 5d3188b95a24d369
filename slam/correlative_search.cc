#include "slam/correlative_search.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace mrslam {
namespace slam {
namespace {

constexpr int kMaxDepth = 7;

// The deepest level whose squares still fit in the window's width (at least 0), so that the
// top squares bound the window tightly; Cartographer uses 7 for windows of metres.
int DepthFor(int steps) {
  int depth = 0;
  while (depth < kMaxDepth && (2 << depth) <= 2 * steps + 1) ++depth;
  return depth;
}

// The larger bound first; among equal bounds the pose an exhaustive scan meets first.
bool SearchedBefore(int rotation_a, int dx_a, int dy_a, int rotation_b, int dx_b, int dy_b) {
  if (rotation_a != rotation_b) return rotation_a < rotation_b;
  if (dy_a != dy_b) return dy_a < dy_b;
  return dx_a < dx_b;
}

}  // namespace

void CorrelativeSearch::Prepare(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                                const Rigid2& initial, const SearchWindow& window) {
  resolution_ = grid.resolution();
  const double inv = 1.0 / resolution_;
  steps_ = static_cast<int>(std::ceil(window.linear * inv));
  depth_ = DepthFor(steps_);
  const int angular_steps = static_cast<int>(std::ceil(window.angular / window.angular_step));
  num_points_ = points.size();
  angles_.clear();
  std::vector<std::vector<Eigen::Vector2i>> cells(2 * angular_steps + 1);
  Eigen::Vector2i low(grid.min_x(), grid.min_y());
  Eigen::Vector2i high(grid.min_x() + grid.width() - 1, grid.min_y() + grid.height() - 1);
  // Squares reach up to 2^depth - 1 cells past their corner: hold that much below the grid.
  low -= Eigen::Vector2i::Constant((1 << depth_) - 1);
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double angle = initial.angle() + a * window.angular_step;
    angles_.push_back(angle);
    const Rigid2 rotated(initial.translation(), angle);
    for (const Eigen::Vector2d& point : points) {
      const Eigen::Vector2d p = rotated * point;
      const Eigen::Vector2i cell(static_cast<int>(std::floor(p.x() * inv)),
                                 static_cast<int>(std::floor(p.y() * inv)));
      cells[a + angular_steps].push_back(cell);
      low = low.cwiseMin(cell - Eigen::Vector2i::Constant(steps_));
      high = high.cwiseMax(cell + Eigen::Vector2i::Constant(steps_));
    }
  }
  // The region holds the grid and every cell a lookup of the window can reach, so that
  // the sums need no bounds checks.
  origin_x_ = low.x();
  origin_y_ = low.y();
  width_ = high.x() - low.x() + 1;
  height_ = high.y() - low.y() + 1;
  flat_.assign(cells.size(), {});
  for (size_t r = 0; r < cells.size(); ++r) {
    for (const Eigen::Vector2i& cell : cells[r]) {
      flat_[r].push_back(static_cast<ptrdiff_t>(cell.y() - origin_y_) * width_ +
                         (cell.x() - origin_x_));
    }
  }
  PoolLevels(grid);
}

void CorrelativeSearch::PoolLevels(const LogOddsGrid& grid) {
  outside_ = grid.Probability(grid.min_x() - 1, grid.min_y() - 1);
  levels_.resize(depth_ + 1);
  const size_t size = static_cast<size_t>(width_) * height_;
  std::vector<float>& base = levels_[0];
  base.assign(size, outside_);
  const int pad_x = grid.min_x() - origin_x_, pad_y = grid.min_y() - origin_y_;
  for (int y = 0; y < grid.height(); ++y) {
    std::copy_n(grid.probabilities() + static_cast<size_t>(y) * grid.width(), grid.width(),
                base.begin() + static_cast<size_t>(y + pad_y) * width_ + pad_x);
  }
  // Level d from level d - 1: the max of four squares of half the width, one pass along x
  // and one along y. Past the region every cell reads the least probability, which a max
  // ignores.
  for (int d = 1; d <= depth_; ++d) {
    const int half = 1 << (d - 1);
    const std::vector<float>& below = levels_[d - 1];
    row_max_.resize(size);
    for (int y = 0; y < height_; ++y) {
      const float* in = below.data() + static_cast<size_t>(y) * width_;
      float* out = row_max_.data() + static_cast<size_t>(y) * width_;
      for (int x = 0; x + half < width_; ++x) out[x] = std::max(in[x], in[x + half]);
      for (int x = std::max(0, width_ - half); x < width_; ++x) out[x] = in[x];
    }
    std::vector<float>& level = levels_[d];
    level.resize(size);
    for (int y = 0; y < height_; ++y) {
      const float* in = row_max_.data() + static_cast<size_t>(y) * width_;
      float* out = level.data() + static_cast<size_t>(y) * width_;
      if (y + half < height_) {
        const float* up = in + static_cast<size_t>(half) * width_;
        for (int x = 0; x < width_; ++x) out[x] = std::max(in[x], up[x]);
      } else {
        std::copy_n(in, width_, out);
      }
    }
  }
}

double CorrelativeSearch::SumAt(int depth, int rotation, int dx, int dy) const {
  const float* shifted = levels_[depth].data() + static_cast<ptrdiff_t>(dy) * width_ + dx;
  double sum = 0.0;
  for (const ptrdiff_t index : flat_[rotation]) sum += shifted[index];
  return sum;
}

std::vector<CorrelativeSearch::Square> CorrelativeSearch::TopSquares() const {
  std::vector<Square> squares;
  const int width = 1 << depth_;
  for (int r = 0; r < static_cast<int>(flat_.size()); ++r) {
    for (int dy = -steps_; dy <= steps_; dy += width) {
      for (int dx = -steps_; dx <= steps_; dx += width) {
        squares.push_back({r, dx, dy, depth_, SumAt(depth_, r, dx, dy)});
      }
    }
  }
  return squares;
}

std::vector<CorrelativeSearch::Square> CorrelativeSearch::Children(const Square& square) const {
  std::vector<Square> children;
  const int depth = square.depth - 1;
  const int half = 1 << depth;
  for (const int oy : {0, half}) {
    for (const int ox : {0, half}) {
      const int dx = square.dx + ox, dy = square.dy + oy;
      if (dx > steps_ || dy > steps_) continue;
      children.push_back({square.rotation, dx, dy, depth, SumAt(depth, square.rotation, dx, dy)});
    }
  }
  return children;
}

SearchCandidate CorrelativeSearch::ToCandidate(int rotation, int dx, int dy, double sum) const {
  SearchCandidate candidate;
  candidate.score = sum / static_cast<double>(num_points_);
  candidate.offset = Eigen::Vector2d(dx, dy) * resolution_;
  candidate.angle = angles_[rotation];
  return candidate;
}

namespace {

// Depth first, the most promising square first: its leaves raise the best score early, and
// every square whose bound falls below it is then skipped with all it holds.
template <typename Squares, typename Visit>
void Descend(Squares* squares, const Visit& visit) {
  std::sort(squares->begin(), squares->end(), [](const auto& a, const auto& b) {
    if (a.bound != b.bound) return a.bound > b.bound;
    return SearchedBefore(a.rotation, a.dx, a.dy, b.rotation, b.dx, b.dy);
  });
  for (auto& square : *squares) {
    if (!visit(square)) return;
  }
}

}  // namespace

SearchCandidate CorrelativeSearch::Best(double floor) const {
  if (num_points_ == 0 || flat_.empty()) return SearchCandidate();
  int best_rotation = -1, best_dx = 0, best_dy = 0;
  // A hair below the floor's sum, so that the pose that scored exactly the floor (its sum
  // divided and multiplied back may round up) is still found.
  double best_sum = floor * static_cast<double>(num_points_) * (1.0 - 1e-9);
  // Returns false once nothing further can win (a sorted list's later squares bound less).
  std::function<bool(const Square&)> visit = [&](const Square& square) -> bool {
    if (square.bound < best_sum) return false;
    if (square.depth == 0) {
      if (best_rotation < 0 || square.bound > best_sum ||
          SearchedBefore(square.rotation, square.dx, square.dy, best_rotation, best_dx, best_dy)) {
        best_sum = square.bound;
        best_rotation = square.rotation;
        best_dx = square.dx;
        best_dy = square.dy;
      }
      return true;
    }
    std::vector<Square> children = Children(square);
    Descend(&children, visit);
    return true;
  };
  std::vector<Square> top = TopSquares();
  Descend(&top, visit);
  if (best_rotation < 0) return SearchCandidate();
  return ToCandidate(best_rotation, best_dx, best_dy, best_sum);
}

bool CorrelativeSearch::HasRival(const SearchCandidate& best, double distance, double ratio) const {
  if (!best.found()) return false;
  const double n = static_cast<double>(num_points_);
  const Eigen::Vector2d centre = best.offset / resolution_;
  // The square's farthest corner from the best offset, in metres.
  const auto farthest = [&](const Square& s) {
    const double span = (1 << s.depth) - 1;
    const double fx = std::max(std::abs(s.dx - centre.x()), std::abs(s.dx + span - centre.x()));
    const double fy = std::max(std::abs(s.dy - centre.y()), std::abs(s.dy + span - centre.y()));
    return std::hypot(fx, fy) * resolution_;
  };
  bool found = false;
  std::function<bool(const Square&)> visit = [&](const Square& square) -> bool {
    if (found) return false;
    if (!(best.score < ratio * (square.bound / n))) return false;
    if (square.depth == 0) {
      found =
          (ToCandidate(square.rotation, square.dx, square.dy, 0.0).offset - best.offset).norm() >
          distance;
      return !found;
    }
    if (farthest(square) <= distance) return true;
    std::vector<Square> children = Children(square);
    Descend(&children, visit);
    return !found;
  };
  std::vector<Square> top = TopSquares();
  Descend(&top, visit);
  return found;
}

}  // namespace slam
}  // namespace mrslam
