#include "sim/scenario/scenario.h"

#include <cmath>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "common/data_directory.h"
#include "common/errors.h"
#include "common/map_image.h"
#include "common/options_section.h"
#include "sim/scenario/floor_plan_preparation.h"

namespace mrslam::sim {
namespace {

namespace fs = std::filesystem;

void ReadLaser(Section s, LaserSection* laser) {
  s.Optional("fov_deg", &laser->fov_deg, "a number of degrees");
  s.Optional("beams", &laser->beams, "an integer");
  s.Optional("range_min", &laser->range_min, "a number of metres");
  s.Optional("range_max", &laser->range_max, "a number of metres");
  s.Optional("rate_hz", &laser->rate_hz, "a number of Hz");
  s.Optional("noise", &laser->noise, "true or false");
  s.Optional("noise_sigma", &laser->noise_sigma, "a number of metres");
  s.Optional("noise_proportional", &laser->noise_proportional, "a fraction of the range");
  s.RejectUnknownKeys();
  if (!(laser->fov_deg > 0.0 && laser->fov_deg <= 360.0))
    s.Fail(s.Key("fov_deg"), "0 < fov <= 360");
  if (laser->beams < 2 || laser->beams > 100000)
    s.Fail(s.Key("beams"), "an integer in [2, 100000]");
  CheckNonNegative(s, "range_min", laser->range_min);
  CheckPositive(s, "range_max", laser->range_max);
  if (laser->range_min >= laser->range_max) s.Fail(s.Key("range_min"), "a value below range_max");
  CheckPositive(s, "rate_hz", laser->rate_hz);
  CheckNonNegative(s, "noise_sigma", laser->noise_sigma);
  CheckNonNegative(s, "noise_proportional", laser->noise_proportional);
}

void ReadRobot(Section s, RobotSection* robot) {
  s.Optional("radius", &robot->radius, "a number of metres");
  s.Optional("max_linear", &robot->max_linear, "a number of m/s");
  s.Optional("max_angular", &robot->max_angular, "a number of rad/s");
  s.Optional("max_linear_accel", &robot->max_linear_accel, "a number of m/s^2");
  s.Optional("max_angular_accel", &robot->max_angular_accel, "a number of rad/s^2");
  s.RejectUnknownKeys();
  CheckPositive(s, "radius", robot->radius);
  CheckPositive(s, "max_linear", robot->max_linear);
  CheckPositive(s, "max_angular", robot->max_angular);
  CheckPositive(s, "max_linear_accel", robot->max_linear_accel);
  CheckPositive(s, "max_angular_accel", robot->max_angular_accel);
}

void ReadOdometryNoise(Section s, OdometryNoiseSection* odom) {
  s.Optional("enabled", &odom->enabled, "true or false");
  s.Optional("x", &odom->x, "a fraction of x motion");
  s.Optional("y", &odom->y, "a fraction of y motion");
  s.Optional("theta", &odom->theta, "a fraction of angular motion");
  s.Optional("rate_hz", &odom->rate_hz, "a number of Hz");
  s.RejectUnknownKeys();
  CheckNonNegative(s, "x", odom->x);
  CheckNonNegative(s, "y", odom->y);
  CheckNonNegative(s, "theta", odom->theta);
  CheckPositive(s, "rate_hz", odom->rate_hz);
}

void ReadSim(Section s, SimSection* sim) {
  s.Optional("physics_hz", &sim->physics_hz, "a number of Hz");
  s.Optional("tick_period", &sim->tick_period, "a number of seconds");
  s.Optional("participant_timeout", &sim->participant_timeout, "a number of wall seconds");
  s.Optional("startup_timeout", &sim->startup_timeout, "a number of wall seconds");
  s.Optional("command_timeout", &sim->command_timeout, "a number of seconds");
  s.Optional("unknown_is_wall", &sim->unknown_is_wall, "true or false");
  s.RejectUnknownKeys();
  CheckPositive(s, "physics_hz", sim->physics_hz);
  CheckPositive(s, "tick_period", sim->tick_period);
  CheckPositive(s, "participant_timeout", sim->participant_timeout);
  CheckPositive(s, "startup_timeout", sim->startup_timeout);
  CheckPositive(s, "command_timeout", sim->command_timeout);
}

std::vector<double> NumberList(const Section& s, const std::string& key, const YAML::Node& node,
                               size_t size, const char* expected) {
  if (!node.IsSequence() || node.size() != size) s.Fail(key, expected);
  std::vector<double> values;
  for (const auto& item : node) {
    try {
      values.push_back(item.as<double>());
    } catch (const YAML::Exception&) {
      s.Fail(key, expected);
    }
    if (!std::isfinite(values.back())) s.Fail(key, expected);
  }
  return values;
}

// `data:REL` is REL in the data directory; any other relative path is relative to the
// scenario file's folder.
std::string ResolveDataPath(const std::string& file, const std::string& log) {
  static const std::string kDataPrefix = "data:";
  if (log.rfind(kDataPrefix, 0) == 0) {
    return (fs::path(DataDirectory()) / log.substr(kDataPrefix.size())).string();
  }
  fs::path path = log;
  if (path.is_relative()) path = fs::path(file).parent_path() / path;
  return path.string();
}

// The keys of a log robot: log (required), from, to; pose and route belong to simulated
// robots only.
void ReadLogRobot(const std::string& file, Section* s, ScenarioRobot* spec) {
  if (s->Raw("pose"))
    s->Fail(s->Key("pose"), "no pose for a log robot (it starts where its log does)");
  if (s->Raw("route")) s->Fail(s->Key("route"), "no route for a log robot");
  const std::string log =
      s->Required<std::string>("log", "a CARMEN log path (relative to the scenario, or data:REL)");
  spec->log_path = ResolveDataPath(file, log);
  if (!fs::is_regular_file(spec->log_path)) {
    s->Fail(s->Key("log"), "a readable log file; '" + spec->log_path + "' does not exist");
  }
  s->Optional("from", &spec->log_from, "a number of seconds of the log");
  s->Optional("to", &spec->log_to, "a number of seconds of the log");
  CheckNonNegative(*s, "from", spec->log_from);
  if (s->Raw("to") && !(spec->log_to > spec->log_from && std::isfinite(spec->log_to))) {
    s->Fail(s->Key("to"), "a number of seconds after 'from'");
  }
}

ScenarioRobot ReadRobotSpec(const std::string& file, size_t index, const YAML::Node& node) {
  const std::string prefix = "robots[" + std::to_string(index) + "]";
  Section s(file, prefix, node);
  if (!node.IsMap()) s.Fail(prefix, "a mapping like {name: Jade, pose: [x, y, theta]}");
  ScenarioRobot spec;
  spec.name = s.Required<std::string>("name", "a robot name (letters, digits, underscore)");
  static const std::regex kName("[A-Za-z][A-Za-z0-9_]*");
  // Length first: libstdc++'s regex recurses per character and overflows the stack on long input.
  if (spec.name.size() > 32 || !std::regex_match(spec.name, kName)) {
    s.Fail(s.Key("name"),
           "a name of letters, digits and underscore that starts with a letter "
           "(at most 32 characters; it becomes a channel name), got '" +
               spec.name + "'");
  }
  s.Optional("start_delay", &spec.start_delay, "a number of seconds");
  CheckNonNegative(s, "start_delay", spec.start_delay);
  if (s.Raw("log")) {
    ReadLogRobot(file, &s, &spec);
    s.RejectUnknownKeys();
    return spec;
  }
  const YAML::Node pose = s.Raw("pose");
  if (!pose) s.Fail(s.Key("pose"), "[x, y, theta] or far_apart (missing)");
  if (pose.IsScalar() && pose.Scalar() == "far_apart") {
    spec.far_apart_start = true;
  } else {
    const auto p =
        NumberList(s, s.Key("pose"), pose, 3, "[x, y, theta] in metres and radians, or far_apart");
    spec.start = Rigid2(p[0], p[1], p[2]);
  }
  const YAML::Node route = s.Raw("route");
  if (route) {
    if (!route.IsSequence()) s.Fail(s.Key("route"), "a list of [x, y] points");
    for (size_t i = 0; i < route.size(); ++i) {
      const auto xy = NumberList(s, s.Key("route") + "[" + std::to_string(i) + "]", route[i], 2,
                                 "[x, y] in metres");
      spec.route.emplace_back(xy[0], xy[1]);
    }
  }
  s.RejectUnknownKeys();
  return spec;
}

// The floor plan: an image (PNG, PGM or ROS yaml) relative to the scenario file.
void ReadFloorPlan(const std::string& path, const Section& top, const YAML::Node& plan_node,
                   Scenario* scenario) {
  if (!plan_node) {
    top.Fail("floor_plan",
             "{image: FILE, resolution: M} (missing; only a team of log robots goes without)");
  }
  Section plan(path, "floor_plan", plan_node);
  const std::string image =
      plan.Required<std::string>("image", "an image path (PNG, PGM or ROS yaml)");
  MapImageOptions image_options;
  plan.Optional("resolution", &image_options.resolution, "a number of metres per pixel");
  double origin_x = 0.0, origin_y = 0.0;
  plan.Optional("origin_x", &origin_x, "a number of metres");
  plan.Optional("origin_y", &origin_y, "a number of metres");
  FloorPlanPreparation preparation;
  plan.Optional("unknown_as_wall", &preparation.unknown_as_wall, "true or false");
  plan.Optional("despeckle_cells", &preparation.despeckle_cells, "a number of cells");
  if (preparation.despeckle_cells < 0) plan.Fail(plan.Key("despeckle_cells"), "a count >= 0");
  plan.RejectUnknownKeys();
  CheckPositive(plan, "resolution", image_options.resolution);
  if (!std::isfinite(origin_x)) plan.Fail(plan.Key("origin_x"), "a finite number of metres");
  if (!std::isfinite(origin_y)) plan.Fail(plan.Key("origin_y"), "a finite number of metres");
  const fs::path image_path = ResolveDataPath(path, image);
  scenario->floor_plan_path = image_path.string();
  try {
    LoadedMap loaded = LoadMapImage(scenario->floor_plan_path, image_options);
    scenario->floor_plan = std::move(loaded.grid);
  } catch (const InputError& e) {
    throw InputError(path + ": key 'floor_plan.image': " + e.what());
  }
  if (scenario->floor_plan.empty()) plan.Fail("floor_plan.image", "a non-empty image");
  PrepareFloorPlan(preparation, &scenario->floor_plan);
  const bool is_ros_yaml = image_path.extension() == ".yaml" || image_path.extension() == ".yml";
  if (!is_ros_yaml) scenario->floor_plan.geometry.origin = Eigen::Vector2d(origin_x, origin_y);
}

// Whether every robot is a log robot; a team that mixes log robots and simulated ones is
// refused, since the simulator and the log player cannot share the clock.
bool CheckLogTeam(const Section& top, const YAML::Node& robots) {
  size_t logs = 0;
  for (const auto& robot : robots) logs += robot.IsMap() && robot["log"] ? 1 : 0;
  if (logs != 0 && logs != robots.size()) {
    top.Fail("robots",
             "every robot simulated or every robot a log robot (with 'log:'); a "
             "team that mixes them is not supported");
  }
  return logs != 0;
}

void ReadHeader(Section* top, Scenario* scenario) {
  scenario->name = top->Required<std::string>("name", "a scenario name");
  top->Optional("time_limit", &scenario->time_limit, "a number of simulated seconds");
  CheckPositive(*top, "time_limit", scenario->time_limit);
  top->Optional("seed", &scenario->seed, "a non-negative integer");
}

// The sections the simulator itself reads: laser, robot body, odometry noise and clock.
void ReadSimulatorSections(const std::string& path, Section* top, Scenario* scenario) {
  ReadLaser(Section(path, "laser", top->Raw("laser")), &scenario->laser);
  ReadRobot(Section(path, "robot", top->Raw("robot")), &scenario->robot);
  ReadOdometryNoise(Section(path, "odometry_noise", top->Raw("odometry_noise")),
                    &scenario->odometry_noise);
  ReadSim(Section(path, "sim", top->Raw("sim")), &scenario->sim);
}

// Each module reads its own section; here they are only checked to be mappings and kept.
void KeepModuleSections(Section* top, Scenario* scenario) {
  for (const char* owned :
       {"slam", "merge", "nav", "decide", "faults", "render", "launcher", "logplay"}) {
    const YAML::Node node = top->Raw(owned);
    if (node && !node.IsMap()) top->Fail(owned, "a mapping");
  }
  scenario->slam = top->Raw("slam");
  scenario->merge = top->Raw("merge");
  scenario->nav = top->Raw("nav");
  scenario->decide = top->Raw("decide");
  scenario->faults = top->Raw("faults");
  scenario->render = top->Raw("render");
  scenario->launcher = top->Raw("launcher");
  scenario->logplay = top->Raw("logplay");
}

void CheckUniqueName(const Section& top, size_t index, const std::string& name,
                     std::set<std::string>* names) {
  const std::string key = "robots[" + std::to_string(index) + "].name";
  std::string upper = name;
  for (char& c : upper) c = static_cast<char>(std::toupper(c));
  if (!names->insert(upper).second) {
    top.Fail(key, "a unique robot name; '" + name +
                      "' is used twice (names are "
                      "compared case-insensitively, as channel names are upper case)");
  }
}

void CheckStartInFreeSpace(const Section& top, size_t index, const ScenarioRobot& spec,
                           const Scenario& scenario) {
  const std::string problem =
      spec.is_log() ? ""
                    : CheckStartPosition(scenario.floor_plan, spec.start.translation(),
                                         scenario.robot.radius, scenario.sim.unknown_is_wall);
  if (!problem.empty()) {
    std::ostringstream expected;
    expected << "a start pose in free space; (" << spec.start.x() << ", " << spec.start.y()
             << ") is " << problem;
    top.Fail("robots[" + std::to_string(index) + "].pose", expected.str());
  }
}

// Robots with `pose: far_apart`, in the order listed, take FarApartStarts' poses.
void PlaceFarApartStarts(const Section& top, Scenario* scenario) {
  std::vector<ScenarioRobot*> placed;
  for (ScenarioRobot& robot : scenario->robots) {
    if (robot.far_apart_start) placed.push_back(&robot);
  }
  if (placed.empty()) return;
  // A margin beyond the disc, so that no robot starts touching a wall.
  constexpr double kClearance = 0.1;
  const std::vector<Rigid2> starts =
      FarApartStarts(scenario->floor_plan, static_cast<int>(placed.size()), scenario->robot.radius,
                     kClearance, scenario->sim.unknown_is_wall);
  if (starts.size() < placed.size()) {
    top.Fail("robots", "room for every far_apart start; the floor plan holds " +
                           std::to_string(starts.size()) + " of " + std::to_string(placed.size()));
  }
  for (size_t i = 0; i < placed.size(); ++i) placed[i]->start = starts[i];
}

// Needs the floor plan, robot radius and sim options read first, for the start checks.
void ReadRobots(const std::string& path, const Section& top, const YAML::Node& robots,
                Scenario* scenario) {
  std::set<std::string> names;
  for (size_t i = 0; i < robots.size(); ++i) {
    ScenarioRobot spec = ReadRobotSpec(path, i, robots[i]);
    CheckUniqueName(top, i, spec.name, &names);
    scenario->robots.push_back(std::move(spec));
  }
  PlaceFarApartStarts(top, scenario);
  for (size_t i = 0; i < scenario->robots.size(); ++i) {
    CheckStartInFreeSpace(top, i, scenario->robots[i], *scenario);
  }
}

}  // namespace

std::string CheckStartPosition(const OccupancyGrid& floor_plan, const Eigen::Vector2d& position,
                               double radius, bool unknown_is_wall) {
  const GridGeometry& g = floor_plan.geometry;
  const Eigen::Vector2d lo = g.origin;
  const Eigen::Vector2d hi = g.origin + g.resolution * Eigen::Vector2d(g.width, g.height);
  if (position.x() - radius < lo.x() || position.y() - radius < lo.y() ||
      position.x() + radius > hi.x() || position.y() + radius > hi.y()) {
    return "outside the map";
  }
  const Eigen::Vector2i c0 = g.CellOf(position - Eigen::Vector2d(radius, radius));
  const Eigen::Vector2i c1 = g.CellOf(position + Eigen::Vector2d(radius, radius));
  for (int cy = std::max(0, c0.y()); cy <= std::min(g.height - 1, c1.y()); ++cy) {
    for (int cx = std::max(0, c0.x()); cx <= std::min(g.width - 1, c1.x()); ++cx) {
      const int8_t v = floor_plan.at(cx, cy);
      const bool solid = v >= 50 || (unknown_is_wall && v < 0);
      if (!solid) continue;
      // Closest point of the cell's square to the disc's centre.
      const Eigen::Vector2d cell_lo = g.origin + g.resolution * Eigen::Vector2d(cx, cy);
      const Eigen::Vector2d nearest =
          position.cwiseMax(cell_lo).cwiseMin(cell_lo + Eigen::Vector2d::Constant(g.resolution));
      if ((nearest - position).norm() < radius) {
        return v < 0 ? "inside an unknown area (treated as wall)" : "inside a wall";
      }
    }
  }
  return "";
}

std::string DataDirectory() { return mrslam::DataDirectory(MRSLAM_DEFAULT_DATA_DIR); }

Scenario LoadScenario(const std::string& path) {
  Scenario scenario;
  scenario.path = path;
  const YAML::Node root = LoadYamlMapping(path, "scenario file");
  Section top(path, "", root);
  ReadHeader(&top, &scenario);
  const YAML::Node robots = top.Raw("robots");
  if (!robots) top.Fail("robots", "a list of robots (missing)");
  if (!robots.IsSequence() || robots.size() == 0) top.Fail("robots", "a non-empty list of robots");
  const bool log_team = CheckLogTeam(top, robots);
  const YAML::Node plan_node = top.Raw("floor_plan");
  if (plan_node || !log_team) ReadFloorPlan(path, top, plan_node, &scenario);
  ReadSimulatorSections(path, &top, &scenario);
  KeepModuleSections(&top, &scenario);
  ReadRobots(path, top, robots, &scenario);
  std::vector<std::string> robot_names;
  for (const auto& r : scenario.robots) robot_names.push_back(r.name);
  scenario.fault_options = ParseFaults(path, scenario.faults, scenario.launcher, robot_names);
  top.RejectUnknownKeys();
  return scenario;
}

}  // namespace mrslam::sim
