#include "merge/paper_matcher.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "common/errors.h"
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
using testing::Radians;
using testing::Turn;
using testing::Window;

// Two windows of the real office crop overlapping by about half, B turned and shifted.
KnownPair MakeOfficePair(double theta_deg, double sx, double sy) {
  const OccupancyGrid map = LoadTestMap("gdc3_offices");
  return MakeKnownPair(map, map, Radians(theta_deg), sx, sy);
}

TEST_CASE("paper matcher recovers a known transform on a real map in every quadrant") {
  if (testing::TestMapsMissing()) return;
  const double theta = GENERATE(17.0, 107.0, 197.0, 287.0, 0.0, 90.0, -45.0);
  const KnownPair pair = MakeOfficePair(theta, 3.3, -2.6);
  const PaperMatcher matcher;
  const MergeResult r = matcher.Match(pair.a, pair.b);
  INFO("theta " << theta << " reason " << RejectReasonName(r.reason) << " " << r.detail);
  REQUIRE(r.accepted);
  CHECK(r.reason == RejectReason::kNone);
  CHECK(MeanPointError(pair.b, r.cells_b_to_a, pair.truth) <= 1.0);
  CHECK(AngleErrorDeg(r.cells_b_to_a, pair.truth) <= 0.5);
  CHECK(r.similarity >= 0.9);
  CHECK(r.inliers > 4);
}

TEST_CASE("paper-exact configuration is the paper's, with every improvement off") {
  if (testing::TestMapsMissing()) return;
  const PaperMatcherOptions o = PaperMatcherOptions::PaperExact();
  CHECK(o.candidate_similarity == 0.7);
  CHECK(o.ransac.min_inliers == 5);  // more than 4
  CHECK(o.theta_search_deg == 7.0);
  CHECK(o.theta_step_deg == 0.5);
  CHECK(o.accept_similarity == 0.9);
  CHECK(o.corners.orientation_step_deg == 22.5);
  CHECK(o.max_candidates_per_corner == 0);
  CHECK(o.ransac.hypotheses == 1);
  CHECK(o.ransac.orientation_tolerance_deg == 0.0);
  CHECK_FALSE(o.subcell_refinement);
  CHECK_FALSE(o.consistency.enabled);
  CHECK_FALSE(o.uniqueness.enabled);
  // Its decisions follow its thresholds alone.
  const PaperMatcher matcher(o, "paper-exact");
  for (const double theta : {63.0, 150.0}) {
    const KnownPair pair = MakeOfficePair(theta, 0.0, 0.0);
    const MergeResult r = matcher.Match(pair.a, pair.b);
    if (r.accepted) {
      CHECK(r.similarity >= 0.9);
      CHECK(r.inliers > 4);
    } else {
      CHECK(r.reason != RejectReason::kInconsistentOverlap);
    }
  }
}

TEST_CASE("paper matcher rejects non-overlapping pairs") {
  if (testing::TestMapsMissing()) return;
  const OccupancyGrid offices = LoadTestMap("gdc3_offices");
  const OccupancyGrid intel = LoadTestMap("intel_lab");
  const PaperMatcher matcher;
  SECTION("different buildings") {
    const MergeResult r = matcher.Match(Window(offices, 0, 0, 400, 420), intel);
    CHECK_FALSE(r.accepted);
    CHECK(r.reason != RejectReason::kNone);
    CHECK_FALSE(r.detail.empty());
  }
  SECTION("two far apart parts of the same building") {
    Rigid2 unused;
    const OccupancyGrid b = Turn(Window(offices, 420, 0, 280, 420), 0.7, 0.0, 0.0, &unused);
    const MergeResult r = matcher.Match(Window(offices, 0, 0, 280, 420), b);
    CHECK_FALSE(r.accepted);
  }
}

