// The offline SLAM on the first 120 scans of the Intel lab's corrected log (the shared data,
// never committed; skipped without it), with the default odometry drift.
#include <catch2/catch.hpp>

#include "datasets/carmen_log.h"
#include "datasets/offline_slam.h"
#include "tests/data_dir.h"

namespace mrslam {
namespace datasets {
namespace {

constexpr char kIntel[] = "logs/intel-corrected.log.gz";

std::vector<LogScan> FirstScans(const CarmenLog& log, size_t count) {
  return std::vector<LogScan>(log.scans.begin(),
                              log.scans.begin() + std::min(count, log.scans.size()));
}

TEST_CASE("real log: the Intel log reads as 910 scans of 180 beams with a no-return value") {
  if (testing::SkipWithoutData(kIntel)) return;
  const CarmenLog log = ReadCarmenLog(testing::DataFile(kIntel));
  CHECK(log.scans.size() == 910);
  CHECK(log.scans.front().scan.ranges.size() == 180);
  CHECK(log.no_return_range == Approx(81.83));
  CHECK_FALSE(log.has_real_odometry);
  // Its timestamps go back four times (lines 296, 602, 628, ...): times from the order.
  CHECK(log.times_from_order);
}

TEST_CASE("real log: the SLAM on Intel's first 120 scans keeps RPE and walls in bounds") {
  if (testing::SkipWithoutData(kIntel)) return;
  const CarmenLog log = ReadCarmenLog(testing::DataFile(kIntel));
  const OfflineSlamOptions options;  // default drift: 3 %, 3 %, 5 %, seed 1
  const OfflineSlamRun run = RunOfflineSlam(FirstScans(log, 120), log.has_real_odometry, options);
  const OfflineSlamFigures f = EvaluateOfflineSlam(run, options);
  INFO("ATE " << f.ate.rmse << " m, RPE 1 m " << f.rpe_1m.translation << " m " << f.rpe_1m.rotation
              << " rad, RPE 10 m " << f.rpe_10m_percent << " %, walls " << f.wall_agreement);
  CHECK(f.scans == 120);
  REQUIRE(f.rpe_1m.pairs > 50);
  CHECK(f.rpe_1m.translation < 0.05);
  CHECK(f.rpe_10m_percent < 1.0);
  // Measured 0.50 at 61a785a+1: no loop closes within these 120 scans (the whole log, with
  // its closures, reaches 0.96), so the bound guards against a regression, not the target.
  CHECK(f.wall_agreement > 0.4);
}

}  // namespace
}  // namespace datasets
}  // namespace mrslam
