#include "launcher/run_evaluator.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <opencv2/imgproc.hpp>

#include "nav/reachable_area.h"

namespace mrslam::launcher {
namespace {

bool IsFree(int8_t value) { return value >= 0 && value < 50; }

// Centres of the free cells 8-connected to a start through free cells.
std::vector<Eigen::Vector2d> ConnectedFreeCells(const OccupancyGrid& floor_plan,
                                                const std::vector<Eigen::Vector2d>& starts) {
  const GridGeometry& g = floor_plan.geometry;
  std::vector<Eigen::Vector2d> centres;
  std::vector<uint8_t> seen(g.NumCells(), 0);
  std::deque<Eigen::Vector2i> queue;
  for (const auto& start : starts) {
    const Eigen::Vector2i c = g.CellOf(start);
    if (g.Contains(c.x(), c.y()) && IsFree(floor_plan.at(c.x(), c.y())) &&
        !seen[g.Index(c.x(), c.y())]) {
      seen[g.Index(c.x(), c.y())] = 1;
      queue.push_back(c);
    }
  }
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    centres.push_back(g.CellCenter(c.x(), c.y()));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = c.x() + dx, y = c.y() + dy;
        if (!g.Contains(x, y)) continue;
        const size_t i = g.Index(x, y);
        if (seen[i] || !IsFree(floor_plan.cells[i])) continue;
        seen[i] = 1;
        queue.emplace_back(x, y);
      }
    }
  }
  return centres;
}

// Indices of nav::ReachableFreeArea's cells, on the plan as the simulator sees it.
std::vector<int> DiscReachableCells(const OccupancyGrid& floor_plan,
                                    const std::vector<Eigen::Vector2d>& starts,
                                    const RunEvaluatorOptions& options) {
  OccupancyGrid as_simulated = floor_plan;
  for (int8_t& v : as_simulated.cells) {
    if (v < 0) {
      v = options.unknown_is_wall || options.unknown_is_unseen ? kCellOccupied : kCellFree;
    }
  }
  const std::vector<uint8_t> reachable =
      nav::ReachableFreeArea(as_simulated, options.robot_radius_m, starts, options.reachable_rim_m);
  std::vector<int> indices;
  for (size_t i = 0; i < reachable.size(); ++i) {
    if (reachable[i]) indices.push_back(static_cast<int>(i));
  }
  return indices;
}

}  // namespace

RunEvaluator::RunEvaluator(const OccupancyGrid& floor_plan,
                           const std::vector<Eigen::Vector2d>& starts,
                           const RunEvaluatorOptions& options)
    : geometry_(floor_plan.geometry),
      reachable_index_(DiscReachableCells(floor_plan, starts, options)),
      connected_free_(ConnectedFreeCells(floor_plan, starts)) {
  const int w = geometry_.width, h = geometry_.height;
  reachable_.reserve(reachable_index_.size());
  for (const int i : reachable_index_) reachable_.push_back(geometry_.CellCenter(i % w, i / w));
  // Distance to the nearest wall cell (a wall is occupied, or unknown when that is a wall).
  cv::Mat not_wall(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int8_t v = floor_plan.at(x, y);
      const bool wall = v >= 50 || (options.unknown_is_wall && v < 0);
      not_wall.at<uint8_t>(y, x) = wall ? 0 : 255;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(not_wall, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  wall_distance_.resize(geometry_.NumCells());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      wall_distance_[geometry_.Index(x, y)] =
          static_cast<float>(distance.at<float>(y, x) * geometry_.resolution);
    }
  }
}

double RunEvaluator::Coverage(const std::vector<PlacedGrid>& maps) const {
  return KnownShare(reachable_, maps);
}

double RunEvaluator::ConnectedFreeCoverage(const std::vector<PlacedGrid>& maps) const {
  return KnownShare(connected_free_, maps);
}

