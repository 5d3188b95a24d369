#include "sim/clock/lockstep_timing.h"

#include <catch2/catch.hpp>

namespace mrslam::sim {
namespace {

const ParticipantTiming& Named(const LockstepTimingSummary& s, const std::string& name) {
  for (const ParticipantTiming& p : s.participants) {
    if (p.name == name) return p;
  }
  FAIL("no participant " << name);
  return s.participants.front();
}

TEST_CASE("lockstep timing: splits wall time into waiting and the owner's own steps") {
  LockstepTiming timing;
  // Tick 0: slam acks after 30 ms, nav after 10 ms; closed at 30 ms.
  timing.Open(0, 1.000);
  timing.Ack("nav", 0, 1.010);
  timing.Ack("slam", 0, 1.030);
  timing.Close(1.030);
  // The owner steps for 5 ms. Tick 1: nav is last at 40 ms; a repeat and a stale ack are
  // not timed.
  timing.Open(1, 1.035);
  timing.Ack("slam", 1, 1.045);
  timing.Ack("slam", 1, 1.070);
  timing.Ack("slam", 0, 1.071);
  timing.Ack("nav", 1, 1.075);
  timing.Close(1.075);
  // Tick 2: slam last at 50 ms.
  timing.Open(2, 1.080);
  timing.Ack("nav", 2, 1.090);
  timing.Ack("slam", 2, 1.130);
  timing.Close(1.130);

  const LockstepTimingSummary s = timing.Summary();
  CHECK(s.ticks == 3);
  CHECK(s.wait_s == Approx(0.030 + 0.040 + 0.050));
  CHECK(s.owner_s == Approx(0.005 + 0.005));
  REQUIRE(s.participants.size() == 2);
  const ParticipantTiming& slam = Named(s, "slam");
  const ParticipantTiming& nav = Named(s, "nav");
  CHECK(slam.acks == 3);
  CHECK(nav.acks == 3);
  CHECK(slam.last_share == Approx(2.0 / 3.0));
  CHECK(nav.last_share == Approx(1.0 / 3.0));
  CHECK(slam.median_ms == Approx(30.0).margin(1e-3));
  CHECK(slam.p95_ms == Approx(50.0).margin(1e-3));
  CHECK(nav.median_ms == Approx(10.0).margin(1e-3));
  CHECK(slam.total_s == Approx(0.030 + 0.010 + 0.050).margin(1e-6));
}

TEST_CASE("lockstep timing: nothing is timed before a tick opens") {
  LockstepTiming timing;
  timing.Ack("slam", 0, 1.0);
  timing.Close(1.0);
  const LockstepTimingSummary s = timing.Summary();
  CHECK(s.ticks == 0);
  CHECK(s.participants.empty());
  CHECK(s.wait_s == 0.0);
}

}  // namespace
}  // namespace mrslam::sim
