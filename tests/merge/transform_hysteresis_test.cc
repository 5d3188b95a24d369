#include "merge/transform_hysteresis.h"

#include <catch2/catch.hpp>

namespace mrslam {
namespace merge {
namespace {

TEST_CASE("hysteresis holds the first accepted transform and ignores rejected ones") {
  TransformHysteresis h;
  CHECK_FALSE(h.has_transform());
  CHECK_FALSE(h.Update(false, Rigid2(1, 2, 0.1), 0.95));
  CHECK_FALSE(h.has_transform());
  CHECK(h.Update(true, Rigid2(1, 2, 0.1), 0.95));
  CHECK(h.has_transform());
  CHECK(h.transform().x() == Approx(1.0));
  // Small jitter of the same transform does not move it.
  CHECK_FALSE(h.Update(true, Rigid2(1.05, 2.02, 0.11), 0.97));
  CHECK(h.transform().x() == Approx(1.0));
  CHECK(h.score() == Approx(0.97));
  CHECK(h.changes() == 1);
}

TEST_CASE("hysteresis replaces a transform only on a consistently better estimate") {
  TransformHysteresisOptions options;
  options.confirmations_to_replace = 3;
  TransformHysteresis h(options);
  h.Update(true, Rigid2(0, 0, 0), 0.92);
  const Rigid2 other(3.0, -1.0, 0.5);
  SECTION("a single different estimate does not move it") {
    CHECK_FALSE(h.Update(true, other, 0.99));
    CHECK(h.transform().x() == Approx(0.0));
  }
  SECTION("different but not better estimates never move it") {
    for (int i = 0; i < 10; ++i) CHECK_FALSE(h.Update(true, other, 0.92));
    CHECK(h.transform().x() == Approx(0.0));
  }
  SECTION("a streak broken by a rejected estimate starts again") {
    h.Update(true, other, 0.99);
    h.Update(true, other, 0.99);
    h.Update(false, other, 0.0);
    CHECK_FALSE(h.Update(true, other, 0.99));
    CHECK(h.transform().x() == Approx(0.0));
  }
  SECTION("a streak broken by yet another transform starts again") {
    h.Update(true, other, 0.99);
    h.Update(true, Rigid2(-5, 5, 1.0), 0.99);
    CHECK_FALSE(h.Update(true, other, 0.99));
  }
  SECTION("three agreeing better estimates replace it") {
    CHECK_FALSE(h.Update(true, other, 0.97));
    CHECK_FALSE(h.Update(true, Rigid2(3.05, -1.0, 0.5), 0.98));
    CHECK(h.Update(true, other, 0.97));
    CHECK(h.transform().x() == Approx(3.05));  // the best of the streak
    CHECK(h.changes() == 2);
  }
}

TEST_CASE("hysteresis: a first transform needs the configured number of agreeing estimates") {
  TransformHysteresisOptions options;
  options.confirmations_to_accept = 2;
  TransformHysteresis h(options);
  const Rigid2 t(1.0, 2.0, 0.3);
  CHECK_FALSE(h.Update(true, t, 0.95));
  CHECK_FALSE(h.has_transform());
  SECTION("a rejected estimate in between starts over") {
    h.Update(false, t, 0.0);
    CHECK_FALSE(h.Update(true, t, 0.95));
    CHECK(h.Update(true, Rigid2(1.05, 2.0, 0.3), 0.95));
  }
  SECTION("the second agreeing one is held") {
    CHECK(h.Update(true, Rigid2(1.05, 2.0, 0.3), 0.96));
    CHECK(h.has_transform());
    CHECK(h.Confirms(t));
    CHECK_FALSE(h.Confirms(Rigid2(3.0, 2.0, 0.3)));
  }
}

TEST_CASE("hysteresis: a revoked transform is forgotten, a replaced one held at once") {
  TransformHysteresis h;
  REQUIRE(h.Update(true, Rigid2(1.0, 0.0, 0.0), 0.95));
  SECTION("revoke") {
    h.Revoke();
    CHECK_FALSE(h.has_transform());
    CHECK(h.revocations() == 1);
    CHECK(h.Update(true, Rigid2(4.0, 0.0, 0.0), 0.91));  // starts over as a new pair
    CHECK(h.transform().x() == Approx(4.0));
  }
  SECTION("replace") {
    h.Replace(Rigid2(4.0, 0.0, 0.0), 0.91);
    CHECK(h.has_transform());
    CHECK(h.transform().x() == Approx(4.0));
    CHECK(h.revocations() == 1);
    CHECK(h.changes() == 2);
  }
}

TEST_CASE("hysteresis: a restored state continues a challenger's streak where it stopped") {
  TransformHysteresisOptions options;
  options.confirmations_to_replace = 3;
  TransformHysteresis original(options);
  REQUIRE(original.Update(true, Rigid2(1.0, 0.0, 0.0), 0.90));
  const Rigid2 challenger(3.0, 0.0, 0.0);
  CHECK_FALSE(original.Update(true, challenger, 0.95));
  CHECK_FALSE(original.Update(true, challenger, 0.95));

  TransformHysteresis restored(options);
  restored.Restore(original.state());
  CHECK(restored.transform().x() == 1.0);
  CHECK(restored.changes() == original.changes());
  // The third agreeing challenger replaces the held transform in both.
  CHECK(original.Update(true, challenger, 0.95));
  CHECK(restored.Update(true, challenger, 0.95));
  CHECK(restored.transform().x() == Approx(3.0));
  CHECK(restored.changes() == original.changes());
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
