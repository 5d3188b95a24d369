#include "nav/reachable_area.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "nav/cost_map.h"

namespace mrslam::nav {

namespace {

// The reachable cells plus what the laser sees from the border cells within the rim.
std::vector<uint8_t> SeenWithinRim(const OccupancyGrid& plan, const std::vector<uint8_t>& reachable,
                                   const std::vector<int>& rim_sources, double rim_m) {
  // A ray from inside the component leaves it through a border cell, so casting from the
  // border cells sees what any of its cells sees within the rim. One-degree steps keep the
  // rays closer than a cell apart out to 2.8 m.
  std::vector<uint8_t> seen = reachable;
  const GridGeometry& g = plan.geometry;
  const int rays = 360;
  const double step = 0.5 * g.resolution;
  for (const int i : rim_sources) {
    const Eigen::Vector2d from = g.CellCenter(i % g.width, i / g.width);
    for (int k = 0; k < rays; ++k) {
      const double a = 2.0 * M_PI * k / rays;
      const Eigen::Vector2d dir(std::cos(a), std::sin(a));
      for (double r = step; r <= rim_m; r += step) {
        const Eigen::Vector2i c = g.CellOf(from + r * dir);
        if (!g.Contains(c.x(), c.y())) break;
        const size_t ci = g.Index(c.x(), c.y());
        if (plan.cells[ci] >= 50) break;
        seen[ci] = 1;
      }
    }
  }
  return seen;
}

}  // namespace

std::vector<uint8_t> ReachableFreeArea(const OccupancyGrid& plan, double robot_radius_m,
                                       const std::vector<Eigen::Vector2d>& starts, double rim_m,
                                       double start_escape_m) {
  const GridGeometry& g = plan.geometry;
  CostMapOptions truth_options;
  truth_options.robot_radius_m = robot_radius_m;
  const CostMap truth = BuildCostMap(plan, truth_options);
  std::vector<uint8_t> reachable(g.NumCells(), 0);
  std::deque<int> queue;
  for (const Eigen::Vector2d& start : starts) {
    const Eigen::Vector2i c = g.CellOf(start);
    if (!g.Contains(c.x(), c.y())) continue;
    const int i = static_cast<int>(g.Index(c.x(), c.y()));
    if (reachable[i]) continue;
    reachable[i] = 1;
    queue.push_back(i);
  }
  const double escape_sq = start_escape_m * start_escape_m;
  const auto passable = [&](int cx, int cy) {
    if (truth.IsTraversable(cx, cy)) return true;
    if (!g.Contains(cx, cy) || plan.cells[g.Index(cx, cy)] >= 50) return false;
    const Eigen::Vector2d centre = g.CellCenter(cx, cy);
    return std::any_of(starts.begin(), starts.end(), [&](const Eigen::Vector2d& s) {
      return (centre - s).squaredNorm() <= escape_sq;
    });
  };
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  std::vector<int> rim_sources;  // cells of the disc's component next to a cell outside it
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int x = i % g.width, y = i / g.width;
    bool border = false;
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!passable(nx, ny)) {
        border = true;
        continue;
      }
      const int ni = static_cast<int>(g.Index(nx, ny));
      if (reachable[ni]) continue;
      reachable[ni] = 1;
      queue.push_back(ni);
    }
    if (border) rim_sources.push_back(i);
  }
  std::vector<uint8_t> seen = SeenWithinRim(plan, reachable, rim_sources, rim_m);
  for (size_t i = 0; i < seen.size(); ++i) seen[i] = seen[i] && plan.cells[i] < 50 ? 1 : 0;
  return seen;
}

}  // namespace mrslam::nav
