#include "merge/cylindrical_descriptor.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "merge/classified_grid.h"
#include "merge/corner_detector.h"
#include "test_maps.h"

namespace mrslam {
namespace merge {
namespace {

using testing::LoadTestMap;
using testing::Turn;
using testing::Window;

// Best similarity of a descriptor against a set, over +-1 sector as the matcher searches.
double BestSimilarity(const CylindricalDescriptor& d, const Descriptor& x,
                      const std::vector<Descriptor>& set) {
  double best = 0.0;
  for (const Descriptor& y : set) {
    for (int k = -1; k <= 1; ++k) best = std::max(best, d.Similarity(x, d.RotateSectors(y, k)));
  }
  return best;
}

TEST_CASE("descriptor turning by whole sectors equals describing at the turned orientation") {
  if (testing::TestMapsMissing()) return;
  const ClassifiedGrid grid = ClassifyGrid(Window(LoadTestMap("gdc3_offices"), 0, 0, 300, 300));
  const CylindricalDescriptor descriptor{CylindricalDescriptorOptions()};
  const double sector = 2.0 * M_PI / kDescriptorSectors;
  const Descriptor base = descriptor.Describe(grid, 150, 150, 0.0);
  for (int k = -3; k <= 3; ++k) {
    const Descriptor turned = descriptor.Describe(grid, 150, 150, k * sector);
    CHECK(descriptor.Mismatches(descriptor.RotateSectors(base, k), turned) == 0);
  }
  CHECK(descriptor.Similarity(base, base) == 1.0);
}

TEST_CASE("descriptors of corners are invariant to rotating the map") {
  if (testing::TestMapsMissing()) return;
  const OccupancyGrid map = Window(LoadTestMap("gdc3_offices"), 150, 0, 360, 360);
  const CornerDetector detector{CornerDetectorOptions()};
  const CylindricalDescriptor descriptor{CylindricalDescriptorOptions()};
  const ClassifiedGrid original = ClassifyGrid(map);
  const std::vector<Corner> corners = detector.Detect(original);
  REQUIRE(corners.size() > 20);
  const std::vector<Descriptor> desc = descriptor.DescribeAll(original, corners);
  const double angle = GENERATE(90.0, 180.0, 33.0, -121.0);
  Rigid2 canvas_to_src;
  const OccupancyGrid turned = Turn(map, angle * M_PI / 180.0, 0.0, 0.0, &canvas_to_src);
  const ClassifiedGrid turned_grid = ClassifyGrid(turned);
  const std::vector<Corner> turned_corners = detector.Detect(turned_grid);
  const std::vector<Descriptor> turned_desc = descriptor.DescribeAll(turned_grid, turned_corners);
  // Each corner that reappears (within 2 cells) after the rotation keeps its descriptor.
  const Rigid2 src_to_canvas = canvas_to_src.inverse();
  int compared = 0, similar = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d p = src_to_canvas * Eigen::Vector2d(corners[i].x, corners[i].y);
    std::vector<Descriptor> near;
    for (size_t j = 0; j < turned_corners.size(); ++j) {
      if (std::hypot(turned_corners[j].x - p.x(), turned_corners[j].y - p.y()) <= 2.0) {
        near.push_back(turned_desc[j]);
      }
    }
    if (near.empty()) continue;
    ++compared;
    similar += BestSimilarity(descriptor, desc[i], near) > 0.7;
  }
  INFO("angle " << angle << ": " << similar << " of " << compared << " similar");
  REQUIRE(compared > 15);
  CHECK(similar >= 0.8 * compared);
}

TEST_CASE("descriptors of different places are not similar") {
  if (testing::TestMapsMissing()) return;
  const ClassifiedGrid grid = ClassifyGrid(LoadTestMap("gdc3_offices"));
  const CylindricalDescriptor descriptor{CylindricalDescriptorOptions()};
  // A corridor and a room are far apart in descriptor space.
  const Descriptor a = descriptor.Describe(grid, 300, 200, 0.0);
  const Descriptor b = descriptor.Describe(grid, 60, 360, 0.0);
  CHECK(descriptor.Similarity(a, b) < 0.9);
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
