#ifndef MRSLAM_MERGE_MAP_MATCHER_H_
#define MRSLAM_MERGE_MAP_MATCHER_H_

#include <memory>
#include <string>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"

namespace mrslam {
namespace merge {

// Why a pair of maps was not merged.
enum class RejectReason {
  kNone = 0,             // accepted
  kEmptyMap,             // a map has no known cell
  kTooFewCorners,        // fewer than two corners (or features) in a map
  kNoCandidates,         // no descriptor pair above the candidate similarity
  kTooFewInliers,        // no hypothesis with enough inliers
  kLowSimilarity,        // the best transform's overlap similarity is below the threshold
  kSmallOverlap,         // too few cells known in both maps under the transform
  kInconsistentOverlap,  // walls of one map land in free space of the other
  kAmbiguous,            // a shifted transform fits as well (a corridor, repeated doors)
  kLowConfidence,        // feature baseline: inliers / (8 + 0.3 matches) too low
};
const char* RejectReasonName(RejectReason reason);

// One pairwise estimate. The transform takes B's cell coordinates to A's: x along a grid
// row, y the grid row index (OccupancyGrid's, row 0 at the origin), cell centres at integers.
struct MergeResult {
  bool accepted = false;
  RejectReason reason = RejectReason::kNone;
  std::string detail;  // human-readable reason, with the figures that decided it
  Rigid2 cells_b_to_a;
  bool has_transform = false;  // false: rejected before any transform was estimated
  double similarity = 0.0;     // Eq. 2 over the overlap, or the baseline's confidence
  int inliers = 0;
  int corners_a = 0;
  int corners_b = 0;
  int candidates = 0;
  int overlap_cells = 0;        // sampled cells known in both maps
  double wall_agreement = 0.0;  // fraction of walls landing on walls (consistency check)
  // The uniqueness check's least loss of net wall support over its shifts (-1: not run).
  int distinguishing_walls = -1;
  // Walls of B that land in A's free space, away from A's walls (-1: not checked).
  int conflicting_walls = -1;
  // The stage whose estimate this is: "paper" (or the matcher's name), "fallback", "dense"
  // or "drift".
  std::string stage;
  double confidence = 0.0;  // feature baseline only
  double time_ms = 0.0;     // the estimation alone, wall clock
  double cpu_ms = 0.0;      // the same, CPU time of the calling thread
  // Paper matcher only: CPU ms of detection, description, candidates, RANSAC, verification,
  // of the fallback, the dense and the drift stage (0 when they did not run).
  double stage_ms[8] = {0, 0, 0, 0, 0, 0, 0, 0};
};

// CPU time of the calling thread in ms (wall time misleads on a shared machine).
double ThreadCpuMs();

// Estimates the rigid transform between two grids of the same resolution, with no guess.
class MapMatcher {
 public:
  virtual ~MapMatcher() = default;
  virtual std::string name() const = 0;
  virtual MergeResult Match(const OccupancyGrid& a, const OccupancyGrid& b) const = 0;
};

// "paper" (the default: the paper's pipeline with its improvements, then the fallback stage
// where it rejects), "paper-first" (the first stage alone), "paper-exact" (the paper's
// configuration, no improvements), "akaze" or "orb". Throws std::invalid_argument on another name.
std::unique_ptr<MapMatcher> CreateMatcher(const std::string& method);
// The names CreateMatcher takes, for the programs' and the scenario's checks, and the same as
// one comma-separated line for their messages.
const std::vector<std::string>& MatcherMethods();
std::string MatcherMethodList();

// A pairwise estimate between grids of any resolutions and origins: the coarser grid is
// resampled to the finer resolution first. Throws InputError when a resolution is not a
// positive number, or when resampling would exceed 64 M cells. frame_b_to_a takes points of B's map
// frame (metres) to A's map frame.
struct FrameEstimate {
  MergeResult result;
  Rigid2 frame_b_to_a;
};
FrameEstimate EstimateFrameTransform(const MapMatcher& matcher, const OccupancyGrid& a,
                                     const OccupancyGrid& b);

// Conversions between the cell transform of two grids and the transform of their frames,
// for grids of equal resolution.
Rigid2 CellToFrameTransform(const Rigid2& cells_b_to_a, const GridGeometry& a,
                            const GridGeometry& b);
Rigid2 FrameToCellTransform(const Rigid2& frame_b_to_a, const GridGeometry& a,
                            const GridGeometry& b);

// Nearest-neighbour resampling to a finer (or equal) resolution, same origin.
OccupancyGrid ResampleGrid(const OccupancyGrid& grid, double resolution);

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_MAP_MATCHER_H_
