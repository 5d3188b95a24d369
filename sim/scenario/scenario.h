#ifndef MRSLAM_SIM_SCENARIO_SCENARIO_H_
#define MRSLAM_SIM_SCENARIO_SCENARIO_H_

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "sim/scenario/faults.h"

namespace mrslam::sim {

// Every scenario parameter with its default. Sections mirror the YAML file's.
struct LaserSection {
  double fov_deg = 240.0;
  int beams = 683;
  double range_min = 0.02;  // m
  double range_max = 5.6;   // m
  double rate_hz = 10.0;
  bool noise = true;
  double noise_sigma = 0.01;         // m, constant part of the range noise
  double noise_proportional = 0.01;  // fraction of the range
};

struct RobotSection {
  double radius = 0.177;           // m (Kobuki)
  double max_linear = 0.7;         // m/s
  double max_angular = 3.14;       // rad/s
  double max_linear_accel = 1.0;   // m/s^2
  double max_angular_accel = 6.0;  // rad/s^2
};

// Stage's odom_error: the fraction of x, y and angle motion that may be wrong.
struct OdometryNoiseSection {
  bool enabled = true;
  double x = 0.03;
  double y = 0.03;
  double theta = 0.05;
  double rate_hz = 50.0;
};

struct SimSection {
  double physics_hz = 100.0;
  double tick_period = 0.1;           // s of simulation time per lockstep tick
  double participant_timeout = 10.0;  // wall s before a silent participant is dropped
  double startup_timeout = 30.0;      // wall s to wait for the expected participants
  double command_timeout = 0.5;       // s of simulation time
  bool unknown_is_wall = true;        // floor plans: treat unknown (mid grey) cells as walls
};

struct ScenarioRobot {
  std::string name;
  Rigid2 start;
  double start_delay = 0.0;            // s of simulation time
  std::vector<Eigen::Vector2d> route;  // scripted waypoints (benchmarks only)
  bool far_apart_start = false;        // `pose: far_apart`: start chosen by FarApartStarts
  // A log robot replays a stretch of a real laser log (mrslam-logplay) instead of being
  // simulated; its start pose is the log's reference pose at the stretch's first scan.
  std::string log_path;   // resolved; empty for a simulated robot
  double log_from = 0.0;  // s of the log
  double log_to = -1.0;   // s of the log; < 0: to the log's end
  bool is_log() const { return !log_path.empty(); }
};

struct Scenario {
  std::string path;  // the YAML file it came from
  std::string name;
  std::string floor_plan_path;
  OccupancyGrid floor_plan;  // occupied = wall; row 0 is the image's bottom row
  std::vector<ScenarioRobot> robots;
  double time_limit = 900.0;  // s of simulation time
  uint64_t seed = 1;
  LaserSection laser;
  RobotSection robot;
  OdometryNoiseSection odometry_noise;
  SimSection sim;
  // Sections that other processes own and validate themselves.
  YAML::Node slam, merge, nav, decide, faults, render, launcher, logplay;
  // faults: and launcher: read by ParseFaults (sim/scenario/faults.h), so that every process
  // refuses a bad fault schedule the same way.
  FaultOptions fault_options;

  // Every robot is a log robot: the run replays logs (no floor plan needed, no simulator).
  bool log_robots() const { return !robots.empty() && robots.front().is_log(); }
};

// The folder of the real maps and logs: $MRSLAM_DATA_DIR, else the build's default (the
// source tree's ../shared). A scenario's `log: data:logs/X` is read from DataDirectory()/logs/X.
std::string DataDirectory();

// Reads and validates a scenario. Throws InputError with "FILE: key 'K': expected ..." for a
// missing key, wrong type, unknown key, duplicate or malformed robot name, a start pose inside
// a wall or outside the map, or an unreadable floor plan.
Scenario LoadScenario(const std::string& path);

// Whether a disc of `radius` at `position` lies in free space of the floor plan. Returns an
// empty string when it does, else the reason.
std::string CheckStartPosition(const OccupancyGrid& floor_plan, const Eigen::Vector2d& position,
                               double radius, bool unknown_is_wall);

}  // namespace mrslam::sim

#endif  // MRSLAM_SIM_SCENARIO_SCENARIO_H_
