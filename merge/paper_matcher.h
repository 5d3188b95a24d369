#ifndef MRSLAM_MERGE_PAPER_MATCHER_H_
#define MRSLAM_MERGE_PAPER_MATCHER_H_

#include <cstdint>
#include <vector>

#include "merge/corner_detector.h"
#include "merge/cylindrical_descriptor.h"
#include "merge/map_matcher.h"
#include "merge/structural_walls.h"

namespace mrslam {
namespace merge {

struct RansacOptions {
  // Candidate pairs drawn at random for 2-point hypotheses; every pair is tried when there
  // are fewer. Most draws end at the cheap length and orientation tests.
  int iterations = 20000;
  // Improvement: stop drawing once an all-inlier pair has been drawn with this confidence
  // (0: always draw `iterations`, the paper), but never before min_iterations draws.
  double confidence = 0.999;
  int min_iterations = 500;
  double inlier_distance = 3.0;        // cells
  int min_inliers = 5;                 // the paper: accepted with more than 4 inliers
  double min_pair_distance = 4.0;      // cells between the two points of a hypothesis
  double pair_length_tolerance = 2.0;  // cells of disagreement between the two point pairs
  // Improvement: a hypothesis and its inliers must agree with the rotations predicted by
  // the corners' orientations (0 disables).
  double orientation_tolerance_deg = 35.0;
  int hypotheses = 4;  // best distinct hypotheses verified (the paper: 1)
  uint64_t seed = 0x5eed;
};

struct OverlapConsistencyOptions {
  bool enabled = true;          // improvement; the paper has no such check
  double wall_tolerance = 1.5;  // cells: a wall within this of a wall agrees
  // agreeing / (agreeing + walls in free space). Correct merges of live maps score 0.94-0.98;
  // two look-alike rooms whose outer walls coincide but whose inner walls land in free space
  // score about 0.55-0.6, which the earlier 0.6 let through now and then.
  double min_wall_agreement = 0.8;
  int min_agreeing_walls = 60;  // agreeing wall cells
  // A wall's tolerance grows by this many cells per cell of distance from where the walls
  // agree rigidly, up to max_wall_tolerance: maps that drifted apart (0 keeps it rigid).
  double drift_per_cell = 0.0;
  double max_wall_tolerance = 10.0;  // cells
  bool symmetric = true;             // check A's walls in B too
  // Fallback stage: only walls on long straight walls are checked, so that furniture moved
  // between two mappings of a floor does not count against a correct transform.
  bool structural_walls_only = false;
  StructuralWallOptions structural;
};

// Improvement: a transform must be pinned in every direction. B is shifted by each of
// `shift_cells` along 8 directions; each shift must lose at least min_distinguishing_walls of
// B's net wall support (walls on A's walls minus walls in A's free space). An overlap that is
// one featureless corridor, or a row of like doors, fits as well further along, and such a
// pair waits until the maps show where the corridor ends.
struct UniquenessOptions {
  bool enabled = true;
  std::vector<int> shift_cells = {6, 12, 24, 48};
  int min_distinguishing_walls = 30;  // wall cells, at full resolution
  // And at least this many times the walls of B that land in A's free space: the evidence
  // for this transform over its nearest rival must outweigh the evidence against it. Two
  // stretches of one long corridor fit in every direction but along it, where the only
  // distinguishing walls are doors and corridor ends, and those land in free space.
  double min_support_per_conflict = 1.0;
  int max_walls = 8000;  // B's walls used, evenly subsampled
  // Also judge RANSAC's other hypotheses once one is accepted: if one that puts B's centre
  // more than same_place_cells away (or turns it by more than same_place_deg) passes as
  // well, two places of A fit B and the pair waits.
  bool judge_other_hypotheses = true;
  double same_place_cells = 10.0;
  double same_place_deg = 3.0;
};

struct PaperMatcherOptions {
  CornerDetectorOptions corners;
  CylindricalDescriptorOptions descriptor;
  double candidate_similarity = 0.7;  // the paper: a pair is a candidate above 0.7
  // Improvement: keep only the best candidates of each corner of B (0: all, the paper).
  int max_candidates_per_corner = 3;
  int max_candidates = 20000;  // safety cap on the candidate list (best kept)
  // Descriptor alignment search in sectors (11.25 degrees each) either way, which absorbs
  // orientation quantisation.
  int sector_search = 1;  // at most 16
  RansacOptions ransac;
  double theta_search_deg = 7.0;   // the paper: +-7 degrees
  double theta_step_deg = 0.5;     // in 0.5 degree steps
  double accept_similarity = 0.9;  // the paper: accepted at similarity >= 0.9
  int similarity_stride = 3;       // cells sampled for Eq. 2 over the overlap (every n-th)
  int min_overlap_cells = 200;     // sampled cells known in both maps
  // Improvement: Gauss-Newton on A's wall distance field after the theta search.
  bool subcell_refinement = true;
  int refinement_iterations = 8;
  int refinement_points = 4000;
  OverlapConsistencyOptions consistency;
  UniquenessOptions uniqueness;
  // Hypotheses are verified best first; stop at the first accepted one.
  bool stop_at_first_accepted = true;

  // The paper's pipeline with none of the improvements.
  static PaperMatcherOptions PaperExact();
};

// The paper's pipeline: corners, cylindrical descriptors, candidates, RANSAC, theta
// refinement, similarity decision; plus the optional improvements above.
class PaperMatcher : public MapMatcher {
 public:
  explicit PaperMatcher(const PaperMatcherOptions& options = PaperMatcherOptions(),
                        std::string name = "paper");
  std::string name() const override { return name_; }
  MergeResult Match(const OccupancyGrid& a, const OccupancyGrid& b) const override;
  // Judges a given transform (B's cells -> A's cells) by the same tests as Match's decision:
  // overlap, similarity and the overlap-consistency check, with no search. The online merger
  // uses it to re-check a held transform as the maps grow.
  MergeResult Verify(const OccupancyGrid& a, const OccupancyGrid& b,
                     const Rigid2& cells_b_to_a) const;
  // Judges coarse guesses (B's cells -> A's cells, best first) of a dense search: each one is
  // refined by a local search of +-search_cells and +-search_deg on Eq. 2, then by the
  // sub-cell refinement, then judged as Match's hypotheses are. Returns the first accepted
  // one, else the best rejected one.
  MergeResult JudgeGuesses(const OccupancyGrid& a, const OccupancyGrid& b,
                           const std::vector<Rigid2>& guesses, int search_cells,
                           double search_deg) const;
  const PaperMatcherOptions& options() const { return options_; }

 private:
  PaperMatcherOptions options_;
  std::string name_;
  CornerDetector detector_;
  CylindricalDescriptor descriptor_;
};

// Verify for grids of any resolutions and origins (resampled as EstimateFrameTransform does),
// with the transform between their map frames.
FrameEstimate VerifyFrameTransform(const PaperMatcher& verifier, const OccupancyGrid& a,
                                   const OccupancyGrid& b, const Rigid2& frame_b_to_a);

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_PAPER_MATCHER_H_
