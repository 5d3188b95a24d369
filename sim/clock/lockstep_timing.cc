#include "sim/clock/lockstep_timing.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace mrslam::sim {
namespace {

// The nearest-rank q-quantile (0 < q <= 1), of a copy.
double Quantile(std::vector<float> values, double q) {
  if (values.empty()) return 0.0;
  const size_t n = values.size();
  const size_t rank = std::min(n - 1, static_cast<size_t>(std::max(1.0, std::ceil(q * n))) - 1);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

}  // namespace

void LockstepTiming::Open(int64_t tick, double wall_s) {
  if (closed_wall_s_ >= 0.0) owner_s_ += std::max(0.0, wall_s - closed_wall_s_);
  open_tick_ = tick;
  open_wall_s_ = wall_s;
  last_acker_.clear();
}

void LockstepTiming::Ack(const std::string& name, int64_t tick, double wall_s) {
  if (tick != open_tick_ || open_tick_ < 0) return;
  Samples& s = samples_[name];
  if (s.timed_tick == tick) return;
  s.timed_tick = tick;
  s.latency_ms.push_back(static_cast<float>(std::max(0.0, wall_s - open_wall_s_) * 1e3));
  last_acker_ = name;  // acks are handled in the order they arrive
}

void LockstepTiming::Close(double wall_s) {
  if (open_tick_ < 0) return;
  ++ticks_;
  wait_s_ += std::max(0.0, wall_s - open_wall_s_);
  if (!last_acker_.empty()) ++samples_[last_acker_].last_count;
  closed_wall_s_ = wall_s;
}

LockstepTimingSummary LockstepTiming::Summary() const {
  LockstepTimingSummary summary;
  summary.ticks = ticks_;
  summary.wait_s = wait_s_;
  summary.owner_s = owner_s_;
  for (const auto& [name, s] : samples_) {
    ParticipantTiming p;
    p.name = name;
    p.acks = static_cast<int64_t>(s.latency_ms.size());
    p.median_ms = Quantile(s.latency_ms, 0.5);
    p.p95_ms = Quantile(s.latency_ms, 0.95);
    for (const float ms : s.latency_ms) p.total_s += ms * 1e-3;
    p.last_share = ticks_ > 0 ? static_cast<double>(s.last_count) / ticks_ : 0.0;
    summary.participants.push_back(p);
  }
  return summary;
}

}  // namespace mrslam::sim
