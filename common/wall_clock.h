#ifndef MRSLAM_COMMON_WALL_CLOCK_H_
#define MRSLAM_COMMON_WALL_CLOCK_H_

#include <chrono>

namespace mrslam {

// Seconds on the monotonic clock, for timeouts and pacing. Never simulated time: a lockstep
// run's results must not depend on it.
inline double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace mrslam

#endif  // MRSLAM_COMMON_WALL_CLOCK_H_
