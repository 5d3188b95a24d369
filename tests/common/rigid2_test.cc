#include "common/rigid2.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

namespace mrslam {
namespace {

TEST_CASE("rigid2: a point transform gives Rigid2's points to the bit", "[common][rigid2]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-40.0, 40.0), angle(-4.0, 4.0);
  for (int transform = 0; transform < 50; ++transform) {
    const double x = coordinate(rng);
    const double y = coordinate(rng);
    const Rigid2 pose(x, y, angle(rng));
    const PointTransform to_parent(pose);
    for (int point = 0; point < 20; ++point) {
      const double px = coordinate(rng);
      const Eigen::Vector2d p(px, coordinate(rng));
      const Eigen::Vector2d expected = pose * p;
      const Eigen::Vector2d got = to_parent(p);
      CHECK(got.x() == expected.x());
      CHECK(got.y() == expected.y());
    }
  }
  // A quarter turn and a shift, against the numbers.
  const Eigen::Vector2d q = PointTransform(Rigid2(1.0, 2.0, M_PI / 2.0))(Eigen::Vector2d(3.0, 0.0));
  CHECK(q.x() == Approx(1.0).margin(1e-12));
  CHECK(q.y() == Approx(5.0).margin(1e-12));
}

}  // namespace
}  // namespace mrslam
