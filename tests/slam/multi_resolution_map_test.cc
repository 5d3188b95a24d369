#include "slam/multi_resolution_map.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

namespace mrslam {
namespace slam {
namespace {

TEST_CASE("each level has half the resolution of the one below", "[slam][map]") {
  MultiResolutionMapOptions options;
  options.resolution = 0.03;
  options.num_levels = 4;
  MultiResolutionMap map(options);
  REQUIRE(map.num_levels() == 4);
  for (int k = 0; k < 4; ++k) CHECK(map.level(k).resolution() == Approx(0.03 * std::pow(2, k)));
}

TEST_CASE("a beam frees the cells it crosses and marks its endpoint on every level",
          "[slam][map]") {
  MultiResolutionMap map(MultiResolutionMapOptions{});
  map.InsertScan({0.01, 0.01}, {{2.01, 0.01}}, {});
  for (int k = 0; k < map.num_levels(); ++k) {
    const LogOddsGrid& level = map.level(k);
    const double inv = 1.0 / level.resolution();
    const int end = static_cast<int>(std::floor(2.01 * inv));
    CHECK(level.LogOdds(end, 0) > 0.0);
    for (int x = 0; x < end; ++x) CHECK(level.LogOdds(x, 0) < 0.0);
    CHECK_FALSE(level.Known(end + 1, 0));
    CHECK_FALSE(level.Known(0, 2));
  }
}

TEST_CASE("a beam without a return clears free space and marks no endpoint", "[slam][map]") {
  MultiResolutionMap map(MultiResolutionMapOptions{});
  // The caller cuts no-return beams at the clearing distance (SlamProcessor does).
  map.InsertScan({0.01, 0.01}, {}, {{0.01, 3.01}});
  const OccupancyGrid grid = map.ToOccupancyGrid();
  const CellCounts counts = CountCells(grid);
  CHECK(counts.occupied == 0);
  const LogOddsGrid& fine = map.level(0);
  CHECK(fine.LogOdds(0, 60) < 0.0);  // the end cell is free, not occupied
  CHECK(fine.LogOdds(0, 30) < 0.0);
  CHECK_FALSE(fine.Known(0, 61));
  CHECK(counts.free == 61);
}

TEST_CASE("the map grows to hold beams in every direction and keeps old cells", "[slam][map]") {
  MultiResolutionMapOptions options;
  options.growth_margin_m = 0.5;
  MultiResolutionMap map(options);
  map.InsertScan({0.0, 0.0}, {{1.0, 0.0}}, {});
  const int before = map.level(0).width();
  map.InsertScan({30.0, -20.0}, {{31.0, -20.0}}, {});
  map.InsertScan({-25.0, 40.0}, {{-26.0, 40.0}}, {});
  CHECK(map.level(0).width() > before);
  for (int k = 0; k < map.num_levels(); ++k) {
    const LogOddsGrid& level = map.level(k);
    const double inv = 1.0 / level.resolution();
    CHECK(level.LogOdds(static_cast<int>(std::floor(1.0 * inv)), 0) > 0.0);
    CHECK(level.LogOdds(static_cast<int>(std::floor(31.0 * inv)),
                        static_cast<int>(std::floor(-20.0 * inv))) > 0.0);
    CHECK(level.LogOdds(static_cast<int>(std::floor(-26.0 * inv)),
                        static_cast<int>(std::floor(40.0 * inv))) > 0.0);
  }
  CHECK(CountCells(map.ToOccupancyGrid()).occupied == 3);
}

TEST_CASE("a map sized for its scans first is the map grown scan by scan", "[slam][map]") {
  MultiResolutionMapOptions options;
  options.growth_margin_m = 0.5;
  struct Scan {
    Eigen::Vector2d origin;
    std::vector<Eigen::Vector2d> hits, free_ends;
  };
  const std::vector<Scan> scans = {{{0.0, 0.0}, {{1.0, 0.2}, {0.5, -2.0}}, {{0.0, 3.0}}},
                                   {{30.0, -20.0}, {{31.0, -20.0}}, {}},
                                   {{-25.0, 40.0}, {{-26.0, 40.0}}, {{-25.0, 45.0}}},
                                   {{2.0, 1.0}, {{2.5, 1.5}}, {}}};
  MultiResolutionMap grown(options);
  std::vector<MultiResolutionMap::ScanBounds> bounds;
  for (const Scan& scan : scans) {
    grown.InsertScan(scan.origin, scan.hits, scan.free_ends);
    bounds.push_back(MultiResolutionMap::BoundsOf(scan.origin, scan.hits, scan.free_ends));
  }
  // Reused after other contents, as a rebuild reuses the map it replaces.
  MultiResolutionMap sized(options);
  sized.InsertScan({100.0, 100.0}, {{101.0, 100.0}}, {});
  sized.ResetFor(bounds);
  CHECK(sized.empty());
  for (const Scan& scan : scans) sized.InsertScan(scan.origin, scan.hits, scan.free_ends);
  for (int k = 0; k < grown.num_levels(); ++k) {
    const LogOddsGrid& a = grown.level(k);
    const LogOddsGrid& b = sized.level(k);
    REQUIRE(a.min_x() == b.min_x());
    REQUIRE(a.min_y() == b.min_y());
    REQUIRE(a.width() == b.width());
    REQUIRE(a.height() == b.height());
    int differing = 0;
    for (int y = a.min_y(); y < a.min_y() + a.height(); ++y) {
      for (int x = a.min_x(); x < a.min_x() + a.width(); ++x) {
        double value_a = 0, du_a = 0, dv_a = 0, value_b = 0, du_b = 0, dv_b = 0;
        a.Interpolate(x, y, &value_a, &du_a, &dv_a);
        b.Interpolate(x, y, &value_b, &du_b, &dv_b);
        if (a.LogOdds(x, y) != b.LogOdds(x, y) || a.Known(x, y) != b.Known(x, y) ||
            value_a != value_b) {
          ++differing;
        }
      }
    }
    CHECK(differing == 0);
  }
  CHECK(CountCells(sized.ToOccupancyGrid()).occupied ==
        CountCells(grown.ToOccupancyGrid()).occupied);
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
