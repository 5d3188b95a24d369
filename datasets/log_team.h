#ifndef MRSLAM_DATASETS_LOG_TEAM_H_
#define MRSLAM_DATASETS_LOG_TEAM_H_

#include <cstdint>
#include <string>
#include <vector>

#include "common/rigid2.h"
#include "datasets/carmen_log.h"
#include "sim/scenario/scenario.h"

namespace mrslam {
namespace datasets {

// One log robot of a scenario: its stretch of the log and what it is played as.
struct LogRobot {
  std::string name;
  std::vector<LogScan> scans;    // the stretch, in log order
  std::vector<Rigid2> odometry;  // per scan, in the odometry frame (identity at the first)
  double start_delay_s = 0.0;    // sim time of the stretch's first scan
};

// Reads the logs of a scenario whose robots are all log robots (each file once) and picks
// each robot's stretch and its drifting odometry (scenario odometry_noise, seeded from
// `seed` and the robot's index). Throws InputError "SCENARIO: key 'robots[i].log': ..." for
// an unreadable log or a stretch without scans.
std::vector<LogRobot> LoadLogTeam(const sim::Scenario& scenario, uint64_t seed);

// Fills in what the rest of the run reads from a scenario: each robot's start pose (the
// reference pose of its stretch's first scan) and, when the scenario has no floor plan,
// the reference map (every stretch's scans at their reference poses) as the floor plan.
void PlaceLogTeam(const std::vector<LogRobot>& team, sim::Scenario* scenario);

// LoadScenario, then LoadLogTeam and PlaceLogTeam for a team of log robots: the scenario as
// every process of a log run sees it.
sim::Scenario LoadScenarioWithLogs(const std::string& path);

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_LOG_TEAM_H_