namespace {

// Looks up the placed maps at world points. Each map's rotation is a matrix once
// (PointTransform): Rigid2's operator* takes a sine and a cosine per point, which was most of
// the launcher's CPU. The same products, so the same cells.
class PlacedMapLookup {
 public:
  explicit PlacedMapLookup(const std::vector<PlacedGrid>& maps) : maps_(maps) {
    for (const auto& m : maps) world_to_grid_.emplace_back(m.grid_to_world.inverse());
  }
  bool Known(size_t map, const Eigen::Vector2d& world) const {
    const OccupancyGrid& grid = *maps_[map].grid;
    const Eigen::Vector2i c = grid.geometry.CellOf(world_to_grid_[map](world));
    return grid.ValueOr(c.x(), c.y()) >= 0;
  }
  bool KnownByAny(const Eigen::Vector2d& world, size_t except = SIZE_MAX) const {
    for (size_t i = 0; i < maps_.size(); ++i) {
      if (i != except && Known(i, world)) return true;
    }
    return false;
  }

 private:
  const std::vector<PlacedGrid>& maps_;
  std::vector<PointTransform> world_to_grid_;
};

}  // namespace

double RunEvaluator::KnownShare(const std::vector<Eigen::Vector2d>& points,
                                const std::vector<PlacedGrid>& maps) {
  if (points.empty()) return 0.0;
  const PlacedMapLookup lookup(maps);
  size_t known = 0;
  for (const Eigen::Vector2d& point : points) known += lookup.KnownByAny(point) ? 1 : 0;
  return static_cast<double>(known) / points.size();
}

double RunEvaluator::SeenShare(const LaserCoverage& seen) const {
  if (reachable_index_.empty()) return 0.0;
  size_t count = 0;
  for (const int i : reachable_index_) count += seen.Seen(i) ? 1 : 0;
  return static_cast<double>(count) / reachable_index_.size();
}

std::vector<uint8_t> RunEvaluator::ReachableKnown(const std::vector<PlacedGrid>& maps) const {
  const PlacedMapLookup lookup(maps);
  std::vector<uint8_t> state(geometry_.NumCells(), 0);
  for (size_t k = 0; k < reachable_.size(); ++k) {
    state[reachable_index_[k]] = lookup.KnownByAny(reachable_[k]) ? 1 : 2;
  }
  return state;
}

std::vector<MissedRegion> RunEvaluator::MissedRegions(const std::vector<PlacedGrid>& maps) const {
  const std::vector<uint8_t> state = ReachableKnown(maps);
  cv::Mat missed(geometry_.height, geometry_.width, CV_8UC1);
  for (int y = 0; y < geometry_.height; ++y) {
    for (int x = 0; x < geometry_.width; ++x) {
      missed.at<uint8_t>(y, x) = state[geometry_.Index(x, y)] == 2 ? 255 : 0;
    }
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(missed, labels, stats, centroids, 8, CV_32S);
  const double r = geometry_.resolution;
  std::vector<MissedRegion> regions;
  for (int label = 1; label < count; ++label) {  // label 0 is everything else
    MissedRegion region;
    region.area_m2 = stats.at<int>(label, cv::CC_STAT_AREA) * r * r;
    region.centroid = geometry_.origin + r * Eigen::Vector2d(centroids.at<double>(label, 0) + 0.5,
                                                             centroids.at<double>(label, 1) + 0.5);
    const int left = stats.at<int>(label, cv::CC_STAT_LEFT);
    const int top = stats.at<int>(label, cv::CC_STAT_TOP);
    region.min_corner = geometry_.origin + r * Eigen::Vector2d(left, top);
    region.max_corner =
        region.min_corner + r * Eigen::Vector2d(stats.at<int>(label, cv::CC_STAT_WIDTH),
                                                stats.at<int>(label, cv::CC_STAT_HEIGHT));
    regions.push_back(region);
  }
  std::stable_sort(
      regions.begin(), regions.end(),
      [](const MissedRegion& a, const MissedRegion& b) { return a.area_m2 > b.area_m2; });
  return regions;
}

cv::Mat RunEvaluator::CoverageImage(const std::vector<PlacedGrid>& maps) const {
  const std::vector<uint8_t> state = ReachableKnown(maps);
  const int h = geometry_.height;
  cv::Mat image(h, geometry_.width, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < geometry_.width; ++x) {
      const size_t i = geometry_.Index(x, y);
      cv::Vec3b colour(255, 255, 255);                             // BGR: not reachable
      if (wall_distance_[i] == 0.0f) colour = cv::Vec3b(0, 0, 0);  // a wall: no distance to one
      if (state[i] == 1) colour = cv::Vec3b(170, 225, 170);        // reachable, known
      if (state[i] == 2) colour = cv::Vec3b(40, 40, 230);          // reachable, unknown
      image.at<cv::Vec3b>(h - 1 - y, x) = colour;                  // row 0 is the plan's north edge
    }
  }
  return image;
}

