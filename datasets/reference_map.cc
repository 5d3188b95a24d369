#include "datasets/reference_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mrslam {
namespace datasets {
namespace {

struct Beam {
  Eigen::Vector2d from, to;
};

std::vector<Beam> ReturnBeams(const std::vector<slam::LaserScan>& scans,
                              const std::vector<Rigid2>& poses, double max_range) {
  std::vector<Beam> beams;
  for (size_t s = 0; s < scans.size() && s < poses.size(); ++s) {
    const slam::LaserScan& scan = scans[s];
    for (size_t i = 0; i < scan.ranges.size(); ++i) {
      const float r = scan.ranges[i];
      if (!slam::IsReturn(scan, r) || r > max_range) continue;
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      beams.push_back(
          {poses[s].translation(), poses[s] * Eigen::Vector2d(r * std::cos(a), r * std::sin(a))});
    }
  }
  return beams;
}

GridGeometry Bounds(const std::vector<Beam>& beams, const ReferenceMapOptions& options) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const Beam& b : beams) {
    lo = lo.cwiseMin(b.from).cwiseMin(b.to);
    hi = hi.cwiseMax(b.from).cwiseMax(b.to);
  }
  GridGeometry g;
  g.resolution = options.resolution;
  g.origin = lo - Eigen::Vector2d::Constant(options.margin);
  g.width = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * options.margin) / g.resolution));
  g.height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * options.margin) / g.resolution));
  return g;
}

// Counts every cell a beam passes (Bresenham) and the cell it ends in.
void CountBeam(const GridGeometry& g, const Beam& beam, std::vector<uint32_t>* passes,
               std::vector<uint32_t>* hits) {
  const Eigen::Vector2i a = g.CellOf(beam.from), b = g.CellOf(beam.to);
  int x = a.x(), y = a.y();
  const int dx = std::abs(b.x() - x), dy = -std::abs(b.y() - y);
  const int sx = x < b.x() ? 1 : -1, sy = y < b.y() ? 1 : -1;
  int err = dx + dy;
  while (x != b.x() || y != b.y()) {
    if (g.Contains(x, y)) ++(*passes)[g.Index(x, y)];
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x += sx;
    if (e2 <= dx) err += dx, y += sy;
  }
  if (g.Contains(x, y)) {
    ++(*passes)[g.Index(x, y)];
    ++(*hits)[g.Index(x, y)];
  }
}

}  // namespace

OccupancyGrid BuildReferenceMap(const std::vector<slam::LaserScan>& scans,
                                const std::vector<Rigid2>& poses,
                                const ReferenceMapOptions& options) {
  const std::vector<Beam> beams = ReturnBeams(scans, poses, options.max_range);
  if (beams.empty()) return OccupancyGrid();
  OccupancyGrid grid(Bounds(beams, options));
  std::vector<uint32_t> passes(grid.cells.size(), 0), hits(grid.cells.size(), 0);
  for (const Beam& beam : beams) CountBeam(grid.geometry, beam, &passes, &hits);
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    if (passes[i] == 0) continue;
    const bool wall = hits[i] >= options.occupied_share * passes[i];
    grid.cells[i] = wall ? kCellOccupied : kCellFree;
  }
  return grid;
}

}  // namespace datasets
}  // namespace mrslam