TEST_CASE("paper matcher rejects bad inputs with a reason, never throws") {
  if (testing::TestMapsMissing()) return;
  const PaperMatcher matcher;
  const OccupancyGrid offices = Window(LoadTestMap("gdc3_offices"), 0, 0, 300, 300);
  GridGeometry g;
  g.width = 50;
  g.height = 40;
  SECTION("empty grid") {
    const MergeResult r = matcher.Match(OccupancyGrid(), offices);
    CHECK_FALSE(r.accepted);
    CHECK(r.reason == RejectReason::kEmptyMap);
    CHECK(matcher.Match(offices, OccupancyGrid()).reason == RejectReason::kEmptyMap);
  }
  SECTION("all unknown") {
    CHECK(matcher.Match(offices, OccupancyGrid(g, kCellUnknown)).reason == RejectReason::kEmptyMap);
  }
  SECTION("no corners at all") {
    CHECK(matcher.Match(offices, OccupancyGrid(g, kCellFree)).reason ==
          RejectReason::kTooFewCorners);
  }
  SECTION("one-cell grid") {
    GridGeometry tiny;
    tiny.width = 1;
    tiny.height = 1;
    CHECK_FALSE(matcher.Match(OccupancyGrid(tiny, kCellOccupied), offices).accepted);
  }
  SECTION("a zero or wildly different resolution is refused, not resampled") {
    OccupancyGrid zero = offices;
    zero.geometry.resolution = 0.0;
    CHECK_THROWS_AS(EstimateFrameTransform(matcher, offices, zero), InputError);
    OccupancyGrid coarse = offices;
    coarse.geometry.resolution = 1000.0;
    CHECK_THROWS_AS(EstimateFrameTransform(matcher, offices, coarse), InputError);
  }
  SECTION("mismatched sizes are fine: the same map in a larger canvas") {
    Rigid2 canvas_to_src;
    const OccupancyGrid bigger = Turn(offices, 0.0, 40.0, 10.0, &canvas_to_src);
    REQUIRE(bigger.width() != offices.width());
    const MergeResult r = matcher.Match(offices, bigger);
    REQUIRE(r.accepted);
    CHECK(MeanPointError(bigger, r.cells_b_to_a, canvas_to_src) <= 1.0);
  }
}

TEST_CASE("cell and frame transforms convert both ways") {
  GridGeometry a, b;
  a.resolution = b.resolution = 0.05;
  a.origin = Eigen::Vector2d(-3.0, 2.0);
  b.origin = Eigen::Vector2d(10.0, -1.5);
  const Rigid2 cells(12.5, -7.25, 0.8);
  const Rigid2 frame = CellToFrameTransform(cells, a, b);
  const Rigid2 back = FrameToCellTransform(frame, a, b);
  CHECK(back.x() == Approx(cells.x()));
  CHECK(back.y() == Approx(cells.y()));
  CHECK(back.angle() == Approx(cells.angle()));
  // A cell centre of B lands on the matching cell centre of A in metres too.
  const Eigen::Vector2d cell_b(4.0, 9.0);
  const Eigen::Vector2d centre_b = b.origin + 0.05 * (cell_b + Eigen::Vector2d(0.5, 0.5));
  const Eigen::Vector2d cell_a = cells * cell_b;
  const Eigen::Vector2d centre_a = a.origin + 0.05 * (cell_a + Eigen::Vector2d(0.5, 0.5));
  CHECK((frame * centre_b - centre_a).norm() < 1e-9);
}

TEST_CASE("unequal resolutions and origins are matched on the finer grid") {
  if (testing::TestMapsMissing()) return;
  const KnownPair pair = MakeOfficePair(40.0, 0.0, 0.0);
  OccupancyGrid a = pair.a;
  a.geometry.origin = Eigen::Vector2d(1.5, -2.0);
  // B at twice the cell size: every other cell, with walls kept where any of the four is one.
  OccupancyGrid b;
  b.geometry = pair.b.geometry;
  b.geometry.resolution = 0.1;
  b.geometry.width = pair.b.width() / 2;
  b.geometry.height = pair.b.height() / 2;
  b.geometry.origin = Eigen::Vector2d(-4.0, 7.0);
  b.cells.assign(b.geometry.NumCells(), kCellUnknown);
  for (int y = 0; y < b.height(); ++y) {
    for (int x = 0; x < b.width(); ++x) {
      int8_t v = kCellUnknown;
      for (int k = 0; k < 4; ++k) {
        const int8_t s = pair.b.at(2 * x + (k & 1), 2 * y + (k >> 1));
        if (s == kCellOccupied) v = kCellOccupied;
        if (s == kCellFree && v == kCellUnknown) v = kCellFree;
      }
      b.at(x, y) = v;
    }
  }
  const PaperMatcher matcher;
  const FrameEstimate estimate = EstimateFrameTransform(matcher, a, b);
  REQUIRE(estimate.result.accepted);
  // Truth in metres: B frame -> B fine cells -> A cells -> A frame.
  GridGeometry fine_b = b.geometry;
  fine_b.resolution = 0.05;
  const Rigid2 truth_frame = CellToFrameTransform(pair.truth, a.geometry, fine_b);
  // The coarse cell (x, y) covers fine cells 2x..2x+1: its centre is half a fine cell off.
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d p =
        b.geometry.origin + Eigen::Vector2d(k & 1 ? 20.0 : 2.0, k & 2 ? 20.0 : 2.0);
    worst = std::max(worst, (estimate.frame_b_to_a * p - truth_frame * p).norm());
  }
  CHECK(worst < 0.12);
  CHECK(AngleErrorDeg(estimate.frame_b_to_a, truth_frame) < 1.0);
}

