#ifndef MRSLAM_MERGE_STAGED_MATCHER_H_
#define MRSLAM_MERGE_STAGED_MATCHER_H_

#include <string>

#include "merge/paper_matcher.h"
#include "merge/spectrum_search.h"

namespace mrslam {
namespace merge {

struct StagedMatcherOptions {
  PaperMatcherOptions first;  // the paper's pipeline with its improvements
  // Runs only where the first stage rejects the pair.
  bool fallback_enabled = true;
  PaperMatcherOptions fallback = DefaultFallback();
  // Then, where the fallback rejects too, Carpin's dense search proposes transforms, each
  // refined locally and held to the first stage's own decision tests.
  bool dense_enabled = true;
  SpectrumSearchOptions dense;
  int dense_search_cells = 3;     // local search about each guess, in cells either way
  double dense_search_deg = 1.0;  // and in degrees either way
  // Last, where every stage above rejects, the first stage again with a wall tolerance that
  // grows with the distance from where the walls agree: maps whose SLAM drifted apart.
  bool drift_enabled = true;
  PaperMatcherOptions drift = DefaultDrift();

  // The first stage's options, with more RANSAC hypotheses, each verified on the structural
  // walls only, so that moved furniture and clutter do not reject a correct transform.
  static PaperMatcherOptions DefaultFallback();
  // The first stage's options with OverlapConsistencyOptions::drift_per_cell set.
  static PaperMatcherOptions DefaultDrift();
};

// The paper's pipeline first; where it rejects the pair, a fallback stage whose verification
// tolerates moved furniture. MergeResult::stage names the stage whose result is returned, and
// stage_ms[5], [6] and [7] hold the fallback's, the dense and the drift stage's CPU ms.
class StagedMatcher : public MapMatcher {
 public:
  explicit StagedMatcher(const StagedMatcherOptions& options = StagedMatcherOptions(),
                         std::string name = "paper");
  std::string name() const override { return name_; }
  MergeResult Match(const OccupancyGrid& a, const OccupancyGrid& b) const override;
  const PaperMatcher& first() const { return first_; }

 private:
  StagedMatcherOptions options_;
  std::string name_;
  PaperMatcher first_;
  PaperMatcher fallback_;
  SpectrumSearch dense_;
  PaperMatcher drift_;

  MergeResult Dense(const OccupancyGrid& a, const OccupancyGrid& b) const;
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_STAGED_MATCHER_H_
