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

StagedMatcher::StagedMatcher(const StagedMatcherOptions& options, std::string name)
    : options_(options),
      name_(std::move(name)),
      first_(options.first, "paper"),
      fallback_(options.fallback, "fallback") {}

MergeResult StagedMatcher::Match(const OccupancyGrid& a, const OccupancyGrid& b) const {
  MergeResult first = first_.Match(a, b);
  first.stage = "paper";
  if (first.accepted || !options_.fallback_enabled || first.reason == RejectReason::kEmptyMap) {
    return first;
  }
  MergeResult fallback = fallback_.Match(a, b);
  fallback.stage = "fallback";
  // The fallback's decision when it accepts; otherwise the first stage's reasons.
  MergeResult result = fallback.accepted ? fallback : first;
  if (!result.accepted) result.detail += "; fallback: " + fallback.detail;
  for (int k = 0; k < 5; ++k) result.stage_ms[k] = first.stage_ms[k];
  result.stage_ms[5] = fallback.cpu_ms;
  result.time_ms = first.time_ms + fallback.time_ms;
  result.cpu_ms = first.cpu_ms + fallback.cpu_ms;
  return result;
}

}  // namespace merge
}  // namespace mrslam
