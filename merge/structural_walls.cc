#include "merge/structural_walls.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mrslam {
namespace merge {
namespace {

// Occupied mask pooled by `pool` cells in each direction.
std::vector<uint8_t> PoolWalls(const ClassifiedGrid& grid, int pool, int* width, int* height) {
  *width = (grid.width + pool - 1) / pool;
  *height = (grid.height + pool - 1) / pool;
  std::vector<uint8_t> pooled(static_cast<size_t>(*width) * *height, 0);
  for (int y = grid.min_y; y <= grid.max_y; ++y) {
    const uint8_t* row = grid.cells.data() + static_cast<size_t>(y) * grid.width;
    uint8_t* out = pooled.data() + static_cast<size_t>(y / pool) * *width;
    for (int x = grid.min_x; x <= grid.max_x; ++x) {
      if (row[x] == kClassOccupied) out[x / pool] = 1;
    }
  }
  return pooled;
}

// Whether the occupied pooled cells around (cx, cy) form one straight line.
bool IsStraight(const std::vector<uint8_t>& pooled, int width, int height, int cx, int cy,
                const StructuralWallOptions& o) {
  int n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const int y0 = std::max(0, cy - o.radius), y1 = std::min(height - 1, cy + o.radius);
  const int x0 = std::max(0, cx - o.radius), x1 = std::min(width - 1, cx + o.radius);
  for (int y = y0; y <= y1; ++y) {
    const uint8_t* row = pooled.data() + static_cast<size_t>(y) * width;
    const int dy = y - cy;
    for (int x = x0; x <= x1; ++x) {
      if (!row[x]) continue;
      const int dx = x - cx;
      ++n;
      sx += dx;
      sy += dy;
      sxx += dx * dx;
      sxy += dx * dy;
      syy += dy * dy;
    }
  }
  if (n < o.min_cells) return false;
  const double mx = static_cast<double>(sx) / n, my = static_cast<double>(sy) / n;
  const double cxx = sxx / static_cast<double>(n) - mx * mx;
  const double cyy = syy / static_cast<double>(n) - my * my;
  const double cxy = sxy / static_cast<double>(n) - mx * my;
  const double half_trace = 0.5 * (cxx + cyy);
  const double root = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  const double largest = half_trace + root, smallest = half_trace - root;
  if (largest <= 0.0 || smallest > o.max_eigen_ratio * largest) return false;
  // The cell itself must lie on that line, not beside it (a box next to a wall).
  const double phi = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  const double off_line = std::fabs(mx * std::sin(phi) - my * std::cos(phi));
  return off_line <= o.max_off_line;
}

}  // namespace

void StructuralWalls::Filter(const ClassifiedGrid& grid, std::vector<float>* wx,
                             std::vector<float>* wy) const {
  const int pool = std::max(1, options_.pool);
  int width = 0, height = 0;
  const std::vector<uint8_t> pooled = PoolWalls(grid, pool, &width, &height);
  // One decision per pooled cell, shared by the wall cells inside it.
  std::vector<int8_t> straight(pooled.size(), -1);
  size_t kept = 0;
  for (size_t i = 0; i < wx->size(); ++i) {
    const int px = static_cast<int>((*wx)[i]) / pool, py = static_cast<int>((*wy)[i]) / pool;
    int8_t& s = straight[static_cast<size_t>(py) * width + px];
    if (s < 0) s = IsStraight(pooled, width, height, px, py, options_) ? 1 : 0;
    if (!s) continue;
    (*wx)[kept] = (*wx)[i];
    (*wy)[kept] = (*wy)[i];
    ++kept;
  }
  wx->resize(kept);
  wy->resize(kept);
}

}  // namespace merge
}  // namespace mrslam
