#include "decide/frontier_finder.h"

#include <cmath>
#include <deque>
#include <limits>

namespace mrslam::decide {
namespace {

constexpr int kDx4[4] = {1, -1, 0, 0};
constexpr int kDy4[4] = {0, 0, 1, -1};
constexpr int kDx8[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy8[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// The cell tests of one search: free, unknown, near a seed, passable for the robot.
class FrontierSearch {
 public:
  FrontierSearch(const OccupancyGrid& grid, const FrontierOptions& options,
                 const nav::CostMap* cost_map)
      : grid_(grid),
        g_(grid.geometry),
        options_(options),
        cost_map_(cost_map),
        use_cost_map_(cost_map != nullptr && cost_map->geometry.width == g_.width &&
                      cost_map->geometry.height == g_.height) {
    const double escape_cells = options.seed_escape_radius_m / g_.resolution;
    escape_sq_ = escape_cells * escape_cells;
    const double footprint_cells = options.seed_footprint_radius_m / g_.resolution;
    footprint_sq_ = footprint_cells * footprint_cells;
  }

  const GridGeometry& geometry() const { return g_; }
  const std::vector<Eigen::Vector2i>& seed_cells() const { return seed_cells_; }
  void AddSeedCell(const Eigen::Vector2i& c) { seed_cells_.push_back(c); }

  bool IsFree(int x, int y) const {
    const int8_t v = grid_.at(x, y);
    return v >= 0 && v < options_.occupied_threshold;
  }
  bool IsUnknownOrOutside(int x, int y) const { return !g_.Contains(x, y) || grid_.at(x, y) < 0; }
  bool Passable(int x, int y) const {
    if (!g_.Contains(x, y)) return false;
    if (!IsFree(x, y)) return grid_.at(x, y) >= 0 && NearSeed(x, y, footprint_sq_);
    if (!use_cost_map_ || !cost_map_->IsLethal(x, y)) return true;
    return NearSeed(x, y, escape_sq_);
  }
  bool IsFrontierCell(int x, int y) const {
    if (!IsFree(x, y)) return false;
    for (int k = 0; k < 4; ++k) {
      if (IsUnknownOrOutside(x + kDx4[k], y + kDy4[k])) return true;
    }
    return false;
  }

 private:
  bool NearSeed(int x, int y, double radius_sq) const {
    for (const Eigen::Vector2i& s : seed_cells_) {
      const double dx = x - s.x(), dy = y - s.y();
      if (dx * dx + dy * dy <= radius_sq) return true;
    }
    return false;
  }

  const OccupancyGrid& grid_;
  const GridGeometry& g_;
  const FrontierOptions& options_;
  const nav::CostMap* cost_map_;
  bool use_cost_map_;
  double escape_sq_;
  double footprint_sq_;
  std::vector<Eigen::Vector2i> seed_cells_;
};

// Wavefront over free space from the seeds, marking frontier cells on the way: the reached
// frontier cells in the order they were reached. `visited` gets every reached cell.
std::vector<int> ReachedFrontierCells(FrontierSearch* search,
                                      const std::vector<Eigen::Vector2d>& seeds,
                                      std::vector<uint8_t>* is_frontier,
                                      std::vector<uint8_t>* visited_cells) {
  const GridGeometry& g = search->geometry();
  std::vector<uint8_t>& visited = *visited_cells;
  visited.assign(g.NumCells(), 0);
  std::deque<int> queue;
  for (const Eigen::Vector2d& seed : seeds) {
    const Eigen::Vector2i c = g.CellOf(seed);
    if (!g.Contains(c.x(), c.y())) continue;
    search->AddSeedCell(c);
    const size_t i = g.Index(c.x(), c.y());
    if (!visited[i]) {
      visited[i] = 1;
      queue.push_back(static_cast<int>(i));
    }
  }
  std::vector<int> frontier_cells;
  while (!queue.empty()) {
    const int index = queue.front();
    queue.pop_front();
    const int x = index % g.width;
    const int y = index / g.width;
    if (search->IsFree(x, y)) {
      for (int k = 0; k < 4; ++k) {
        if (search->IsUnknownOrOutside(x + kDx4[k], y + kDy4[k])) {
          (*is_frontier)[index] = 1;
          frontier_cells.push_back(index);
          break;
        }
      }
    }
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx8[k];
      const int ny = y + kDy8[k];
      if (!search->Passable(nx, ny)) continue;
      // No corner cutting, as the planner's wavefront (nav::ComputeDistanceField): a cell
      // reached only diagonally between two impassable ones (a speckled frontier edge in a
      // SLAM map) would become a target that no path cost reaches, and a frontier whose
      // target is unreachable does not hold up the end.
      if (k >= 4 && !(search->Passable(nx, y) && search->Passable(x, ny))) continue;
      const size_t ni = g.Index(nx, ny);
      if (visited[ni]) continue;
      visited[ni] = 1;
      queue.push_back(static_cast<int>(ni));
    }
  }
  return frontier_cells;
}

// The 8-connected cluster of frontier cells around `start`, with its reached cells, size and
// centroid (the target is left to PlaceTarget).
Frontier GrowCluster(const FrontierSearch& search, int start,
                     const std::vector<uint8_t>& is_frontier, std::vector<uint8_t>* clustered,
                     std::vector<Eigen::Vector2i>* reached_cells) {
  const GridGeometry& g = search.geometry();
  Frontier frontier;
  std::deque<int> cluster_queue{start};
  (*clustered)[start] = 1;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  while (!cluster_queue.empty()) {
    const int index = cluster_queue.front();
    cluster_queue.pop_front();
    const int x = index % g.width;
    const int y = index / g.width;
    frontier.cells.emplace_back(x, y);
    if (is_frontier[index]) reached_cells->emplace_back(x, y);
    sum += g.CellCenter(x, y);
    if (x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1) frontier.at_map_edge = true;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx8[k];
      const int ny = y + kDy8[k];
      if (!g.Contains(nx, ny)) continue;
      const size_t ni = g.Index(nx, ny);
      if ((*clustered)[ni] || !(is_frontier[ni] || search.IsFrontierCell(nx, ny))) continue;
      (*clustered)[ni] = 1;
      cluster_queue.push_back(static_cast<int>(ni));
    }
  }
  frontier.size_m = frontier.cells.size() * g.resolution;
  frontier.centroid = sum / static_cast<double>(frontier.cells.size());
  return frontier;
}

// The target: the reached cell nearest the centroid, a place the robot can get to.
void PlaceTarget(const GridGeometry& g, const std::vector<Eigen::Vector2i>& reached_cells,
                 Frontier* frontier) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2i& c : reached_cells) {
    const double d = (g.CellCenter(c.x(), c.y()) - frontier->centroid).squaredNorm();
    if (d < best) {
      best = d;
      frontier->target_cell = c;
    }
  }
  frontier->target = g.CellCenter(frontier->target_cell.x(), frontier->target_cell.y());
}

}  // namespace

