#include "datasets/drifting_odometry.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

namespace mrslam {
namespace datasets {
namespace {

// A square loop of 1 m legs with a quarter turn at each corner, as log scans.
std::vector<LogScan> SquareLoop() {
  std::vector<LogScan> scans;
  Rigid2 pose(3.0, -2.0, 0.4);
  for (int i = 0; i < 16; ++i) {
    LogScan s;
    s.line = i + 1;
    s.time = i;
    s.reference_pose = pose;
    s.odometry_pose = pose;
    scans.push_back(s);
    pose = pose * Rigid2(1.0, 0.0, i % 4 == 3 ? M_PI / 2 : 0.0);
  }
  return scans;
}

double PathLength(const std::vector<Rigid2>& poses) {
  double length = 0.0;
  for (size_t i = 1; i < poses.size(); ++i) {
    length += (poses[i].translation() - poses[i - 1].translation()).norm();
  }
  return length;
}

TEST_CASE("without noise the odometry is the reference trajectory") {
  DriftingOdometryOptions options;
  options.noise.noise = false;
  const std::vector<LogScan> scans = SquareLoop();
  const std::vector<Rigid2> odometry = MakeOdometry(scans, false, options);
  REQUIRE(odometry.size() == scans.size());
  for (size_t i = 0; i < scans.size(); ++i) {
    CHECK(odometry[i].x() == Approx(scans[i].reference_pose.x()).margin(1e-12));
    CHECK(odometry[i].y() == Approx(scans[i].reference_pose.y()).margin(1e-12));
    CHECK(NormalizeAngle(odometry[i].angle() - scans[i].reference_pose.angle()) ==
          Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("noisy odometry drifts by the seeded bias, the same for the same seed") {
  DriftingOdometryOptions options;
  options.seed = 7;
  const std::vector<LogScan> scans = SquareLoop();
  const std::vector<Rigid2> a = MakeOdometry(scans, false, options);
  const std::vector<Rigid2> b = MakeOdometry(scans, false, options);
  options.seed = 8;
  const std::vector<Rigid2> c = MakeOdometry(scans, false, options);
  REQUIRE(a.size() == scans.size());
  CHECK(a.back().x() == b.back().x());
  CHECK(a.back().y() == b.back().y());
  CHECK(a.back().x() != c.back().x());
  // Stage's model scales each body-frame step by (1 + bias): the path length is off by the
  // x bias (at most 3 %), and the loop no longer closes.
  const double length = PathLength(a);
  CHECK(std::abs(length / 15.0 - 1.0) <= 0.03);
  CHECK(std::abs(length / 15.0 - 1.0) > 0.0);
  CHECK((a.back().translation() - a.front().translation()).norm() > 1e-3);
  CHECK(a.front().x() == scans.front().reference_pose.x());
}

TEST_CASE("a log's real odometry is used as it is") {
  std::vector<LogScan> scans = SquareLoop();
  for (LogScan& s : scans) s.odometry_pose = Rigid2(s.time, 5.0, 0.1);
  const std::vector<Rigid2> odometry = MakeOdometry(scans, true, DriftingOdometryOptions());
  REQUIRE(odometry.size() == scans.size());
  CHECK(odometry[3].x() == 3.0);
  CHECK(odometry[3].y() == 5.0);
}

}  // namespace
}  // namespace datasets
}  // namespace mrslam
