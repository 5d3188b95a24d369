#ifndef MRSLAM_MERGE_ONLINE_MERGER_H_
#define MRSLAM_MERGE_ONLINE_MERGER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "merge/merger_checkpoint.h"
#include "merge/multi_map_merger.h"
#include "merge/paper_matcher.h"
#include "merge/transform_hysteresis.h"

namespace mrslam {
namespace merge {

struct OnlineMergerOptions {
  // The first stage alone: the fallback stage is not yet judged on live runs (the look-alike
  // rooms and separate-building e2e cases).
  std::string method = "paper-first";
  // Schedule: Algorithm 1 reruns when at least this much simulation time has passed since
  // the last run and some robot's map has changed since then (at least
  // min_changed_cells cells, so a map republished unchanged costs nothing).
  double period_s = 2.0;
  int min_changed_cells = 50;
  // A robot's map takes part only once it knows this much area (m^2, free or occupied).
  // Young maps of one room look alike (a rectangle's corners match any other's), and an
  // early false merge misleads the decision-maker for the rest of the run.
  double min_known_area_m2 = 8.0;
  // Two agreeing accepted estimates, from maps that grew in between, before a pair is merged.
  TransformHysteresisOptions hysteresis = [] {
    TransformHysteresisOptions h;
    h.confirmations_to_accept = 2;
    return h;
  }();
  // A held transform that the newest estimate does not confirm is checked again on the
  // current maps (`verification`: the paper matcher's overlap, similarity and consistency
  // tests, with no search). After this many failed checks in a row it is revoked: the pair
  // splits and starts over, so a wrong merge does not last as the maps grow apart.
  // The similarity needed there is lower than for a new merge (0.8, not 0.9): SLAM drift
  // slowly lowers a correct transform's similarity on large maps, and replacing it with a
  // better one is the hysteresis' job; a wrong transform fails the consistency check.
  int revoke_after_failures = 2;
  PaperMatcherOptions verification = [] {
    PaperMatcherOptions v;
    v.accept_similarity = 0.8;
    v.consistency.min_wall_agreement = 0.6;  // drift displaces walls of large maps
    // A held transform was pinned when it was taken; drift, not a corridor, is what
    // lowers its support later.
    v.uniqueness.enabled = false;
    return v;
  }();
  FusionOptions fusion;
  // Algorithm 1's pair order (MultiMapMergerOptions::largest_overlap_first). Off until it is
  // judged on the e2e scenarios.
  bool largest_overlap_first = false;
};

// One robot's entry in the output: its transform into the global frame.
struct RobotPlacement {
  std::string robot;
  std::string group;   // the (virtual) robot it is merged into
  bool valid = false;  // in the global map
  Rigid2 to_global;    // its map frame -> global frame
  double similarity = 0.0;
  int inliers = 0;
  int64_t accepted_utime = 0;
};

struct OnlineMergeOutput {
  int64_t utime = 0;
  OccupancyGrid merged;                    // the global map
  std::string global_group;                // whose group it is, e.g. "Jade_Luna"
  std::vector<RobotPlacement> placements;  // one per robot, in robot order
  std::vector<PairAttempt> attempts;       // of this run
  // Pairs whose held transform was revoked in this run, as "A + B: why".
  std::vector<std::string> revoked;
  // Robots left out of this run because their maps are still too small.
  std::vector<std::string> too_young;
};

// The online merger's logic without LCM: latest map per robot, the schedule, Algorithm 1 with
// hysteresis on every pair's transform. The global frame is the map frame of the first robot
// (by name) of the largest group.
class OnlineMerger {
 public:
  OnlineMerger(std::vector<std::string> robots, const OnlineMergerOptions& options);

  // Stores a robot's newest map. Unknown robots are ignored (returns false).
  bool SetMap(const std::string& robot, OccupancyGrid grid);
  // True when the schedule says Step should run at utime.
  bool Due(int64_t utime) const;
  // Runs Algorithm 1 now.
  OnlineMergeOutput Step(int64_t utime);

  const std::vector<std::string>& robots() const { return robots_; }

  // Everything Step depends on, to continue after a restart.
  MergerCheckpoint Checkpoint(int64_t utime) const;
  // Continues from a checkpoint: its maps (of robots in this merger's team) all count as
  // changed, so that the next due Step publishes the global map again, under the held
  // transforms. Returns the number of maps restored.
  int Restore(const MergerCheckpoint& checkpoint);

 private:
  std::vector<std::string> robots_;
  OnlineMergerOptions options_;
  std::unique_ptr<MapMatcher> matcher_;
  PaperMatcher verifier_;
  std::map<std::string, OccupancyGrid> maps_;
  std::map<std::string, bool> changed_;
  // What the merger remembers of one pair of (virtual) robots.
  struct PairState {
    explicit PairState(const TransformHysteresisOptions& options) : hysteresis(options) {}
    TransformHysteresis hysteresis;
    int failed_checks = 0;        // re-verifications failed in a row
    int64_t accepted_utime = -1;  // when the held transform was taken; -1: never
  };
  std::map<std::pair<std::string, std::string>, PairState> pairs_;
  std::map<std::string, int64_t> robot_accepted_utime_;
  int64_t last_step_utime_ = -1;

  // The maps that know enough area to take part; the others' robots go to too_young.
  std::vector<NamedGrid> MapsOldEnough(std::vector<std::string>* too_young) const;
  // Algorithm 1's decision on one pair: hysteresis on its estimates, and the re-check of a
  // held transform the newest estimate does not confirm.
  bool DecidePair(int64_t utime, const std::string& a, const std::string& b,
                  const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                  const FrameEstimate& estimate, Rigid2* transform,
                  std::vector<std::string>* revoked);
  // Verifies the held transform on the current maps. After revoke_after_failures failures in
  // a row it is replaced by the newest estimate if that one is accepted, else revoked
  // (returns false).
  bool RecheckHeldTransform(int64_t utime, const std::string& pair_name,
                            const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                            const FrameEstimate& estimate, PairState* pair,
                            std::vector<std::string>* revoked);
  // A held transform of two robots' own maps, re-verified on their current maps as
  // RecheckHeldTransform does: how a robot joins a group that it was merged with through one
  // of its members before that member joined the group.
  bool HeldRobotTransform(int64_t utime, const std::string& robot_a, const std::string& robot_b,
                          Rigid2* b_to_a, std::vector<std::string>* revoked);
  // One placement per robot in robot order, the global group and its map.
  void PlaceRobots(const std::vector<MapGroup>& groups, int64_t utime, OnlineMergeOutput* out);
  // The figures and acceptance time of a robot in the global map; joined_by is the attempt
  // that brought it in (null for the global frame's own robot).
  void PlaceInGlobal(const PairAttempt* joined_by, int64_t utime, RobotPlacement* p);
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_ONLINE_MERGER_H_
