#include "sim/scenario/floor_plan_preparation.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace mrslam::sim {
namespace {

constexpr int kUnvisited = std::numeric_limits<int>::max();

// Path lengths in cells from `sources` over cells where `fits` holds (4-connected BFS).
std::vector<int> PathLengths(const GridGeometry& g, const std::vector<uint8_t>& fits,
                             const std::vector<int>& sources) {
  std::vector<int> length(fits.size(), kUnvisited);
  std::deque<int> queue;
  for (const int s : sources) {
    length[s] = 0;
    queue.push_back(s);
  }
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int x = i % g.width, y = i / g.width;
    const int neighbours[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
    for (const auto& n : neighbours) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= g.width || n[1] >= g.height) continue;
      const int j = n[1] * g.width + n[0];
      if (!fits[j] || length[j] != kUnvisited) continue;
      length[j] = length[i] + 1;
      queue.push_back(j);
    }
  }
  return length;
}

// Cells whose centre is at least `clearance_cells` from every wall cell.
std::vector<uint8_t> CellsWithClearance(const OccupancyGrid& plan, double clearance_cells,
                                        bool unknown_is_wall) {
  const GridGeometry& g = plan.geometry;
  cv::Mat not_wall(g.height, g.width, CV_8UC1);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = plan.at(x, y);
      const bool wall = v >= 50 || (unknown_is_wall && v < 0);
      not_wall.at<uint8_t>(y, x) = wall ? 0 : 255;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(not_wall, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<uint8_t> fits(g.NumCells(), 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      // The border counts as a wall too.
      const int border = std::min({x, y, g.width - 1 - x, g.height - 1 - y});
      fits[g.Index(x, y)] = distance.at<float>(y, x) > clearance_cells && border > clearance_cells;
    }
  }
  return fits;
}

// The largest 4-connected region of `fits`, as a mask (the first by label on a tie).
std::vector<uint8_t> LargestRegion(const GridGeometry& g, const std::vector<uint8_t>& fits) {
  cv::Mat mask(g.height, g.width, CV_8UC1);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) mask.at<uint8_t>(y, x) = fits[g.Index(x, y)] ? 255 : 0;
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 4, CV_32S);
  int best = 0;
  for (int label = 1; label < n; ++label) {
    if (best == 0 || stats.at<int>(label, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA))
      best = label;
  }
  std::vector<uint8_t> region(fits.size(), 0);
  if (best == 0) return region;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) region[g.Index(x, y)] = labels.at<int>(y, x) == best;
  }
  return region;
}

}  // namespace

void PrepareFloorPlan(const FloorPlanPreparation& preparation, OccupancyGrid* plan) {
  if (preparation.unknown_as_wall) {
    for (int8_t& v : plan->cells) {
      if (v < 0) v = kCellOccupied;
    }
  }
  if (preparation.despeckle_cells <= 0) return;
  const GridGeometry& g = plan->geometry;
  cv::Mat walls(g.height, g.width, CV_8UC1);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) walls.at<uint8_t>(y, x) = plan->at(x, y) >= 50 ? 255 : 0;
  }
  cv::Mat labels, stats, centroids;
  cv::connectedComponentsWithStats(walls, labels, stats, centroids, 8, CV_32S);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const int label = labels.at<int>(y, x);
      if (label > 0 && stats.at<int>(label, cv::CC_STAT_AREA) < preparation.despeckle_cells) {
        plan->at(x, y) = kCellFree;
      }
    }
  }
}

std::vector<Rigid2> FarApartStarts(const OccupancyGrid& plan, int count, double radius_m,
                                   double clearance_m, bool unknown_is_wall) {
  const GridGeometry& g = plan.geometry;
  const double clearance_cells = (radius_m + clearance_m) / g.resolution;
  const std::vector<uint8_t> region =
      LargestRegion(g, CellsWithClearance(plan, clearance_cells, unknown_is_wall));
  const auto first = std::find(region.begin(), region.end(), 1);
  std::vector<Rigid2> starts;
  if (first == region.end()) return starts;
  // Distance to the nearest chosen start (or to the region's first cell before any).
  std::vector<int> nearest = PathLengths(g, region, {static_cast<int>(first - region.begin())});
  std::vector<int> chosen;
  while (static_cast<int>(chosen.size()) < count) {
    int best = -1;
    for (size_t i = 0; i < region.size(); ++i) {
      if (region[i] && nearest[i] != kUnvisited && (best < 0 || nearest[i] > nearest[best])) {
        best = static_cast<int>(i);
      }
    }
    if (best < 0 || (!chosen.empty() && nearest[best] == 0)) break;
    chosen.push_back(best);
    const std::vector<int> from_best = PathLengths(g, region, {best});
    if (chosen.size() == 1) {
      nearest = from_best;
    } else {
      for (size_t i = 0; i < nearest.size(); ++i) nearest[i] = std::min(nearest[i], from_best[i]);
    }
    starts.emplace_back(g.CellCenter(best % g.width, best / g.width), 0.0);
  }
  return starts;
}

}  // namespace mrslam::sim
