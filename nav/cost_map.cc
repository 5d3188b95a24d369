#include "nav/cost_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace mrslam::nav {
namespace {

constexpr double kNoSource = 1e12;

// One-dimensional squared distance transform of f (0 at sources, kNoSource elsewhere) into d:
// the lower envelope of the parabolas rooted at each cell. v and z are scratch buffers of size
// n and n + 1.
void Transform1d(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      const int p = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
          (2.0 * (q - p));
      if (s > z[k]) break;
      --k;  // z[0] is -inf, so k never drops below 0
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = static_cast<double>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

// SquaredDistanceTransform into *out_ptr, reusing its storage.
void SquaredDistanceTransformInto(const std::vector<uint8_t>& is_source, int width, int height,
                                  std::vector<float>* out_ptr) {
  std::vector<float>& out = *out_ptr;
  const size_t n = static_cast<size_t>(width) * height;
  out.assign(n, static_cast<float>(kNoSource));
  if (n == 0) return;
  const int longest = std::max(width, height);
  std::vector<double> f(longest), d(longest), z(longest + 1);
  std::vector<int> v(longest);
  bool any_source = false;
  // Columns first, then rows.
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) {
      const bool source = is_source[static_cast<size_t>(y) * width + x] != 0;
      any_source = any_source || source;
      f[y] = source ? 0.0f : kNoSource;
    }
    Transform1d(f.data(), height, d.data(), v.data(), z.data());
    for (int y = 0; y < height; ++y) {
      out[static_cast<size_t>(y) * width + x] = static_cast<float>(d[y]);
    }
  }
  if (!any_source) return;
  for (int y = 0; y < height; ++y) {
    float* row = &out[static_cast<size_t>(y) * width];
    for (int x = 0; x < width; ++x) f[x] = row[x];
    Transform1d(f.data(), width, d.data(), v.data(), z.data());
    for (int x = 0; x < width; ++x) row[x] = static_cast<float>(std::min(d[x], kNoSource));
  }
}

// BuildCostMap's per-cell temporaries, kept per thread: a large map's arrays allocated afresh
// for every plan and round cost more in page faults than the transform itself.
struct CostMapScratch {
  std::vector<uint8_t> obstacle;
  std::vector<float> squared;
};

CostMapScratch& ThreadScratch() {
  thread_local CostMapScratch scratch;
  return scratch;
}

// How GrowToContain grows a grid: the new geometry, and where the old cells land in it.
struct Growth {
  GridGeometry geometry;
  int shift_x, shift_y;
};

// The growth `grid` needs to hold `point` with `margin_m` to spare; none when it holds it
// already, is empty, or would pass 10^8 cells.
std::optional<Growth> GrowthToContain(const OccupancyGrid& grid, const Eigen::Vector2d& point,
                                      double margin_m) {
  if (grid.empty()) return std::nullopt;
  const GridGeometry& g = grid.geometry;
  // In cells, as doubles: a point absurdly far (a corrupt target) must not overflow an int.
  const double margin = std::ceil(std::max(0.0, margin_m) / g.resolution);
  const Eigen::Vector2d local = (point - g.origin) / g.resolution;
  const double min_x = std::min(0.0, std::floor(local.x()) - margin);
  const double min_y = std::min(0.0, std::floor(local.y()) - margin);
  const double max_x = std::max(g.width - 1.0, std::floor(local.x()) + margin);
  const double max_y = std::max(g.height - 1.0, std::floor(local.y()) + margin);
  if (min_x == 0.0 && min_y == 0.0 && max_x == g.width - 1.0 && max_y == g.height - 1.0) {
    return std::nullopt;
  }
  // Beyond this the target is not planned to (no path), rather than the memory exhausted.
  constexpr double kMaxCells = 1e8;
  if ((max_x - min_x + 1.0) * (max_y - min_y + 1.0) > kMaxCells) return std::nullopt;
  Growth growth{g, static_cast<int>(-min_x), static_cast<int>(-min_y)};
  growth.geometry.width = static_cast<int>(max_x - min_x) + 1;
  growth.geometry.height = static_cast<int>(max_y - min_y) + 1;
  growth.geometry.origin = g.origin + g.resolution * Eigen::Vector2d(min_x, min_y);
  return growth;
}

// Writes `grid` grown by `growth`, unknown round its cells, into *out (not `grid`), reusing
// out's storage.
void PlaceGrown(const OccupancyGrid& grid, const Growth& growth, OccupancyGrid* out) {
  const GridGeometry& g = grid.geometry;
  const GridGeometry& grown = growth.geometry;
  out->geometry = grown;
  out->cells.assign(grown.NumCells(), kCellUnknown);
  for (int y = 0; y < g.height; ++y) {
    const int8_t* row = grid.cells.data() + g.Index(0, y);
    std::copy(row, row + g.width,
              out->cells.data() + grown.Index(growth.shift_x, y + growth.shift_y));
  }
}

}  // namespace

std::vector<float> SquaredDistanceTransform(const std::vector<uint8_t>& is_source, int width,
                                            int height) {
  std::vector<float> out;
  SquaredDistanceTransformInto(is_source, width, height, &out);
  return out;
}

