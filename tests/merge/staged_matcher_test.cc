#include "merge/staged_matcher.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "common/map_image.h"
#include "test_maps.h"

namespace mrslam {
namespace merge {
namespace {

using testing::AngleErrorDeg;
using testing::KnownPair;
using testing::LoadTestMap;
using testing::MakeKnownPair;
using testing::MeanPointError;
using testing::Radians;
using testing::Turn;
using testing::Window;

// Furniture moved in: 10 x 10 cell (0.5 m) cabinets in the map's free space, each at least
// 14 cells (0.7 m) from any other wall.
OccupancyGrid WithFurniture(OccupancyGrid map, int boxes, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> px(14, map.width() - 25), py(14, map.height() - 25);
  for (int placed = 0, tries = 0; placed < boxes && tries < 100000; ++tries) {
    const int x0 = px(rng), y0 = py(rng);
    bool free = true;
    for (int y = y0 - 14; y < y0 + 24 && free; ++y) {
      for (int x = x0 - 14; x < x0 + 24 && free; ++x) free = map.at(x, y) == kCellFree;
    }
    if (!free) continue;
    for (int y = y0; y < y0 + 10; ++y) {
      for (int x = x0; x < x0 + 10; ++x) map.at(x, y) = kCellOccupied;
    }
    ++placed;
  }
  return map;
}

constexpr double kStretch = 0.08;
constexpr double kBend = 2e-4;

// The map as a drifted SLAM run draws it: stretched along x by `stretch` and bent (y moving
// by `bend` cells per cell squared of x), both about column `about_x`, nearest neighbour.
OccupancyGrid Drifted(const OccupancyGrid& map, double stretch, double bend, double about_x) {
  OccupancyGrid out(map.geometry);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const double u = x - about_x;
      const double sx = about_x + u / (1.0 + stretch);
      const double sy = y - bend * u * u;
      out.at(x, y) =
          map.ValueOr(static_cast<int>(std::lround(sx)), static_cast<int>(std::lround(sy)));
    }
  }
  return out;
}

TEST_CASE("staged matcher with its fallback off is the first stage alone") {
  if (testing::TestMapsMissing()) return;
  const OccupancyGrid map = LoadTestMap("gdc3_offices");
  const KnownPair pair = MakeKnownPair(map, map, Radians(107.0), 2.5, -1.5);
  StagedMatcherOptions options;
  options.fallback_enabled = false;
  options.dense_enabled = false;
  const MergeResult staged = StagedMatcher(options).Match(pair.a, pair.b);
  const MergeResult first = PaperMatcher().Match(pair.a, pair.b);
  REQUIRE(staged.accepted == first.accepted);
  CHECK(staged.stage == "paper");
  CHECK(staged.stage_ms[5] == 0.0);
  CHECK(staged.stage_ms[6] == 0.0);
  CHECK(staged.cells_b_to_a.x() == Approx(first.cells_b_to_a.x()));
  CHECK(staged.similarity == Approx(first.similarity));
}

TEST_CASE(
    "the fallback accepts a known transform that moved furniture makes the first stage "
    "reject") {
  if (testing::TestMapsMissing()) return;
  const OccupancyGrid map = LoadTestMap("gdc3_offices");
  const double theta = GENERATE(17.0, 197.0, -45.0);
  const KnownPair pair = MakeKnownPair(map, WithFurniture(map, 100, 3), Radians(theta), 2.5, -1.5);
  const MergeResult first = PaperMatcher().Match(pair.a, pair.b);
  INFO("theta " << theta << ": first stage " << RejectReasonName(first.reason) << " "
                << first.detail << ", wall agreement " << first.wall_agreement);
  // The boxes are walls of B in A's free space: the strict check must see them.
  REQUIRE_FALSE(first.accepted);
  CHECK(first.reason == RejectReason::kInconsistentOverlap);
  const MergeResult r = StagedMatcher().Match(pair.a, pair.b);
  INFO("staged: " << RejectReasonName(r.reason) << " " << r.detail);
  REQUIRE(r.accepted);
  CHECK(r.stage == "fallback");
  CHECK(r.stage_ms[5] > 0.0);
  CHECK(MeanPointError(pair.b, r.cells_b_to_a, pair.truth) <= 1.0);
  CHECK(AngleErrorDeg(r.cells_b_to_a, pair.truth) <= 0.5);
}

TEST_CASE("staged matcher merges a real re-mapped pair (ut_gdc3 3 and 3ne) at its truth") {
  const char* kA = "maps/ut_gdc3/3.yaml";
  const char* kB = "maps/ut_gdc3/3ne.yaml";
  if (mrslam::testing::SkipWithoutData(kA) || mrslam::testing::SkipWithoutData(kB)) return;
  const OccupancyGrid whole_a = LoadMapImage(mrslam::testing::DataFile(kA)).grid;
  const OccupancyGrid whole_b = LoadMapImage(mrslam::testing::DataFile(kB)).grid;
  // PROVENANCE.md: 3ne's pixel (c, r) is 3's (c + 2, r + 680); grid rows count from the
  // bottom. The office wing of the test crop, from each map.
  const int bottom_a = whole_a.height() - 700 - 420;
  const int shift_y = whole_a.height() - whole_b.height() - 680;
  const OccupancyGrid crop_a = Window(whole_a, 440, bottom_a, 700, 420);
  const OccupancyGrid crop_b = Window(whole_b, 440 - 2, bottom_a - shift_y, 700, 420);
  const double theta = GENERATE(0.0, 107.0, 250.0);
  const KnownPair pair = MakeKnownPair(crop_a, crop_b, Radians(theta), 2.5, -1.5);
  const MergeResult r = StagedMatcher().Match(pair.a, pair.b);
  INFO("theta " << theta << ": " << RejectReasonName(r.reason) << " " << r.detail);
  REQUIRE(r.accepted);
  CHECK(MeanPointError(pair.b, r.cells_b_to_a, pair.truth) <= 1.5);
  CHECK(AngleErrorDeg(r.cells_b_to_a, pair.truth) <= 0.5);
}

TEST_CASE("staged matcher rejects windows of two different buildings, fallback included") {
  if (testing::TestMapsMissing()) return;
  const OccupancyGrid offices = LoadTestMap("gdc3_offices");
  const OccupancyGrid intel = LoadTestMap("intel_lab");
  const double theta = GENERATE(0.0, 33.0, 90.0, 211.0);
  Rigid2 unused;
  const OccupancyGrid b =
      Turn(Window(intel, 80, 80, 420, 420), theta * M_PI / 180.0, 0, 0, &unused);
  const MergeResult r = StagedMatcher().Match(Window(offices, 0, 0, 420, 420), b);
  INFO("theta " << theta << ": " << r.stage << " " << RejectReasonName(r.reason) << " "
                << r.detail);
  CHECK_FALSE(r.accepted);
  CHECK(r.stage == "paper");   // a rejection reports the first stage's reasons
  CHECK(r.stage_ms[5] > 0.0);  // after the fallback ran
  CHECK(r.stage_ms[6] > 0.0);  // and the dense stage
  CHECK(r.stage_ms[7] > 0.0);  // and the drift stage
}

TEST_CASE("the drift stage accepts a pair that drifted apart, which the rigid stages reject") {
  if (testing::TestMapsMissing()) return;
  const OccupancyGrid map = LoadTestMap("gdc3_offices");
  const double theta = GENERATE(17.0, 107.0, 211.0);
  // B's window starts at column 220: its overlap with A is columns 220-420 of the map.
  const KnownPair pair =
      MakeKnownPair(map, Drifted(map, kStretch, kBend, 320.0), Radians(theta), 2.5, -1.5);
  StagedMatcherOptions rigid;
  rigid.drift_enabled = false;
  const MergeResult without = StagedMatcher(rigid).Match(pair.a, pair.b);
  INFO("theta " << theta << ": rigid stages " << RejectReasonName(without.reason) << " "
                << without.detail);
  REQUIRE_FALSE(without.accepted);
  const MergeResult r = StagedMatcher().Match(pair.a, pair.b);
  INFO("staged: " << RejectReasonName(r.reason) << " " << r.detail);
  REQUIRE(r.accepted);
  CHECK(r.stage == "drift");
  CHECK(r.stage_ms[7] > 0.0);
  // The drift moves the overlap's cells by up to 9 cells; at its middle, where it moves none,
  // the estimate must put B within a quarter metre of where the truth does.
  const Eigen::Vector2d middle(320.0, 210.0);
  const Eigen::Vector2d in_b = pair.truth.inverse() * middle;
  CHECK((r.cells_b_to_a * in_b - middle).norm() <= 5.0);
  CHECK(AngleErrorDeg(r.cells_b_to_a, pair.truth) <= 2.0);
}

TEST_CASE("the dense stage finds a known transform where corners give no hypothesis") {
  if (testing::TestMapsMissing()) return;
  const OccupancyGrid map = LoadTestMap("gdc3_offices");
  const double theta = GENERATE(17.0, 107.0, 211.0, -45.0);
  const KnownPair pair = MakeKnownPair(map, map, Radians(theta), 2.5, -1.5);
  StagedMatcherOptions options;
  options.first.corners.max_corners = 3;  // too few corners for 5 inliers
  options.fallback_enabled = false;
  const StagedMatcher matcher(options);
  const MergeResult first = matcher.first().Match(pair.a, pair.b);
  REQUIRE_FALSE(first.accepted);
  const MergeResult r = matcher.Match(pair.a, pair.b);
  INFO("theta " << theta << ": " << RejectReasonName(r.reason) << " " << r.detail);
  REQUIRE(r.accepted);
  CHECK(r.stage == "dense");
  CHECK(MeanPointError(pair.b, r.cells_b_to_a, pair.truth) <= 1.0);
  CHECK(AngleErrorDeg(r.cells_b_to_a, pair.truth) <= 0.5);
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
