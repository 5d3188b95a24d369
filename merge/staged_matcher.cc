#include "merge/staged_matcher.h"

#include <utility>

namespace mrslam {
namespace merge {

PaperMatcherOptions StagedMatcherOptions::DefaultFallback() {
  PaperMatcherOptions o;
  o.ransac.hypotheses = 12;
  o.consistency.structural_walls_only = true;
  return o;
}

PaperMatcherOptions StagedMatcherOptions::DefaultDrift() {
  PaperMatcherOptions o;
  // About the SLAM's drift per metre between two places of a floor (1 % of the path, and a
  // path 2-3 times the straight line), up to the half metre that the live runs' wrong-merge
  // bound allows at 5 cm cells.
  o.consistency.drift_per_cell = 0.03;
  o.consistency.max_wall_tolerance = 10.0;
  return o;
}

StagedMatcher::StagedMatcher(const StagedMatcherOptions& options, std::string name)
    : options_(options),
      name_(std::move(name)),
      first_(options.first, "paper"),
      fallback_(options.fallback, "fallback"),
      dense_(options.dense),
      drift_(options.drift, "drift") {}

MergeResult StagedMatcher::Dense(const OccupancyGrid& a, const OccupancyGrid& b) const {
  const double cpu_start = ThreadCpuMs();
  const std::vector<Rigid2> guesses = dense_.Propose(ClassifyGrid(a), ClassifyGrid(b));
  const double propose_ms = ThreadCpuMs() - cpu_start;
  MergeResult r =
      first_.JudgeGuesses(a, b, guesses, options_.dense_search_cells, options_.dense_search_deg);
  r.stage = "dense";
  r.cpu_ms += propose_ms;
  return r;
}

MergeResult StagedMatcher::Match(const OccupancyGrid& a, const OccupancyGrid& b) const {
  MergeResult first = first_.Match(a, b);
  first.stage = "paper";
  if (first.accepted || first.reason == RejectReason::kEmptyMap) return first;
  MergeResult fallback, dense, drift;
  if (options_.fallback_enabled) {
    fallback = fallback_.Match(a, b);
    fallback.stage = "fallback";
  }
  if (options_.dense_enabled && !fallback.accepted) dense = Dense(a, b);
  if (options_.drift_enabled && !fallback.accepted && !dense.accepted) {
    drift = drift_.Match(a, b);
    drift.stage = "drift";
  }
  // The first later stage that accepts; otherwise the first stage's reasons.
  MergeResult result = fallback.accepted ? fallback
                       : dense.accepted  ? dense
                       : drift.accepted  ? drift
                                         : first;
  if (!result.accepted && options_.fallback_enabled) {
    result.detail += "; fallback: " + fallback.detail;
  }
  if (!result.accepted && options_.dense_enabled) result.detail += "; dense: " + dense.detail;
  if (!result.accepted && options_.drift_enabled) result.detail += "; drift: " + drift.detail;
  for (int k = 0; k < 5; ++k) result.stage_ms[k] = first.stage_ms[k];
  result.stage_ms[5] = fallback.cpu_ms;
  result.stage_ms[6] = dense.cpu_ms;
  result.stage_ms[7] = drift.cpu_ms;
  result.time_ms = first.time_ms + fallback.time_ms + dense.time_ms + drift.time_ms;
  result.cpu_ms = first.cpu_ms + fallback.cpu_ms + dense.cpu_ms + drift.cpu_ms;
  return result;
}

}  // namespace merge
}  // namespace mrslam