// A corridor 360 cells long between walls at rows 20 and 40, outside unknown; with
// `rooms`, two doors in the top wall open into rooms behind it.
OccupancyGrid CorridorMap(bool rooms) {
  GridGeometry g;
  g.width = 400;
  g.height = 60;
  OccupancyGrid map(g);
  for (int x = 20; x < 380; ++x) {
    map.at(x, 20) = kCellOccupied;
    map.at(x, 40) = kCellOccupied;
    for (int y = 21; y < 40; ++y) map.at(x, y) = kCellFree;
  }
  if (!rooms) return map;
  for (const int door : {150, 230}) {
    for (int x = door - 15; x <= door + 15; ++x) {
      map.at(x, 4) = kCellOccupied;
      for (int y = 5; y < 20; ++y) map.at(x, y) = kCellFree;
    }
    for (int y = 4; y < 20; ++y) {
      map.at(door - 15, y) = kCellOccupied;
      map.at(door + 15, y) = kCellOccupied;
    }
    for (int x = door - 9; x <= door + 9; ++x) map.at(x, 20) = kCellFree;
  }
  return map;
}

// Cells [x0, x0 + width) of every row: B's map of the corridor's middle, ends not seen.
OccupancyGrid Columns(const OccupancyGrid& map, int x0, int width) {
  GridGeometry g = map.geometry;
  g.width = width;
  OccupancyGrid part(g);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < width; ++x) part.at(x, y) = map.at(x0 + x, y);
  }
  return part;
}

TEST_CASE("a transform the overlap does not pin along a corridor is rejected as ambiguous") {
  const bool rooms = GENERATE(false, true);
  const OccupancyGrid a = CorridorMap(rooms);
  const OccupancyGrid b = Columns(a, 100, 200);
  const PaperMatcher matcher;
  for (const double shift : {0.0, 10.0, 30.0}) {
    const MergeResult r = matcher.Verify(a, b, Rigid2(100.0 + shift, 0.0, 0.0));
    INFO("rooms " << rooms << " shift " << shift << ": " << RejectReasonName(r.reason) << " "
                  << r.detail);
    CHECK(r.wall_agreement > (rooms && shift > 0 ? 0.0 : 0.99));
    if (!rooms) {
      // Every shift along the bare corridor fits as well as the truth.
      CHECK(r.reason == RejectReason::kAmbiguous);
      CHECK(r.distinguishing_walls < matcher.options().uniqueness.min_distinguishing_walls);
    } else if (shift == 0.0) {
      // The rooms' side walls and the door jambs pin it.
      CHECK(r.accepted);
      CHECK(r.distinguishing_walls >= matcher.options().uniqueness.min_distinguishing_walls);
    } else {
      CHECK_FALSE(r.accepted);
    }
  }
  // Without the check, 30 cells along the corridor passes the other tests, rooms or not.
  PaperMatcherOptions unchecked;
  unchecked.uniqueness.enabled = false;
  CHECK(PaperMatcher(unchecked).Verify(a, b, Rigid2(130.0, 0.0, 0.0)).accepted);
}

// A corridor like CorridorMap's, open at both ends, with a door in its top wall every 60
// cells: any two of its stretches look alike.
OccupancyGrid DoorRowCorridor() {
  OccupancyGrid map = CorridorMap(false);
  for (int door = 60; door < 380; door += 60) {
    for (int x = door - 9; x <= door + 9; ++x) map.at(x, 20) = kCellFree;
  }
  return map;
}

