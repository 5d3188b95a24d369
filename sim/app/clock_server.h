#ifndef MRSLAM_SIM_APP_CLOCK_SERVER_H_
#define MRSLAM_SIM_APP_CLOCK_SERVER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "lcmio/node.h"
#include "sim/clock/lockstep_barrier.h"
#include "sim/clock/lockstep_timing.h"

namespace mrslam::sim {

struct ClockServerOptions {
  std::string owner = "sim";            // names the clock's owner in its messages
  double participant_timeout_s = 10.0;  // wall s before a silent participant is dropped
  double startup_timeout_s = 30.0;      // wall s to wait for the expected participants
  double realtime_factor = 0.0;         // 0: lockstep
  int64_t period_us = 100000;           // simulation time per tick
  std::vector<std::string> expect;      // participants to wait for before the first tick
};

// The run's clock on LCM, for whichever process owns it (mrslam-sim, mrslam-logplay): it
// keeps the participant list (LockstepBarrier) from HELLO/BYE and acks, and completes each
// tick by waiting for every acknowledgement (lockstep) or for the wall clock (realtime).
class ClockServer {
 public:
  ClockServer(const ClockServerOptions& options, lcmio::Node* node);

  // Waits (both modes) until every expected participant said hello, so that none misses
  // the start, or the startup timeout. Returns false when interrupted.
  bool WaitForExpected();
  // Publishes tick `tick` at `utime` after the owner has published that tick's sensor
  // messages, then waits for acks or the wall clock. Returns false when interrupted.
  bool CompleteTick(int64_t tick, int64_t utime);

  int64_t resent_ticks() const { return resent_ticks_; }
  const std::vector<std::string>& dropped() const { return dropped_; }
  // Lockstep mode: where the wall time went, per tick and per participant.
  const LockstepTiming& timing() const { return timing_; }

 private:
  void OnParticipant(const std::string& name, bool hello);
  void PublishTick(int64_t tick, int64_t utime, bool lockstep);
  bool AwaitAcks(int64_t tick, int64_t utime);
  bool PaceToWallClock(int64_t tick, int64_t utime);

  ClockServerOptions options_;
  lcmio::Node* node_;
  LockstepBarrier barrier_;
  LockstepTiming timing_;
  double wall_start_ = -1.0;
  int64_t resent_ticks_ = 0;
  std::vector<std::string> dropped_;
};

}  // namespace mrslam::sim

#endif  // MRSLAM_SIM_APP_CLOCK_SERVER_H_
