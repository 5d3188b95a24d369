#include "slam/scan_line_smoother.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "tests/slam/synthetic_world.h"

namespace mrslam {
namespace slam {
namespace {

// The synthetic world's noise is one standard deviation at every range.
constexpr double kNoise = 0.02;

ScanLineSmootherOptions ConstantNoiseOptions() {
  ScanLineSmootherOptions options;
  options.range_noise_constant = kNoise;
  options.range_noise_fraction = 0.0;
  return options;
}

Eigen::Vector2d WorldPoint(const LaserScan& scan, const Rigid2& pose, size_t beam, float range) {
  const double angle = scan.angle_min + static_cast<double>(beam) * scan.angle_increment;
  return pose * Eigen::Vector2d(range * std::cos(angle), range * std::sin(angle));
}

TEST_CASE("line smoothing moves wall returns onto their walls, and only along their beams",
          "[slam][line_smoother]") {
  const testing::SegmentWorld world = testing::MakeRoomWithFurniture();
  ScanLineSmoother smoother(ConstantNoiseOptions());
  std::mt19937_64 rng(11);
  for (const Rigid2& pose :
       {Rigid2(2.0, 3.0, 0.3), Rigid2(5.5, 1.5, 2.0), Rigid2(1.2, 4.6, -1.0)}) {
    INFO("pose " << pose.x() << ", " << pose.y() << ", " << pose.angle());
    LaserScan scan = world.Scan(pose, 0.0, kNoise, &rng);
    const std::vector<float> raw = scan.ranges;
    std::vector<float> out;
    const ScanLineSmootherStats stats = smoother.Smooth(scan, {}, &out);
    scan.ranges.swap(out);
    CHECK(stats.segments >= 3);
    double raw_sum = 0.0, smoothed_sum = 0.0, smoothed_max = 0.0;
    int smoothed = 0, returns = 0;
    for (size_t i = 0; i < raw.size(); ++i) {
      if (!(raw[i] < scan.range_max)) {
        CHECK(scan.ranges[i] == raw[i]);  // beams without a return are left alone
        continue;
      }
      ++returns;
      if (scan.ranges[i] == raw[i]) continue;
      ++smoothed;
      raw_sum += world.DistanceToNearestWall(WorldPoint(scan, pose, i, raw[i]));
      const double d = world.DistanceToNearestWall(WorldPoint(scan, pose, i, scan.ranges[i]));
      smoothed_sum += d;
      smoothed_max = std::max(smoothed_max, d);
    }
    CHECK(stats.smoothed_beams == smoothed);
    // Most returns lie on walls long enough to smooth.
    CHECK(smoothed > returns / 2);
    // A line averages many returns: far less than the raw noise is left.
    CHECK(smoothed_sum / smoothed < 0.3 * raw_sum / smoothed);
    // No line was fitted across a corner or a gap: that would move some returns well off
    // every wall.
    CHECK(smoothed_max < 2.0 * kNoise);
  }
}

TEST_CASE("line smoothing leaves exact scans all but exact, corners included",
          "[slam][line_smoother]") {
  const testing::SegmentWorld world = testing::MakeRoomWithFurniture();
  ScanLineSmootherOptions options = ConstantNoiseOptions();
  options.range_noise_constant = 0.005;
  ScanLineSmoother smoother(options);
  const Rigid2 pose(3.0, 2.0, 0.0);
  LaserScan scan = world.Scan(pose, 0.0);
  const std::vector<float> exact = scan.ranges;
  std::vector<float> smoothed;
  smoother.Smooth(scan, {}, &smoothed);
  scan.ranges.swap(smoothed);
  int returns = 0, exact_within_mm = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    if (!(exact[i] < scan.range_max)) continue;
    INFO("beam " << i);
    ++returns;
    // A line may take in a corner's last returns only as far as the noise it is told of.
    CHECK(std::abs(scan.ranges[i] - exact[i]) < options.range_noise_constant);
    if (std::abs(scan.ranges[i] - exact[i]) < 0.001) ++exact_within_mm;
  }
  CHECK(exact_within_mm > 0.95 * returns);
}

TEST_CASE("line smoothing skips beams it is told to skip, and bad input", "[slam][line_smoother]") {
  const testing::SegmentWorld world = testing::MakeRoomWithFurniture();
  std::mt19937_64 rng(3);
  LaserScan scan = world.Scan(Rigid2(2.0, 3.0, 0.3), 0.0, kNoise, &rng);
  const std::vector<float> raw = scan.ranges;
  std::vector<char> skip(scan.ranges.size(), 0);
  for (size_t i = 100; i < 300; ++i) skip[i] = 1;
  scan.ranges[5] = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> smoothed;
  ScanLineSmoother smoother(ConstantNoiseOptions());
  CHECK(smoother.Smooth(scan, skip, &smoothed).smoothed_beams > 100);
  for (size_t i = 100; i < 300; ++i) CHECK(smoothed[i] == raw[i]);
  CHECK(std::isnan(smoothed[5]));
  scan.ranges = raw;

  // Disabled, or skip flags that do not fit the scan: the raw ranges.
  ScanLineSmootherOptions off = ConstantNoiseOptions();
  off.enabled = false;
  std::vector<float> ranges;
  CHECK(ScanLineSmoother(off).Smooth(scan, {}, &ranges).smoothed_beams == 0);
  CHECK(ranges == raw);
  const std::vector<char> short_flags(10, 0);
  CHECK(smoother.Smooth(scan, short_flags, &ranges).smoothed_beams == 0);
  CHECK(ranges == raw);
}

TEST_CASE("the line smoother reports each wall piece's line and its information",
          "[slam][line_smoother]") {
  const testing::SegmentWorld world = testing::MakeRoomWithFurniture();
  ScanLineSmootherOptions options;
  options.range_noise_constant = 0.02;  // the synthetic noise, at every range
  options.range_noise_fraction = 0.0;
  ScanLineSmoother smoother(options);
  std::mt19937_64 rng(3);
  const Rigid2 pose(2.0, 3.0, 0.3);
  const LaserScan scan = world.Scan(pose, 0.0, 0.02, &rng);
  std::vector<float> ranges;
  const ScanLineSmootherStats stats = smoother.Smooth(scan, {}, &ranges);
  REQUIRE(stats.segments >= 3);
  REQUIRE(static_cast<int>(smoother.segments().size()) == stats.segments);
  for (const LineSegment& segment : smoother.segments()) {
    CHECK(segment.c > 0.0);
    CHECK(segment.points >= options.min_points);
    CHECK(segment.information.determinant() > 0.0);
    CHECK(segment.information(0, 0) > 0.0);
    // The fitted line lies on a true wall. Its ends are less sure than its middle: a few
    // returns on a piece's ends may be round a corner (the smoother leaves them raw).
    const Eigen::Vector2d normal(std::cos(segment.phi), std::sin(segment.phi));
    for (const double t : {0.0, 0.5, 1.0}) {
      const Eigen::Vector2d p = segment.first + t * (segment.last - segment.first);
      const Eigen::Vector2d foot = p - normal * (normal.dot(p) - segment.c);
      INFO("piece of " << segment.points << " returns, at " << t << " of its length");
      CHECK(world.DistanceToNearestWall(pose * foot) < (t == 0.5 ? 0.02 : 0.05));
    }
  }
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