TEST_CASE("a stretch of corridor whose end lands in the other map's free corridor is rejected") {
  const OccupancyGrid a = DoorRowCorridor();
  const OccupancyGrid stretch = Columns(a, 100, 200);
  // B's own stretch of the same kind of corridor, which ends in a wall three cells thick at
  // its column 150; in A, 100 cells along, the corridor goes on there.
  OccupancyGrid b = stretch;
  for (int y = 21; y < 40; ++y) {
    for (int x = 150; x < 153; ++x) b.at(x, y) = kCellOccupied;
    for (int x = 153; x < 200; ++x) b.at(x, y) = kCellUnknown;
  }
  const Rigid2 doors_aligned(100.0, 0.0, 0.0);
  const PaperMatcher matcher;
  const MergeResult r = matcher.Verify(a, b, doors_aligned);
  INFO(RejectReasonName(r.reason) << " " << r.detail << "; distinguishing "
                                  << r.distinguishing_walls << ", conflicting "
                                  << r.conflicting_walls << ", agreement " << r.wall_agreement);
  // The end wall is a small part of B's walls and the doors pin the transform locally...
  CHECK(r.wall_agreement > 0.85);
  CHECK(r.distinguishing_walls >= matcher.options().uniqueness.min_distinguishing_walls);
  // ...but the walls that land in A's free space outweigh what pins it.
  CHECK_FALSE(r.accepted);
  CHECK(r.reason == RejectReason::kAmbiguous);
  CHECK(r.distinguishing_walls < r.conflicting_walls);
  PaperMatcherOptions unweighed;
  unweighed.uniqueness.min_support_per_conflict = 0.0;
  CHECK(PaperMatcher(unweighed).Verify(a, b, doors_aligned).accepted);
  // The stretch that is really there, with no end wall, is accepted.
  const MergeResult truth = matcher.Verify(a, stretch, doors_aligned);
  INFO(RejectReasonName(truth.reason) << " " << truth.detail);
  CHECK(truth.accepted);
  CHECK(truth.conflicting_walls == 0);
}

// A thin-walled rectangle from (x0, y0) to (x1, y1).
void DrawBox(int x0, int y0, int x1, int y1, OccupancyGrid* map) {
  for (int x = x0; x <= x1; ++x) map->at(x, y0) = map->at(x, y1) = kCellOccupied;
  for (int y = y0; y <= y1; ++y) map->at(x0, y) = map->at(x1, y) = kCellOccupied;
}

// One office at column x0 (free around it): walls with a door gap, a desk, a cupboard and
// an L-shaped shelf.
void DrawOffice(int x0, OccupancyGrid* map) {
  DrawBox(x0, 10, x0 + 80, 70, map);
  for (int x = x0 + 30; x < x0 + 48; ++x) map->at(x, 70) = kCellFree;       // the door
  DrawBox(x0 + 12, 20, x0 + 36, 32, map);                                   // desk
  DrawBox(x0 + 60, 44, x0 + 70, 62, map);                                   // cupboard
  for (int x = x0 + 50; x <= x0 + 66; ++x) map->at(x, 24) = kCellOccupied;  // shelf
  for (int y = 24; y <= 34; ++y) map->at(x0 + 50, y) = kCellOccupied;
}

OccupancyGrid Offices(const std::vector<int>& columns) {
  GridGeometry g;
  g.width = 230;
  g.height = 90;
  OccupancyGrid map(g, kCellFree);
  for (const int x0 : columns) DrawOffice(x0, &map);
  return map;
}

TEST_CASE("a room that fits two identical offices of the other map is rejected as ambiguous") {
  const OccupancyGrid a = Offices({10, 120});
  const OccupancyGrid b = Columns(a, 0, 100);  // the first office and the space around it
  const PaperMatcher matcher;
  const MergeResult r = matcher.Match(a, b);
  INFO(RejectReasonName(r.reason) << " " << r.detail);
  CHECK_FALSE(r.accepted);
  CHECK(r.reason == RejectReason::kAmbiguous);
  CHECK(r.detail.find("another transform") != std::string::npos);
  // Without the second half of the check, one of the two offices is taken.
  PaperMatcherOptions first_place;
  first_place.uniqueness.judge_other_hypotheses = false;
  CHECK(PaperMatcher(first_place).Match(a, b).accepted);
  // With one office in A, the same room merges.
  const MergeResult one = matcher.Match(Offices({10}), b);
  INFO(RejectReasonName(one.reason) << " " << one.detail);
  CHECK(one.accepted);
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