std::vector<double> RunEvaluator::OverlapWithOthers(const std::vector<PlacedGrid>& maps) const {
  const PlacedMapLookup lookup(maps);
  std::vector<size_t> shared(maps.size(), 0);
  for (const Eigen::Vector2d& point : reachable_) {
    for (size_t i = 0; i < maps.size(); ++i) {
      if (lookup.Known(i, point) && lookup.KnownByAny(point, i)) ++shared[i];
    }
  }
  std::vector<double> area_m2;
  const double cell_m2 = geometry_.resolution * geometry_.resolution;
  for (const size_t cells : shared) area_m2.push_back(static_cast<double>(cells) * cell_m2);
  return area_m2;
}

double RunEvaluator::WallDistance(const Eigen::Vector2d& world) const {
  const Eigen::Vector2i c = geometry_.CellOf(world);
  if (!geometry_.Contains(c.x(), c.y())) {
    // Outside the floor plan: the border is a wall, so the distance is to the plan's edge.
    const Eigen::Vector2d lo = geometry_.origin;
    const Eigen::Vector2d hi =
        lo + geometry_.resolution * Eigen::Vector2d(geometry_.width, geometry_.height);
    const Eigen::Vector2d clamped = world.cwiseMax(lo).cwiseMin(hi);
    return (world - clamped).norm();
  }
  return wall_distance_[geometry_.Index(c.x(), c.y())];
}

double RunEvaluator::ReconstructionError(const std::vector<PlacedGrid>& maps) const {
  double sum = 0.0;
  size_t count = 0;
  for (const auto& m : maps) {
    const OccupancyGrid& grid = *m.grid;
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        if (grid.at(x, y) < 50) continue;
        sum += WallDistance(m.grid_to_world * grid.geometry.CellCenter(x, y));
        ++count;
      }
    }
  }
  return count == 0 ? -1.0 : sum / count;
}

std::vector<PlacementError> ComputePlacementErrors(const std::vector<Rigid2>& starts,
                                                   const std::vector<Rigid2>& to_global,
                                                   const std::vector<bool>& merged) {
  std::vector<PlacementError> errors(starts.size());
  size_t reference = starts.size();
  for (size_t i = 0; i < starts.size() && i < merged.size(); ++i) {
    if (merged[i]) {
      reference = i;
      break;
    }
  }
  if (reference == starts.size() || to_global.size() < starts.size()) return errors;
  const Rigid2 global_to_world = starts[reference] * to_global[reference].inverse();
  for (size_t i = 0; i < starts.size(); ++i) {
    if (!merged[i]) continue;
    const Rigid2 error = starts[i].inverse() * (global_to_world * to_global[i]);
    errors[i].distance_m = error.translation().norm();
    errors[i].angle_deg = std::abs(NormalizeAngle(error.angle())) * 180.0 / M_PI;
  }
  return errors;
}

}  // namespace mrslam::launcher
