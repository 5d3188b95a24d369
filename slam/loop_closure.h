#ifndef MRSLAM_SLAM_LOOP_CLOSURE_H_
#define MRSLAM_SLAM_LOOP_CLOSURE_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/rigid2.h"
#include "slam/correlative_search.h"
#include "slam/multi_resolution_map.h"
#include "slam/scan_matcher.h"

namespace mrslam {
namespace slam {

struct LoopClosureOptions {
  // Off: SlamProcessor keeps no nodes and never changes its map after insertion.
  bool enabled = true;
  // Try a closure for every n-th node (the newest), so that the search stays off most scans.
  int every_n_nodes = 2;
  // Candidates are older than this many nodes (at 0.3 m / 0.15 rad per node, about 15 m of
  // path), so that a closure links the present to a part of the map made much earlier,
  // not to nodes a few metres back that the front end already matches against...
  int min_node_gap = 60;
  // ...and lie within this distance of the newest node's pose (their optimised poses),
  // grown as the window is (below) with the path between them.
  double search_radius = 2.0;  // m
  // The scans rendered into the small map matched against: the closest candidate and up to
  // this many nodes either side of it (older than min_node_gap too).
  int submap_half_width = 6;
  // Correlative search window around the current estimate, before the Gauss-Newton
  // refinement: translation +-linear_window on the cells of map level search_level,
  // rotation +-angular_window in angular_step.
  double linear_window = 0.4;    // m
  double angular_window = 0.12;  // rad (about 7 degrees)
  // The drift a chain of front-end matches can gather grows with its length, so where the
  // window above finds no closure the search can be repeated with the radius and windows
  // grown by these per metre of path between the candidate and the newest node, up to the
  // caps: a long loop is searched as far as its drift can have carried the robot. Off by
  // default: with a node every map_update_distance the drift between closures stays within
  // the tight window, and a wider search only adds look-alikes (an exploration of the
  // Intel lab's plan merged a robot 0.9 m off after one). Sparse scans turn it on
  // (LoopClosureForScanSpacing), where ACES's 150 m loop drifted 4.8 m.
  double linear_growth_per_metre = 0.0;   // m per m of path
  double angular_growth_per_metre = 0.0;  // rad per m of path
  double max_linear_window = 8.0;         // m
  double max_angular_window = 0.5;        // rad
  double angular_step = 0.01;             // rad
  int search_level = 1;
  int max_search_points = 250;  // returns used by the search, evenly subsampled
  // Acceptance, after the refinement on the finest level: the mean map probability at the
  // returns on known cells, at least min_inside_fraction of the returns there, and a
  // well-constrained pose (no corridor that slides): the standard deviations of the
  // refined pose, from the matcher's Hessian without prior, within these.
  double min_score = 0.6;
  double min_inside_fraction = 0.6;
  double max_translation_stddev = 0.02;  // m, along the weakest direction
  double max_angle_stddev = 0.006;       // rad
  // The search's best pose must beat every pose further than ambiguity_distance from it by
  // this factor (coarse score): two equally good places (repeated rooms) are rejected.
  double ambiguity_distance = 0.25;  // m
  double min_ambiguity_ratio = 1.05;
  // The information of an accepted closure is the inverse of the refined covariance,
  // scaled by this (below 1: less trusted than its Hessian claims).
  double information_scale = 0.5;
};

// The options for scans `ratio` times further apart than one node per map_update_distance
// (ScanSpacing::RatioTo): each scan is then a node, so the candidates' gap, a path length in
// nodes, shrinks by the ratio, and the windows, the drift between two nodes, grow by it.
// Fewer matches per metre gather more drift per metre, and a loop of the sparse logs can come
// back metres off, so the search also grows with the path, by 1 % per metre per unit of the
// ratio (3 % on the corrected logs) and by the front end's rotational drift on them (about
// 1 mrad per metre), unless `base` asks for a growth of its own. A ratio of 1 or less gives
// `base` unchanged.
LoopClosureOptions LoopClosureForScanSpacing(const LoopClosureOptions& base, double ratio);

struct LoopMatch {
  Rigid2 pose;  // of the scan, in the submap's frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double score = 0.0;         // mean probability at the returns, finest level
  double search_score = 0.0;  // best correlative score on the search level
  double inside_fraction = 0.0;
};

// Finds a scan's pose in a small map built from older scans: a correlative search over a
// window (CorrelativeSearch: every rotation and cell offset scored on a coarse level, by
// branch and bound), then ScanMatcher's Gauss-Newton without prior. Rejects poor, ambiguous
// or unconstrained matches: a false loop closure is far worse than none.
class LoopCloser {
 public:
  LoopCloser(const LoopClosureOptions& options, const ScanMatcherOptions& matcher_options);

  // points: returns in the robot frame; initial: the current estimate in the map's frame,
  // `path_length` metres of travel after the submap's scans (the windows grow with it).
  // Without `near` (the submap's nodes are further than search_radius) only the grown
  // window is searched: the tight one would meet the older scans from afar, where a
  // look-alike fits as well as the place itself.
  std::optional<LoopMatch> Match(const MultiResolutionMap& submap,
                                 const std::vector<Eigen::Vector2d>& points, const Rigid2& initial,
                                 double path_length = 0.0, bool near = true) const;
  // The window searched after path_length metres of travel.
  SearchWindow WindowAfter(double path_length) const;

  const LoopClosureOptions& options() const { return options_; }

 private:
  // Every n-th point, so that the search scores at most max_search_points.
  std::vector<Eigen::Vector2d> Subsampled(const std::vector<Eigen::Vector2d>& points) const;
  // One search over `window` with `sparse` (the points subsampled), refined with `points`.
  // best_score: in, a score the window's best reaches; out, that best's score.
  std::optional<LoopMatch> MatchInWindow(const MultiResolutionMap& submap,
                                         const std::vector<Eigen::Vector2d>& points,
                                         const std::vector<Eigen::Vector2d>& sparse,
                                         const Rigid2& initial, const SearchWindow& window,
                                         double* best_score) const;

  LoopClosureOptions options_;
  ScanMatcher refiner_;
  // The search's pooled grids, kept to reuse their storage: a LoopCloser serves one thread.
  mutable CorrelativeSearch search_;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_LOOP_CLOSURE_H_