std::vector<Frontier> FindFrontiers(const OccupancyGrid& grid,
                                    const std::vector<Eigen::Vector2d>& seeds,
                                    const FrontierOptions& options, const nav::CostMap* cost_map,
                                    std::vector<uint8_t>* reached_cells) {
  std::vector<Frontier> frontiers;
  if (reached_cells) reached_cells->clear();
  if (grid.empty()) return frontiers;
  FrontierSearch search(grid, options, cost_map);
  const GridGeometry& g = grid.geometry;
  std::vector<uint8_t> is_frontier(g.NumCells(), 0);
  std::vector<uint8_t> reached;
  const std::vector<int> frontier_cells =
      ReachedFrontierCells(&search, seeds, &is_frontier, &reached);
  if (reached_cells) *reached_cells = std::move(reached);

  // 8-connected clusters, seeded by the reached frontier cells. A cluster grows through every
  // frontier cell next to it, reached or not (a door's cells next to its jambs are too close
  // to the wall for the robot, yet part of the door), so that its size is the opening's.
  std::vector<uint8_t> clustered(g.NumCells(), 0);
  for (const int start : frontier_cells) {
    if (clustered[start]) continue;
    std::vector<Eigen::Vector2i> reached_cells;
    Frontier frontier = GrowCluster(search, start, is_frontier, &clustered, &reached_cells);
    if (frontier.size_m + 1e-9 < options.min_size_m) continue;
    PlaceTarget(g, reached_cells, &frontier);
    frontiers.push_back(std::move(frontier));
  }
  return frontiers;
}

}  // namespace mrslam::decide
