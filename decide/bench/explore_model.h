#ifndef MRSLAM_DECIDE_BENCH_EXPLORE_MODEL_H_
#define MRSLAM_DECIDE_BENCH_EXPLORE_MODEL_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "decide/decider.h"
#include "nav/navigator.h"

namespace mrslam::decide {

// A fast stand-in for the whole system, without LCM, SLAM or physics, to exercise navigation
// and decisions end to end: robots are kinematic discs with perfect poses on a known floor
// plan, each builds its own map by ray casting its laser into it, maps "merge" (become one
// group, all frames the world frame) once two robots' known areas overlap enough, and the
// real Navigator and Decider drive everything.
struct ExploreModelOptions {
  Policy policy = Policy::kPaper;
  double time_limit_s = 900.0;
  double tick_s = 0.1;  // control and laser period
  double decide_period_s = 1.0;
  double map_period_s = 1.0;  // how often the navigators get their maps
  int laser_beams = 181;      // over 240 degrees
  double laser_range_m = 5.6;
  double merge_overlap_m2 = 4.0;  // known area two maps must share before they merge
  uint64_t seed = 1;              // start-pose jitter (0: exact poses)
  double start_jitter_m = 0.05;
  // The free area coverage is measured against: where the robot's centre can go, plus what a
  // laser sees from there within this range (see ReachableFree in explore_model.cc).
  double reachable_rim_m = 1.5;
  nav::NavigatorOptions navigator;
  DeciderOptions decider;
  bool verbose = false;  // one line per decision round on stderr
};

struct ExploreModelRobot {
  std::string name;
  Rigid2 start;
};

struct ExploreModelResult {
  bool finished = false;  // the decider declared the end before the time limit
  std::string reason;
  double time_s = 0.0;      // when it ended (or the limit)
  double t90_s = -1.0;      // 90% of the reachable free area known (-1: never)
  double coverage = 0.0;    // at the end, of the reachable free area
  double distance_m = 0.0;  // summed over robots
  double overlap = 0.0;     // sum of per-robot coverage - 1 (Explore-Bench)
  int collisions = 0;       // ticks in which a robot's move was refused
  std::vector<double> robot_coverage;
};

// Runs one exploration of `floor_plan` (occupied = wall, anything else free).
ExploreModelResult RunExploreModel(const OccupancyGrid& floor_plan,
                                   const std::vector<ExploreModelRobot>& robots,
                                   const ExploreModelOptions& options);

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_BENCH_EXPLORE_MODEL_H_
