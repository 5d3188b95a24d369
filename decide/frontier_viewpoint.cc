#include "decide/frontier_viewpoint.h"

#include <cmath>
#include <deque>

namespace mrslam::decide {
namespace {

constexpr int kDx8[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy8[8] = {0, 0, 1, -1, 1, -1, 1, -1};

bool IsFree(const OccupancyGrid& grid, int x, int y, int occupied_threshold) {
  if (!grid.geometry.Contains(x, y)) return false;
  const int8_t v = grid.at(x, y);
  return v >= 0 && v < occupied_threshold;
}

// Whether every cell on the segment between the two cells' centres is free (half-cell steps,
// as the coverage's rays).
bool InSight(const OccupancyGrid& grid, const Eigen::Vector2i& from, const Eigen::Vector2i& to,
             int occupied_threshold) {
  const Eigen::Vector2d a = from.cast<double>(), b = to.cast<double>();
  const int steps = static_cast<int>(std::ceil(2.0 * (b - a).norm()));
  for (int k = 1; k < steps; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    if (!IsFree(grid, x, y, occupied_threshold)) return false;
  }
  return true;
}

}  // namespace

std::optional<Eigen::Vector2i> FindViewpoint(const OccupancyGrid& grid,
                                             const std::vector<uint8_t>& reached,
                                             const Frontier& frontier,
                                             const ViewpointOptions& options) {
  const GridGeometry& g = grid.geometry;
  if (grid.empty() || reached.size() != g.NumCells() || frontier.cells.empty()) return {};
  const double range_cells = options.range_m / g.resolution;
  const double range_sq = range_cells * range_cells;
  // Breadth-first through free space from every frontier cell at once, each cell remembering
  // the frontier cell it was reached from: the first reached cell in sight of its source is
  // the nearest place to look from.
  std::vector<int> source(g.NumCells(), -1);
  std::deque<int> queue;
  for (size_t k = 0; k < frontier.cells.size(); ++k) {
    const Eigen::Vector2i& c = frontier.cells[k];
    if (!g.Contains(c.x(), c.y())) continue;
    const int i = static_cast<int>(g.Index(c.x(), c.y()));
    if (source[i] >= 0) continue;
    source[i] = static_cast<int>(k);
    queue.push_back(i);
  }
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const Eigen::Vector2i cell(i % g.width, i / g.width);
    const Eigen::Vector2i& from = frontier.cells[source[i]];
    if (reached[i] && InSight(grid, cell, from, options.occupied_threshold)) return cell;
    for (int k = 0; k < 8; ++k) {
      const int nx = cell.x() + kDx8[k], ny = cell.y() + kDy8[k];
      if (!IsFree(grid, nx, ny, options.occupied_threshold)) continue;
      const int ni = static_cast<int>(g.Index(nx, ny));
      if (source[ni] >= 0) continue;
      if ((Eigen::Vector2i(nx, ny) - from).squaredNorm() > range_sq) continue;
      source[ni] = source[i];
      queue.push_back(ni);
    }
  }
  return {};
}

}  // namespace mrslam::decide
