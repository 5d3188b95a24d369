#ifndef MRSLAM_MERGE_STAGED_MATCHER_H_
#define MRSLAM_MERGE_STAGED_MATCHER_H_

#include <string>

#include "merge/paper_matcher.h"

namespace mrslam {
namespace merge {

struct StagedMatcherOptions {
  PaperMatcherOptions first;  // the paper's pipeline with its improvements
  // Runs only where the first stage rejects the pair.
  bool fallback_enabled = true;
  PaperMatcherOptions fallback = DefaultFallback();

  // The first stage's options, with more RANSAC hypotheses, each verified on the structural
  // walls only, so that moved furniture and clutter do not reject a correct transform.
  static PaperMatcherOptions DefaultFallback();
};

// The paper's pipeline first; where it rejects the pair, a fallback stage whose verification
// tolerates moved furniture. MergeResult::stage names the stage whose result is returned, and
// stage_ms[5] holds the fallback's CPU ms.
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
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_STAGED_MATCHER_H_
