#ifndef MRSLAM_SIM_CLOCK_LOCKSTEP_TIMING_H_
#define MRSLAM_SIM_CLOCK_LOCKSTEP_TIMING_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mrslam::sim {

struct ParticipantTiming {
  std::string name;
  int64_t acks = 0;        // of open ticks, the first one per tick
  double median_ms = 0.0;  // from the tick's opening to its acknowledgement (wall)
  double p95_ms = 0.0;
  double total_s = 0.0;
  double last_share = 0.0;  // of the closed ticks, the share it was the last to acknowledge
};

struct LockstepTimingSummary {
  int64_t ticks = 0;     // closed ticks
  double wait_s = 0.0;   // wall time from each tick's opening to its last acknowledgement
  double owner_s = 0.0;  // wall time the owner spent between ticks (its step, its messages)
  std::vector<ParticipantTiming> participants;  // by name
};

// Where a lockstep run's wall time goes: per tick, the wait from its opening until every
// participant acknowledged it, and the clock owner's own time between ticks; per
// participant, how long its acknowledgements take and how often it held the tick up last.
// That names the process to make faster, where the CPU totals alone do not.
class LockstepTiming {
 public:
  void Open(int64_t tick, double wall_s);
  // Acks of other ticks than the open one, and repeats, are not timed.
  void Ack(const std::string& name, int64_t tick, double wall_s);
  // The open tick is complete.
  void Close(double wall_s);
  LockstepTimingSummary Summary() const;

 private:
  struct Samples {
    std::vector<float> latency_ms;
    int64_t last_count = 0;
    int64_t timed_tick = -1;
  };
  std::map<std::string, Samples> samples_;
  int64_t open_tick_ = -1;
  double open_wall_s_ = 0.0;
  double closed_wall_s_ = -1.0;
  std::string last_acker_;  // of the open tick's timed acks, the latest
  int64_t ticks_ = 0;
  double wait_s_ = 0.0;
  double owner_s_ = 0.0;
};

}  // namespace mrslam::sim

#endif  // MRSLAM_SIM_CLOCK_LOCKSTEP_TIMING_H_
