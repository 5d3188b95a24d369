#ifndef MRSLAM_LAUNCHER_RUN_EVALUATOR_H_
#define MRSLAM_LAUNCHER_RUN_EVALUATOR_H_

#include <opencv2/core.hpp>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "launcher/laser_coverage.h"

namespace mrslam::launcher {

// A map with where it lies in the world (the floor plan's frame).
struct PlacedGrid {
  const OccupancyGrid* grid = nullptr;
  Rigid2 grid_to_world;
};

struct RunEvaluatorOptions {
  bool unknown_is_wall = true;  // as the simulator treats the floor plan
  // A log run's floor plan is what the logs saw (the reference map): its unknown cells are no
  // walls, and no one could go there or know them either, so the reachable area stays out.
  bool unknown_is_unseen = false;
  double robot_radius_m = 0.177;
  // As mrslam-bench-explore's reachable_rim_m: how far past where the disc can go the
  // laser's view still counts.
  double reachable_rim_m = 1.5;
};

// A connected piece of the reachable free area that no map knows at the end: where coverage
// was lost, for a user to look at.
struct MissedRegion {
  double area_m2 = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // world
  Eigen::Vector2d min_corner = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_corner = Eigen::Vector2d::Zero();
};

// Ground-truth scores of estimated maps, for reports only: never robot-side. Coverage is the
// share of the reachable free area that is known (free or occupied) in the union of the
// placed maps. That area is the explore bench's (nav::ReachableFreeArea): where the robot's
// disc can go from a start, plus what its laser sees from there within the rim, so that a
// room behind a gap narrower than the robot does not count. The older figure, every free
// cell 8-connected to a start, is kept beside it. The reconstruction error is the mean
// distance from the maps' occupied cells to the nearest true wall.
class RunEvaluator {
 public:
  RunEvaluator(const OccupancyGrid& floor_plan, const std::vector<Eigen::Vector2d>& starts,
               const RunEvaluatorOptions& options = {});

  const GridGeometry& geometry() const { return geometry_; }  // the floor plan's
  size_t reachable_cells() const { return reachable_.size(); }
  size_t connected_free_cells() const { return connected_free_.size(); }
  double Coverage(const std::vector<PlacedGrid>& maps) const;
  // The known share of the free cells connected to a start (the figure before the disc).
  double ConnectedFreeCoverage(const std::vector<PlacedGrid>& maps) const;
  // For each map, the reachable area (m^2) it knows that some other map knows too: how much
  // a robot's map could be merged on, judged with the true placements.
  std::vector<double> OverlapWithOthers(const std::vector<PlacedGrid>& maps) const;
  // The share of the reachable area that the lasers saw from the true poses.
  double SeenShare(const LaserCoverage& seen) const;
  // The reachable cells no map knows, as 8-connected regions, largest first.
  std::vector<MissedRegion> MissedRegions(const std::vector<PlacedGrid>& maps) const;
  // The floor plan's frame as an image, a pixel per cell, north up: walls black, other cells
  // white, reachable cells a map knows light green, reachable cells none knows red.
  cv::Mat CoverageImage(const std::vector<PlacedGrid>& maps) const;
  // Mean distance (m) of occupied map cells to the nearest true wall; -1 without any.
  double ReconstructionError(const std::vector<PlacedGrid>& maps) const;

 private:
  double WallDistance(const Eigen::Vector2d& world) const;
  // Per floor-plan cell: 0 not reachable, 1 reachable and known, 2 reachable and unknown.
  std::vector<uint8_t> ReachableKnown(const std::vector<PlacedGrid>& maps) const;
  static double KnownShare(const std::vector<Eigen::Vector2d>& points,
                           const std::vector<PlacedGrid>& maps);

  GridGeometry geometry_;
  std::vector<Eigen::Vector2d> reachable_;       // world centres of reachable free cells
  std::vector<int> reachable_index_;             // their floor-plan cell indices, same order
  std::vector<Eigen::Vector2d> connected_free_;  // world centres of free cells joined to a start
  std::vector<float> wall_distance_;             // per floor-plan cell, m (distance transform)
};

// How far the merger placed each robot's map from where it truly lies. `to_global[i]` takes
// robot i's map frame into the global frame, `merged[i]` says whether it is placed, and
// `starts[i]` is its map frame in the world (its true start pose). The global frame is put
// in the world through the first merged robot, so that robot's own error is zero; the
// others' errors measure the merge (plus the SLAM drift of both maps). Robots not merged get
// a negative error.
struct PlacementError {
  double distance_m = -1.0;
  double angle_deg = -1.0;
};
std::vector<PlacementError> ComputePlacementErrors(const std::vector<Rigid2>& starts,
                                                   const std::vector<Rigid2>& to_global,
                                                   const std::vector<bool>& merged);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_RUN_EVALUATOR_H_
