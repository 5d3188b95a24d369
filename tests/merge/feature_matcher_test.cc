#include "merge/feature_matcher.h"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "merge/map_matcher.h"
#include "test_maps.h"

namespace mrslam {
namespace merge {
namespace {

using testing::AngleErrorDeg;
using testing::KnownPair;
using testing::LoadTestMap;
using testing::MakeKnownPair;
using testing::MeanPointError;

TEST_CASE("feature baselines sit behind the same interface and find an easy transform") {
  if (testing::TestMapsMissing()) return;
  const std::string method = GENERATE(std::string("akaze"), std::string("orb"));
  const std::unique_ptr<MapMatcher> matcher = CreateMatcher(method);
  CHECK(matcher->name() == method);
  const OccupancyGrid map = LoadTestMap("gdc3_offices");
  const KnownPair pair = MakeKnownPair(map, map, 0.5, 0.0, 0.0, 150);
  const MergeResult r = matcher->Match(pair.a, pair.b);
  INFO(method << ": " << RejectReasonName(r.reason) << " " << r.detail);
  REQUIRE(r.accepted);
  CHECK(r.confidence > 1.0);
  CHECK(MeanPointError(pair.b, r.cells_b_to_a, pair.truth) <= 3.0);
  CHECK(AngleErrorDeg(r.cells_b_to_a, pair.truth) <= 2.0);
}

TEST_CASE("feature baselines reject empty and featureless maps") {
  GridGeometry g;
  g.width = 64;
  g.height = 64;
  for (const char* method : {"akaze", "orb"}) {
    const std::unique_ptr<MapMatcher> matcher = CreateMatcher(method);
    CHECK(matcher->Match(OccupancyGrid(), OccupancyGrid(g, kCellFree)).reason ==
          RejectReason::kEmptyMap);
    CHECK_FALSE(matcher->Match(OccupancyGrid(g, kCellFree), OccupancyGrid(g, kCellFree)).accepted);
  }
}

TEST_CASE("unknown method names are refused") {
  CHECK_THROWS_AS(CreateMatcher("sift"), std::invalid_argument);
  CHECK(CreateMatcher("paper")->name() == "paper");
  CHECK(CreateMatcher("paper-exact")->name() == "paper-exact");
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
