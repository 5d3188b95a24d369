#include "merge/multi_map_merger.h"

#include <catch2/catch.hpp>

#include "merge/paper_matcher.h"
#include "test_maps.h"

namespace mrslam {
namespace merge {
namespace {

using testing::LoadTestMap;
using testing::Turn;
using testing::Window;

using testing::MakeThreeMaps;
using testing::ThreeMaps;

TEST_CASE("Algorithm 1 merges three maps where only (1,3) and (2,3) overlap") {
  if (testing::TestMapsMissing()) return;
  const ThreeMaps three = MakeThreeMaps();
  const PaperMatcher matcher;
  const MultiMergeResult result = MultiMapMerger(matcher).Merge(three.maps);
  REQUIRE(result.groups.size() == 1);
  const MapGroup& group = result.groups.front();
  // Name order: (R1, R2) fails, (R1, R3) merges into R1_R3, which then takes R2.
  CHECK(group.name == "R1_R3_R2");
  REQUIRE(result.attempts.size() == 3);
  CHECK(result.attempts[0].map_a == "R1");
  CHECK(result.attempts[0].map_b == "R2");
  CHECK_FALSE(result.attempts[0].merged);
  CHECK(result.attempts[1].map_b == "R3");
  CHECK(result.attempts[1].merged);
  CHECK(result.attempts[2].map_a == "R1_R3");
  CHECK(result.attempts[2].map_b == "R2");
  CHECK(result.attempts[2].merged);
  // Every member's transform into the group frame (R1's) matches the truth.
  const Rigid2 source_to_r1 = three.frame_to_source.at("R1").inverse();
  for (const std::string name : {"R1", "R2", "R3"}) {
    REQUIRE(group.member_to_group.count(name) == 1);
    const Rigid2 truth = source_to_r1 * three.frame_to_source.at(name);
    const Rigid2& got = group.member_to_group.at(name);
    INFO(name);
    CHECK((got.translation() - truth.translation()).norm() < 0.1);
    CHECK(std::fabs(NormalizeAngle(got.angle() - truth.angle())) < 0.5 * M_PI / 180.0);
  }
  // The composed map covers all three.
  const CellCounts counts = CountCells(group.grid);
  CHECK(counts.free > CountCells(three.maps[0].grid).free);
}

TEST_CASE("largest overlap first tries the pair with the most known cells first") {
  if (testing::TestMapsMissing()) return;
  ThreeMaps three = MakeThreeMaps();
  // Shrink R1 to a corner of itself, so that (R2, R3) has the largest overlap potential
  // while name order would try (R1, R2) first.
  OccupancyGrid& r1 = three.maps[0].grid;
  REQUIRE(three.maps[0].name == "R1");
  for (int y = 0; y < r1.height(); ++y) {
    for (int x = 0; x < r1.width(); ++x) {
      if (x > r1.width() / 2 || y > r1.height() / 2) r1.at(x, y) = kCellUnknown;
    }
  }
  const PaperMatcher matcher;
  MultiMapMergerOptions options;
  options.largest_overlap_first = true;
  const MultiMergeResult result = MultiMapMerger(matcher, options).Merge(three.maps);
  REQUIRE_FALSE(result.attempts.empty());
  CHECK(result.attempts[0].map_a == "R2");
  CHECK(result.attempts[0].map_b == "R3");
  CHECK(result.attempts[0].merged);
  // The same pairs merge in name order; only the order of the attempts differs.
  const MultiMergeResult by_name = MultiMapMerger(matcher).Merge(three.maps);
  CHECK(by_name.attempts[0].map_a == "R1");
  CHECK(result.groups.size() == by_name.groups.size());
}

TEST_CASE("Algorithm 1 stops when nothing more merges") {
  if (testing::TestMapsMissing()) return;
  ThreeMaps three = MakeThreeMaps();
  // Without R3 there is no bridge between R1 and R2.
  three.maps.pop_back();
  const PaperMatcher matcher;
  const MultiMergeResult result = MultiMapMerger(matcher).Merge(three.maps);
  CHECK(result.groups.size() == 2);
  CHECK(result.attempts.size() == 1);
  CHECK(result.groups[0].name == "R1");
  CHECK(result.groups[1].name == "R2");
}

TEST_CASE("Algorithm 1 asks the pair decision, which can refuse a merge") {
  if (testing::TestMapsMissing()) return;
  const ThreeMaps three = MakeThreeMaps();
  const PaperMatcher matcher;
  int asked = 0;
  const MultiMergeResult result = MultiMapMerger(matcher).Merge(
      three.maps, [&asked](const std::string&, const std::string&, const OccupancyGrid&,
                           const OccupancyGrid&, const FrameEstimate&, Rigid2*) {
        ++asked;
        return false;
      });
  CHECK(asked == 3);
  CHECK(result.groups.size() == 3);
  CHECK(MultiMapMerger(matcher).Merge({}).groups.empty());
}

TEST_CASE("a group that does not match as a whole joins through its members' held transform") {
  if (testing::TestMapsMissing()) return;
  const ThreeMaps three = MakeThreeMaps();
  const PaperMatcher matcher;
  // A transform of R3's frame into R2's, held from an earlier round (here, the truth).
  const Rigid2 r3_to_r2 = three.frame_to_source.at("R2").inverse() * three.frame_to_source.at("R3");
  // The decision refuses every pair that involves a group: only single robots match.
  const PairDecision singles_only = [](const std::string& a, const std::string& b,
                                       const OccupancyGrid&, const OccupancyGrid&,
                                       const FrameEstimate& e, Rigid2* t) {
    *t = e.frame_b_to_a;
    return e.result.accepted && a.find('_') == std::string::npos &&
           b.find('_') == std::string::npos;
  };
  std::vector<std::pair<std::string, std::string>> asked;
  const HeldPairTransform held = [&](const std::string& a, const std::string& b, Rigid2* b_to_a) {
    asked.emplace_back(a, b);
    if (a == "R3" && b == "R2") *b_to_a = r3_to_r2.inverse();
    return a == "R3" && b == "R2";
  };
  const MultiMergeResult without = MultiMapMerger(matcher).Merge(three.maps, singles_only);
  CHECK(without.groups.size() == 2);  // R1_R3 and R2
  const MultiMergeResult result = MultiMapMerger(matcher).Merge(three.maps, singles_only, held);
  REQUIRE(result.groups.size() == 1);
  REQUIRE(result.attempts.size() == 3);
  CHECK(result.attempts[2].map_a == "R1_R3");
  CHECK(result.attempts[2].through_pair == "R3 + R2");
  // Single robots are never asked for: their own pair was the decision's.
  CHECK(asked == std::vector<std::pair<std::string, std::string>>{{"R1", "R2"}, {"R3", "R2"}});
  const Rigid2 source_to_r1 = three.frame_to_source.at("R1").inverse();
  const Rigid2 truth = source_to_r1 * three.frame_to_source.at("R2");
  const Rigid2& got = result.groups.front().member_to_group.at("R2");
  CHECK((got.translation() - truth.translation()).norm() < 0.1);
  CHECK(std::fabs(NormalizeAngle(got.angle() - truth.angle())) < 0.5 * M_PI / 180.0);
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
