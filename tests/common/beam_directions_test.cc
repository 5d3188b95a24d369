#include "common/beam_directions.h"

#include <catch2/catch.hpp>
#include <cmath>

namespace mrslam {
namespace {

TEST_CASE("beam directions follow the scan's angles and are recomputed when they change",
          "[common]") {
  BeamDirections directions;
  directions.Update(5, -1.0f, 0.5f);
  for (size_t i = 0; i < 5; ++i) {
    const double angle = -1.0 + 0.5 * static_cast<double>(i);
    CHECK(directions.Cos(i) == Approx(std::cos(angle)));
    CHECK(directions.Sin(i) == Approx(std::sin(angle)));
  }
  directions.Update(3, 0.25f, 0.5f);  // another laser: other angles, fewer beams
  CHECK(directions.Cos(2) == Approx(std::cos(1.25)));
  CHECK(directions.Sin(0) == Approx(std::sin(0.25)));
}

}  // namespace
}  // namespace mrslam
