#include "merge/app/merge_config.h"

#include <catch2/catch.hpp>
#include <string>

#include "tests/section_reader_test_util.h"

namespace mrslam::merge {
namespace {

MergeProcessOptions Read(const std::string& yaml) {
  return testing::ReadSectionText("merge", yaml, ReadMergeOptions);
}

std::string ErrorOf(const std::string& yaml) {
  return testing::SectionErrorText("merge", yaml, ReadMergeOptions);
}

TEST_CASE("merge options: an empty section gives the process defaults") {
  const MergeProcessOptions read = Read("{}");
  const MergeProcessOptions defaults;
  CHECK(read.merger.method == defaults.merger.method);
  CHECK(read.merger.period_s == defaults.merger.period_s);
  CHECK(read.transforms_period_s == defaults.transforms_period_s);
  CHECK(read.merger.hysteresis.confirmations_to_accept ==
        defaults.merger.hysteresis.confirmations_to_accept);
  CHECK(read.merger.verification.accept_similarity ==
        defaults.merger.verification.accept_similarity);
}

TEST_CASE("merge options: every key reaches its field") {
  const MergeProcessOptions o = Read(
      "{method: akaze, period: 3, transforms_period: 0.5, min_changed_cells: 10,"
      " min_known_area_m2: 4, revoke_after_failures: 3, largest_overlap_first: true,"
      " hysteresis: {same_distance: 0.3, same_angle_deg: 3, confirmations_to_replace: 4,"
      " improvement: 0.02, confirmations_to_accept: 1},"
      " verification: {accept_similarity: 0.85, consistency: {min_wall_agreement: 0.7,"
      " drift_per_cell: 0.02, max_wall_tolerance: 8}},"
      " fusion: {occupied_log_odds: 1.0, free_log_odds: -0.4}}");
  CHECK(o.merger.method == "akaze");
  CHECK(o.merger.period_s == 3.0);
  CHECK(o.transforms_period_s == 0.5);
  CHECK(o.merger.min_changed_cells == 10);
  CHECK(o.merger.min_known_area_m2 == 4.0);
  CHECK(o.merger.revoke_after_failures == 3);
  CHECK(o.merger.largest_overlap_first);
  CHECK(o.merger.hysteresis.same_distance == 0.3);
  CHECK(o.merger.hysteresis.same_angle_deg == 3.0);
  CHECK(o.merger.hysteresis.confirmations_to_replace == 4);
  CHECK(o.merger.hysteresis.improvement == 0.02);
  CHECK(o.merger.hysteresis.confirmations_to_accept == 1);
  CHECK(o.merger.verification.accept_similarity == 0.85);
  CHECK(o.merger.verification.consistency.min_wall_agreement == 0.7);
  CHECK(o.merger.verification.consistency.drift_per_cell == 0.02);
  CHECK(o.merger.verification.consistency.max_wall_tolerance == 8.0);
  CHECK(o.merger.fusion.occupied_log_odds == 1.0);
  CHECK(o.merger.fusion.free_log_odds == -0.4);
}

TEST_CASE("merge options: a typo or a bad value names the file and key") {
  const auto names = [](const std::string& yaml, const std::string& key) {
    const std::string e = ErrorOf(yaml);
    INFO(yaml << " -> " << e);
    CHECK(e.find("s.yaml: key '" + key + "'") != std::string::npos);
  };
  names("{methd: paper}", "merge.methd");
  names("{method: sift}", "merge.method");
  names("{period: 0}", "merge.period");
  names("{hysteresis: {confirmations: 2}}", "merge.hysteresis.confirmations");
  names("{verification: {consistency: {min_wall_agreement: 2}}}",
        "merge.verification.consistency.min_wall_agreement");
  names("{verification: {consistency: {drift_per_cell: -0.1}}}",
        "merge.verification.consistency.drift_per_cell");
}

}  // namespace
}  // namespace mrslam::merge