CostMapOptions WithRelaxedClearance(const CostMapOptions& options, double relaxation_m) {
  CostMapOptions relaxed = options;
  relaxed.robot_radius_m = std::max(0.0, options.robot_radius_m - relaxation_m);
  return relaxed;
}

CostMap BuildCostMap(const OccupancyGrid& grid, const CostMapOptions& options,
                     const std::vector<Eigen::Vector2d>& extra_obstacles) {
  CostMap map;
  BuildCostMap(grid, options, extra_obstacles, &map);
  return map;
}

void BuildCostMap(const OccupancyGrid& grid, const CostMapOptions& options,
                  const std::vector<Eigen::Vector2d>& extra_obstacles, CostMap* out) {
  CostMap& map = *out;
  map.geometry = grid.geometry;
  const int width = grid.width();
  const int height = grid.height();
  const size_t n = grid.geometry.NumCells();
  CostMapScratch& scratch = ThreadScratch();
  std::vector<uint8_t>& obstacle = scratch.obstacle;
  obstacle.assign(n, 0);
  map.unknown.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const int8_t value = grid.cells[i];
    if (value < 0) {
      map.unknown[i] = 1;
    } else if (value >= options.occupied_threshold) {
      obstacle[i] = 1;
    }
  }
  for (const Eigen::Vector2d& point : extra_obstacles) {
    const Eigen::Vector2i cell = grid.geometry.CellOf(point);
    if (grid.geometry.Contains(cell.x(), cell.y())) {
      obstacle[grid.geometry.Index(cell.x(), cell.y())] = 1;
    }
  }
  std::vector<float>& squared = scratch.squared;
  SquaredDistanceTransformInto(obstacle, width, height, &squared);
  const double resolution = grid.resolution();
  map.obstacle_distance_m.resize(n);
  map.lethal.assign(n, 0);
  map.cost.assign(n, 1.0f);
  const double inflated_limit = options.robot_radius_m + options.safety_margin_m;
  for (size_t i = 0; i < n; ++i) {
    const double distance = std::sqrt(static_cast<double>(squared[i])) * resolution;
    map.obstacle_distance_m[i] = static_cast<float>(std::min(distance, 1e6));
    // A disc of radius r centred in this cell touches an obstacle cell when the centre
    // distance is below r plus half a cell (the obstacle cell's half width).
    if (obstacle[i] || distance < options.robot_radius_m + 0.5 * resolution) {
      map.lethal[i] = 1;
      continue;
    }
    if (map.unknown[i] && options.unknown_is_lethal) {
      map.lethal[i] = 1;
      continue;
    }
    double cost = 1.0;
    if (distance < inflated_limit + 0.5 * resolution) {
      cost += options.inflated_cost;
    } else if (options.cost_decay_m > 0.0 && distance < inflated_limit + options.cost_decay_m) {
      cost += options.wall_penalty * (1.0 - (distance - inflated_limit) / options.cost_decay_m);
    }
    if (map.unknown[i]) cost += options.unknown_cost;
    map.cost[i] = static_cast<float>(cost);
  }
}

void FreeOccupiedNear(const Eigen::Vector2d& centre, double radius, const MayFreeCell& may_free,
                      OccupancyGrid* grid) {
  if (radius <= 0.0 || grid->empty()) return;
  const GridGeometry& g = grid->geometry;
  const int reach = static_cast<int>(std::ceil(radius / g.resolution));
  const Eigen::Vector2i c = g.CellOf(centre);
  for (int y = c.y() - reach; y <= c.y() + reach; ++y) {
    for (int x = c.x() - reach; x <= c.x() + reach; ++x) {
      if (!g.Contains(x, y)) continue;
      int8_t& cell = grid->at(x, y);
      if (cell <= kCellFree || (g.CellCenter(x, y) - centre).norm() > radius) continue;
      if (!may_free || may_free(x, y)) cell = kCellFree;
    }
  }
}

OccupancyGrid FreeOccupiedNear(const OccupancyGrid& grid,
                               const std::vector<Eigen::Vector2d>& points, double radius) {
  OccupancyGrid out = grid;
  for (const Eigen::Vector2d& p : points) FreeOccupiedNear(p, radius, nullptr, &out);
  return out;
}

bool GrowToContain(const Eigen::Vector2d& point, double margin_m, OccupancyGrid* grid) {
  const std::optional<Growth> growth = GrowthToContain(*grid, point, margin_m);
  if (!growth) return false;
  OccupancyGrid out;
  PlaceGrown(*grid, *growth, &out);
  *grid = std::move(out);
  return true;
}

bool GrowToContain(const OccupancyGrid& grid, const Eigen::Vector2d& point, double margin_m,
                   OccupancyGrid* out) {
  if (out == &grid) return GrowToContain(point, margin_m, out);
  const std::optional<Growth> growth = GrowthToContain(grid, point, margin_m);
  if (!growth) {
    *out = grid;
    return false;
  }
  PlaceGrown(grid, *growth, out);
  return true;
}

}  // namespace mrslam::nav
