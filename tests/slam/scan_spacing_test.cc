#include "slam/scan_spacing.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "slam/loop_closure.h"

namespace mrslam {
namespace slam {
namespace {

TEST_CASE("scan spacing is the median step over the most recent scans", "[slam][scan_spacing]") {
  ScanSpacing spacing(5);
  CHECK(spacing.Median() == 0.0);
  CHECK(spacing.RatioTo(0.3) == 1.0);
  for (const double step : {0.7, 0.6, 5.0, 0.8}) spacing.Add(step);
  CHECK(spacing.Median() == Approx(0.8));  // the long gap does not drag it
  spacing.Add(-1.0);
  spacing.Add(std::numeric_limits<double>::quiet_NaN());
  CHECK(spacing.steps().size() == 4);
  // The window keeps the newest five: 0.7 leaves, the median follows the slower scans.
  for (const double step : {0.1, 0.1}) spacing.Add(step);
  CHECK(spacing.steps() == std::vector<double>{0.6, 5.0, 0.8, 0.1, 0.1});
  CHECK(spacing.Median() == Approx(0.6));
  CHECK(spacing.RatioTo(0.3) == Approx(2.0));
  CHECK(spacing.RatioTo(1.0) == 1.0);  // never below the defaults' spacing

  ScanSpacing restored(5);
  restored.Restore(spacing.steps());
  CHECK(restored.steps() == spacing.steps());
  CHECK_THROWS_AS(ScanSpacing(0), std::invalid_argument);
}

TEST_CASE("the loop search scales with the scans' spacing ratio", "[slam][scan_spacing]") {
  LoopClosureOptions base;
  SECTION("at or below the defaults' spacing nothing changes") {
    for (const double ratio : {0.5, 1.0}) {
      const LoopClosureOptions same = LoopClosureForScanSpacing(base, ratio);
      CHECK(same.min_node_gap == base.min_node_gap);
      CHECK(same.linear_window == base.linear_window);
      CHECK(same.linear_growth_per_metre == 0.0);
    }
  }
  SECTION("three times sparser: a third of the node gap, three times the windows, growth on") {
    const LoopClosureOptions sparse = LoopClosureForScanSpacing(base, 3.0);
    CHECK(sparse.min_node_gap == 20);
    CHECK(sparse.linear_window == Approx(3.0 * base.linear_window));
    CHECK(sparse.angular_window == Approx(3.0 * base.angular_window));
    CHECK(sparse.linear_growth_per_metre == Approx(0.03));
    CHECK(sparse.angular_growth_per_metre == Approx(0.001));
    CHECK(sparse.search_radius == base.search_radius);
  }
  SECTION("a growth the options ask for is kept") {
    base.linear_growth_per_metre = 0.05;
    const LoopClosureOptions sparse = LoopClosureForScanSpacing(base, 3.0);
    CHECK(sparse.linear_growth_per_metre == 0.05);
    CHECK(sparse.angular_growth_per_metre == 0.0);
  }
  SECTION("a gap never falls below one node") {
    base.min_node_gap = 1;
    CHECK(LoopClosureForScanSpacing(base, 10.0).min_node_gap == 1);
  }
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
