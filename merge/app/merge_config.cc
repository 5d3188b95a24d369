#include "merge/app/merge_config.h"

#include <algorithm>
#include <string>

#include "merge/map_matcher.h"

namespace mrslam::merge {
namespace {

bool IsMethod(const std::string& method) {
  const std::vector<std::string>& known = MatcherMethods();
  return std::find(known.begin(), known.end(), method) != known.end();
}

void ReadHysteresis(Section s, TransformHysteresisOptions* o) {
  s.OptionalNonNegative("same_distance", &o->same_distance, "m");
  s.OptionalNonNegative("same_angle_deg", &o->same_angle_deg, "degrees");
  s.OptionalCount("confirmations_to_replace", &o->confirmations_to_replace, 1);
  s.OptionalNonNegative("improvement", &o->improvement, "similarity");
  s.OptionalCount("confirmations_to_accept", &o->confirmations_to_accept, 1);
  s.RejectUnknownKeys();
}

void ReadVerification(Section s, PaperMatcherOptions* o) {
  s.OptionalNumberIn("accept_similarity", &o->accept_similarity, 0.0, 1.0, "");
  Section consistency = s.Nested("consistency");
  consistency.OptionalNumberIn("min_wall_agreement", &o->consistency.min_wall_agreement, 0.0, 1.0,
                               "");
  consistency.OptionalNumberIn("drift_per_cell", &o->consistency.drift_per_cell, 0.0, 1.0, "");
  consistency.OptionalNonNegative("max_wall_tolerance", &o->consistency.max_wall_tolerance,
                                  "cells");
  consistency.RejectUnknownKeys();
  s.RejectUnknownKeys();
}

void ReadFusion(Section s, FusionOptions* o) {
  s.OptionalPositive("occupied_log_odds", &o->occupied_log_odds, "log-odds");
  s.OptionalNumberIn("free_log_odds", &o->free_log_odds, -1e12, -1e-9, "log-odds");
  s.RejectUnknownKeys();
}

}  // namespace

MergeProcessOptions ReadMergeOptions(Section& section) {
  MergeProcessOptions options;
  OnlineMergerOptions& m = options.merger;
  section.Optional("method", &m.method, MatcherMethodList().c_str());
  if (!IsMethod(m.method)) {
    section.Fail(section.Key("method"), "one of " + MatcherMethodList());
  }
  section.OptionalPositive("period", &m.period_s, "s");
  section.OptionalPositive("transforms_period", &options.transforms_period_s, "s");
  section.OptionalCount("min_changed_cells", &m.min_changed_cells, 0);
  section.OptionalNonNegative("min_known_area_m2", &m.min_known_area_m2, "m^2");
  section.OptionalCount("revoke_after_failures", &m.revoke_after_failures, 1);
  section.OptionalSwitch("largest_overlap_first", &m.largest_overlap_first);
  ReadHysteresis(section.Nested("hysteresis"), &m.hysteresis);
  ReadVerification(section.Nested("verification"), &m.verification);
  ReadFusion(section.Nested("fusion"), &m.fusion);
  section.RejectUnknownKeys();
  return options;
}

}  // namespace mrslam::merge
