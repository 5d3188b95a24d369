#include "datasets/log_team.h"

#include <map>

#include "common/errors.h"
#include "datasets/drifting_odometry.h"
#include "datasets/reference_map.h"
#include "sim/world/random.h"

namespace mrslam {
namespace datasets {
namespace {

std::string RobotKey(const sim::Scenario& scenario, size_t index, const std::string& key) {
  return scenario.path + ": key 'robots[" + std::to_string(index) + "]." + key + "': ";
}

// The log's odometry (drifting, made from the reference motion unless the log has real
// odometry), moved into the odometry frame the simulator uses: identity at the first scan.
std::vector<Rigid2> OdometryOf(const std::vector<LogScan>& scans, bool has_real_odometry,
                               const sim::Scenario& scenario, uint64_t seed) {
  DriftingOdometryOptions options;
  options.noise.noise = scenario.odometry_noise.enabled;
  options.noise.error_x = scenario.odometry_noise.x;
  options.noise.error_y = scenario.odometry_noise.y;
  options.noise.error_angle = scenario.odometry_noise.theta;
  options.seed = seed;
  std::vector<Rigid2> odometry = MakeOdometry(scans, has_real_odometry, options);
  const Rigid2 first_inverse = odometry.front().inverse();
  for (Rigid2& pose : odometry) pose = first_inverse * pose;
  return odometry;
}

}  // namespace

std::vector<LogRobot> LoadLogTeam(const sim::Scenario& scenario, uint64_t seed) {
  std::map<std::string, CarmenLog> logs;
  std::vector<LogRobot> team;
  for (size_t i = 0; i < scenario.robots.size(); ++i) {
    const sim::ScenarioRobot& robot = scenario.robots[i];
    if (!robot.is_log()) throw InputError(RobotKey(scenario, i, "log") + "expected a log robot");
    auto log = logs.find(robot.log_path);
    if (log == logs.end()) {
      try {
        log = logs.emplace(robot.log_path, ReadCarmenLog(robot.log_path)).first;
      } catch (const InputError& e) {
        throw InputError(RobotKey(scenario, i, "log") + e.what());
      }
    }
    LogRobot played;
    played.name = robot.name;
    played.scans = SelectStretch(log->second, robot.log_from, robot.log_to);
    if (played.scans.size() < 2) {
      throw InputError(RobotKey(scenario, i, "from") + "a stretch of at least 2 scans; " +
                       robot.log_path + " has " + std::to_string(played.scans.size()) +
                       " between 'from' and 'to'");
    }
    // Each robot's own odometry bias, from the run's seed and the robot's index.
    played.odometry = OdometryOf(played.scans, log->second.has_real_odometry, scenario,
                                 sim::MixSeed(seed, 100 + i));
    played.start_delay_s = robot.start_delay;
    team.push_back(std::move(played));
  }
  return team;
}

void PlaceLogTeam(const std::vector<LogRobot>& team, sim::Scenario* scenario) {
  std::vector<slam::LaserScan> scans;
  std::vector<Rigid2> poses;
  for (size_t i = 0; i < team.size() && i < scenario->robots.size(); ++i) {
    scenario->robots[i].start = team[i].scans.front().reference_pose;
    for (const LogScan& s : team[i].scans) {
      scans.push_back(s.scan);
      poses.push_back(s.reference_pose);
    }
  }
  if (scenario->floor_plan.empty()) {
    scenario->floor_plan = BuildReferenceMap(scans, poses);
    // The reference map is only what the robots saw: its unknown cells are not walls.
    scenario->sim.unknown_is_wall = false;
  }
}

sim::Scenario LoadScenarioWithLogs(const std::string& path) {
  sim::Scenario scenario = sim::LoadScenario(path);
  if (scenario.log_robots()) PlaceLogTeam(LoadLogTeam(scenario, scenario.seed), &scenario);
  return scenario;
}

}  // namespace datasets
}  // namespace mrslam
