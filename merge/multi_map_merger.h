#ifndef MRSLAM_MERGE_MULTI_MAP_MERGER_H_
#define MRSLAM_MERGE_MULTI_MAP_MERGER_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "merge/grid_fusion.h"
#include "merge/map_matcher.h"

namespace mrslam {
namespace merge {

struct NamedGrid {
  std::string name;
  OccupancyGrid grid;
};

// A set of robots whose maps are merged: a real robot, or a virtual robot "Ro1_Ro2" made of
// a merged pair. Its frame is its first member's map frame.
struct MapGroup {
  std::string name;
  std::vector<std::string> members;               // real robots, in merge order
  std::map<std::string, Rigid2> member_to_group;  // each member's map frame -> group frame
  OccupancyGrid grid;                             // the composed map, in the group frame
};

// One pairwise attempt of Algorithm 1.
struct PairAttempt {
  std::string map_a;
  std::string map_b;
  std::vector<std::string> members_b;  // the real robots in map_b
  FrameEstimate estimate;
  bool merged = false;  // the pair was merged (the estimate, or a held transform)
  Rigid2 frame_b_to_a;  // the transform used when merged
  // When the groups were joined through a held transform of two of their members ("A + B").
  std::string through_pair;
};

struct MultiMergeResult {
  std::vector<MapGroup> groups;       // one when everything merged
  std::vector<PairAttempt> attempts;  // in the order they were made
};

// Decides whether an estimate merges a pair, and with which transform. The default takes the
// estimate when the matcher accepted it; the online process plugs hysteresis and the
// re-verification of held transforms in here, which is why it sees the two grids.
using PairDecision = std::function<bool(const std::string& map_a, const std::string& map_b,
                                        const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                                        const FrameEstimate& estimate, Rigid2* frame_b_to_a)>;

// A held transform between two robots' own maps (robot B's frame -> robot A's), when the
// caller keeps one that still holds. A group that the matcher cannot merge with another as a
// whole is joined through it: a robot merged with another before either joined a larger
// group must not be lost because its map no longer matches the fused map at once.
using HeldPairTransform =
    std::function<bool(const std::string& robot_a, const std::string& robot_b, Rigid2* b_to_a)>;

struct MultiMapMergerOptions {
  FusionOptions fusion;
  // Improvement: try the pairs with the largest overlap potential first (the smaller of the
  // two maps' known areas: the most the two could share), instead of Algorithm 1's name
  // order. Ties keep name order; group names stay in name order either way.
  bool largest_overlap_first = false;
};

// The paper's Algorithm 1: robots in name order, pairwise merging; a merged pair becomes the
// virtual robot "Ro1_Ro2" and takes the place of the first one; scanning restarts until one
// map remains or no pair merges. A pair that failed is not tried again within a call.
class MultiMapMerger {
 public:
  MultiMapMerger(const MapMatcher& matcher, const FusionOptions& fusion = FusionOptions());
  MultiMapMerger(const MapMatcher& matcher, const MultiMapMergerOptions& options);
  MultiMergeResult Merge(std::vector<NamedGrid> maps, const PairDecision& decision = PairDecision(),
                         const HeldPairTransform& held = HeldPairTransform()) const;

 private:
  const MapMatcher& matcher_;
  MultiMapMergerOptions options_;
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_MULTI_MAP_MERGER_H_
