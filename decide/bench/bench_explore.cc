// mrslam-bench-explore: exploration time, T90, coverage, distance and overlap for teams of 1 to
// 8 robots, each policy and several seeds, on the office scenario, a floor plan made from a
// real map, and any scenario files given (--scenarios, --real-plans).
//
//   --mode model  (default) runs the kinematic team model (decide/bench/explore_model.h): the
//                 real Navigator and Decider, perfect poses, ray-cast maps, no LCM.
//   --mode system runs `mrslam run` on a generated scenario per configuration and reads its
//                 report.json (needs every process built, SLAM and merge included).
// See decide/README.md for the rerun command.

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "common/data_directory.h"
#include "common/errors.h"
#include "common/map_image.h"
#include "decide/bench/explore_model.h"
#include "nav/cost_map.h"
#include "sim/scenario/scenario.h"

namespace fs = std::filesystem;
using namespace mrslam;

namespace {

const char* kRobotNames[] = {"Jade", "Luna", "Mars"};

struct BenchScenario {
  std::string name;
  std::string yaml_path;     // for system mode
  std::string half = "own";  // the data half of its map (docs/data_split.md), or own
  OccupancyGrid floor_plan;
  std::vector<decide::ExploreModelRobot> robots;
  double time_limit_s = 900.0;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The processes whose CPU system mode reports, by the prefix of their name in report.json.
const char* kProcessKinds[] = {"slam", "nav", "decide", "merge", "render", "sim", "launcher"};
constexpr int kNumProcessKinds = 7;

struct RunFigures {
  bool finished = false;
  double time_s = 0.0;
  double t90_s = kNaN;
  double coverage = 0.0;
  double distance_m = kNaN;
  double overlap = kNaN;
  // System mode only.
  double realtime_factor = kNaN;
  double cpu_s = kNaN;
  double cpu_by_kind[kNumProcessKinds] = {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
};

// The maps' buildings of the validation half, as docs/data_split.md splits them; every other
// map of the data directory is tuning.
const char* kValidationBuildings[] = {"mit_stata_basement", "ut_gdc2", "willow_2010",
                                      "willow_full_stage", "izs_campus"};

// "tuning" or "validation" for a floor plan from the data directory's maps/<building>/, else
// "own" (the project's floor plans).
std::string DataHalf(const std::string& floor_plan_path) {
  const fs::path path(floor_plan_path);
  const fs::path building = path.parent_path().filename();
  if (path.parent_path().parent_path().filename() != "maps") return "own";
  for (const char* name : kValidationBuildings) {
    if (building == name) return "validation";
  }
  return "tuning";
}

// A floor plan from a real map: occupied stays a wall, unknown (outside the building) becomes
// a wall too, free stays free. Robots start at the free cell farthest from any wall, side by
// side, as in the scenarios.
// The window is `crop` metres (width, height) around the map's centre, walled in.
BenchScenario RealMapScenario(const std::string& map_path, double time_limit_s,
                              const std::vector<double>& crop) {
  BenchScenario s;
  const LoadedMap loaded = LoadMapImage(map_path);
  s.name = fs::path(map_path).parent_path().filename().string();
  const OccupancyGrid& full = loaded.grid;
  const double res = full.resolution();
  const int w = std::min(full.width(), static_cast<int>(std::round(crop.at(0) / res)));
  const int h = std::min(full.height(), static_cast<int>(std::round(crop.at(1) / res)));
  const int x0 = (full.width() - w) / 2, y0 = (full.height() - h) / 2;
  GridGeometry geometry;
  geometry.width = w;
  geometry.height = h;
  geometry.resolution = res;
  s.floor_plan = OccupancyGrid(geometry, kCellOccupied);
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const int8_t c = full.at(x0 + x, y0 + y);
      s.floor_plan.at(x, y) = c >= 0 && c < 50 ? kCellFree : kCellOccupied;
    }
  }
  s.name += "_" + std::to_string(static_cast<int>(w * res)) + "x" +
            std::to_string(static_cast<int>(h * res));
  s.time_limit_s = time_limit_s;
  const nav::CostMap cost_map = nav::BuildCostMap(s.floor_plan, nav::CostMapOptions{});
  size_t best = 0;
  for (size_t i = 0; i < cost_map.obstacle_distance_m.size(); ++i) {
    if (cost_map.obstacle_distance_m[i] > cost_map.obstacle_distance_m[best]) best = i;
  }
  const GridGeometry& g = s.floor_plan.geometry;
  const Eigen::Vector2d centre = g.CellCenter(best % g.width, best / g.width);
  const double angles[3] = {0.0, M_PI / 2, M_PI};
  for (int i = 0; i < 3; ++i) {
    s.robots.push_back({kRobotNames[i], Rigid2(centre + Eigen::Vector2d(0.5 * i, 0.0), angles[i])});
  }
  return s;
}

BenchScenario ScenarioFromYaml(const std::string& path) {
  const sim::Scenario scenario = sim::LoadScenario(path);
  BenchScenario s;
  s.name = scenario.name;
  s.yaml_path = path;
  s.half = DataHalf(scenario.floor_plan_path);
  s.floor_plan = scenario.floor_plan;
  s.time_limit_s = scenario.time_limit;
  for (const auto& r : scenario.robots) s.robots.push_back({r.name, r.start});
  return s;
}

bool g_verbose = false;
bool g_render = false;  // system mode: let `mrslam run` render (costs CPU, same figures)

RunFigures RunModel(const BenchScenario& s, decide::Policy policy, int robots, uint64_t seed) {
  decide::ExploreModelOptions options;
  options.verbose = g_verbose;
  options.policy = policy;
  options.time_limit_s = s.time_limit_s;
  options.seed = seed;
  const std::vector<decide::ExploreModelRobot> team(s.robots.begin(), s.robots.begin() + robots);
  const decide::ExploreModelResult r = decide::RunExploreModel(s.floor_plan, team, options);
  RunFigures f;
  f.finished = r.finished;
  f.time_s = r.time_s;
  if (r.t90_s >= 0.0) f.t90_s = r.t90_s;
  f.coverage = r.coverage;
  f.distance_m = r.distance_m;
  f.overlap = r.overlap;
  return f;
}

double NumberOr(const nlohmann::json& j, const char* key, double fallback) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

// A copy of the scenario file for `robots` of its robots, the seed and the policy. The floor
// plan's relative image path is made absolute (the copy lives elsewhere); `data:` paths and the
// plan's other keys stay as they are.
void WriteScenarioCopy(const std::string& source, int robots, uint64_t seed, decide::Policy policy,
                       const fs::path& copy) {
  YAML::Node root = YAML::LoadFile(source);
  YAML::Node image = root["floor_plan"]["image"];
  const std::string image_path = image.as<std::string>();
  if (image_path.rfind("data:", 0) != 0 && fs::path(image_path).is_relative()) {
    image = fs::absolute(fs::path(source).parent_path() / image_path).lexically_normal().string();
  }
  YAML::Node team(YAML::NodeType::Sequence);
  for (int i = 0; i < robots; ++i) team.push_back(root["robots"][i]);
  root["robots"] = team;
  root["seed"] = seed;
  root["decide"]["policy"] = decide::PolicyName(policy);
  std::ofstream out(copy);
  out << root << "\n";
  if (!out.flush()) throw std::runtime_error("cannot write " + copy.string());
}

// The report's real-time factor and the CPU seconds of its processes, by kind.
void ReadCpuFigures(const nlohmann::json& report, RunFigures* f) {
  f->realtime_factor = NumberOr(report, "realtime_factor", kNaN);
  f->cpu_s = NumberOr(report, "cpu_s", kNaN);
  for (int k = 0; k < kNumProcessKinds; ++k) f->cpu_by_kind[k] = 0.0;
  for (const auto& p : report.value("processes", nlohmann::json::array())) {
    const std::string name = p.value("name", "");
    for (int k = 0; k < kNumProcessKinds; ++k) {
      if (name.rfind(kProcessKinds[k], 0) == 0) f->cpu_by_kind[k] += NumberOr(p, "cpu_s", 0.0);
    }
  }
  f->cpu_by_kind[5] = NumberOr(report["sim"], "cpu_s", kNaN);
  f->cpu_by_kind[6] = NumberOr(report, "launcher_cpu_s", kNaN);
}

// One `mrslam run` on a copy of the scenario with the first `robots` robots and the policy.
RunFigures RunSystem(const BenchScenario& s, decide::Policy policy, int robots, uint64_t seed,
                     const std::string& mrslam, const fs::path& work_dir) {
  if (s.yaml_path.empty()) {
    throw InputError(s.name + ": system mode needs a scenario file (real maps: model mode only)");
  }
  const std::string tag = s.name + "_" + decide::PolicyName(policy) + "_" + std::to_string(robots) +
                          "_" + std::to_string(seed);
  const fs::path yaml = work_dir / (tag + ".yaml");
  WriteScenarioCopy(s.yaml_path, robots, seed, policy, yaml);
  const fs::path out_dir = work_dir / tag;
  const std::string command = mrslam + " run " + yaml.string() + " --out " + out_dir.string() +
                              " --seed " + std::to_string(seed) +
                              (g_render ? "" : " --without render") + " > " +
                              (work_dir / (tag + ".log")).string() + " 2>&1";
  const int rc = std::system(command.c_str());
  (void)rc;  // 0 finished, 1 time limit: both leave a report
  std::ifstream in(out_dir / "report.json");
  if (!in) throw std::runtime_error(tag + ": no report.json (see " + tag + ".log)");
  const nlohmann::json report = nlohmann::json::parse(in);
  RunFigures f;
  f.finished = report.value("finished", false);
  f.time_s = NumberOr(report, "sim_time_s", s.time_limit_s);
  f.t90_s = NumberOr(report, "t90_s", f.t90_s);
  f.coverage = NumberOr(report, "coverage", 0.0);
  f.distance_m = NumberOr(report, "distance_m", f.distance_m);
  f.overlap = NumberOr(report, "overlap", f.overlap);
  ReadCpuFigures(report, &f);
  return f;
}

struct Row {
  std::string scenario, half, policy;
  int robots = 0, seeds = 0, stalled = 0;
  double mean_time_s = 0, reduction_pct = 0, t90_s = 0, coverage_min = 1, distance_m = 0,
         overlap = 0;
  double realtime_factor = kNaN, cpu_s = kNaN;  // system mode: means over the seeds
  double cpu_by_kind[kNumProcessKinds] = {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
};

// Team sizes per scenario: numbers, or "team" for each scenario's own robots; sizes a
// scenario has no robots for are skipped, with a word on stderr.
std::vector<int> TeamSizes(const std::vector<std::string>& tokens, const BenchScenario& s) {
  std::vector<int> sizes;
  for (const std::string& token : tokens) {
    int n = 0;
    if (token == "team") {
      n = static_cast<int>(s.robots.size());
    } else {
      try {
        n = std::stoi(token);
      } catch (const std::exception&) {
        throw InputError("--robots: '" + token + "' is neither a count nor 'team'");
      }
      if (n < 1 || n > 8) throw InputError("--robots: counts are 1 to 8, or 'team'");
    }
    if (n > static_cast<int>(s.robots.size())) {
      std::cerr << "mrslam-bench-explore: " << s.name << " has " << s.robots.size()
                << " robot(s); " << n << " skipped\n";
    } else if (std::find(sizes.begin(), sizes.end(), n) == sizes.end()) {
      sizes.push_back(n);
    }
  }
  return sizes;
}

// The scenarios of --real-plans: every file of scenarios/real_plans, in name order; none
// (with a word on stderr) without the data directory they read their maps from.
std::vector<std::string> RealPlanScenarios() {
  const fs::path dir = fs::path(MRSLAM_SOURCE_DIR) / "scenarios" / "real_plans";
  const std::string data = DataDirectory(std::string(MRSLAM_SOURCE_DIR) + "/../shared");
  if (!fs::is_directory(fs::path(data) / "maps")) {
    std::cerr << "mrslam-bench-explore: no maps in " << data << ": --real-plans skipped\n";
    return {};
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  int n = 0;
  for (double x : v) {
    if (std::isfinite(x)) {
      sum += x;
      ++n;
    }
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json JsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

struct Task {
  const BenchScenario* scenario;
  decide::Policy policy;
  int robots;
  int seed;
  RunFigures figures;
};

// Every run, on `jobs` threads (each run is deterministic on its own); the first failure is
// rethrown once the threads are done.
void RunTasks(const std::string& mode, const std::string& mrslam, const fs::path& work_dir,
              int jobs, std::vector<Task>* tasks) {
  std::atomic<size_t> next_task{0};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (size_t i = next_task++; i < tasks->size(); i = next_task++) {
      Task& t = (*tasks)[i];
      try {
        t.figures = mode == "model"
                        ? RunModel(*t.scenario, t.policy, t.robots, t.seed)
                        : RunSystem(*t.scenario, t.policy, t.robots, t.seed, mrslam, work_dir);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next_task = tasks->size();
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      std::cerr << "  " << t.scenario->name << " " << decide::PolicyName(t.policy)
                << " robots=" << t.robots << " seed=" << t.seed << ": "
                << (t.figures.finished ? "finished" : "STALLED") << " at " << t.figures.time_s
                << " s, coverage " << t.figures.coverage << "\n";
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

// One row from the seeds of one configuration; the reduction is against `single_mean`, the
// same scenario and policy with one robot (NaN when that was not run).
Row RowOf(const std::vector<const RunFigures*>& runs, const Task& first, double single_mean) {
  Row row;
  row.scenario = first.scenario->name;
  row.half = first.scenario->half;
  row.policy = decide::PolicyName(first.policy);
  row.robots = first.robots;
  row.seeds = static_cast<int>(runs.size());
  std::vector<double> times, t90s, distances, overlaps, factors, cpus;
  std::vector<std::vector<double>> by_kind(kNumProcessKinds);
  for (const RunFigures* f : runs) {
    times.push_back(f->time_s);
    t90s.push_back(f->t90_s);
    distances.push_back(f->distance_m);
    overlaps.push_back(f->overlap);
    factors.push_back(f->realtime_factor);
    cpus.push_back(f->cpu_s);
    for (int k = 0; k < kNumProcessKinds; ++k) by_kind[k].push_back(f->cpu_by_kind[k]);
    row.coverage_min = std::min(row.coverage_min, f->coverage);
    if (!f->finished) ++row.stalled;
  }
  row.mean_time_s = Mean(times);
  row.reduction_pct = 100.0 * (1.0 - row.mean_time_s / single_mean);
  row.t90_s = Mean(t90s);
  row.distance_m = Mean(distances);
  row.overlap = Mean(overlaps);
  row.realtime_factor = Mean(factors);
  row.cpu_s = Mean(cpus);
  for (int k = 0; k < kNumProcessKinds; ++k) row.cpu_by_kind[k] = Mean(by_kind[k]);
  return row;
}

nlohmann::json RowsJson(const std::string& mode, const std::vector<Row>& rows) {
  nlohmann::json out;
  out["mode"] = mode;
  out["results"] = nlohmann::json::array();
  for (const Row& r : rows) {
    nlohmann::json row = {{"scenario", r.scenario},
                          {"half", r.half},
                          {"policy", r.policy},
                          {"robots", r.robots},
                          {"seeds", r.seeds},
                          {"mean_time_s", JsonNumber(r.mean_time_s)},
                          {"reduction_pct", JsonNumber(r.reduction_pct)},
                          {"t90_s", JsonNumber(r.t90_s)},
                          {"coverage_min", JsonNumber(r.coverage_min)},
                          {"distance_m", JsonNumber(r.distance_m)},
                          {"overlap", JsonNumber(r.overlap)},
                          {"stalled", r.stalled}};
    if (mode == "system") {
      row["realtime_factor"] = JsonNumber(r.realtime_factor);
      row["cpu_s"] = JsonNumber(r.cpu_s);
      for (int k = 0; k < kNumProcessKinds; ++k) {
        row["cpu_s_by_process"][kProcessKinds[k]] = JsonNumber(r.cpu_by_kind[k]);
      }
    }
    out["results"].push_back(row);
  }
  return out;
}

void PrintTable(const std::string& mode, const std::vector<Row>& rows) {
  std::cout << "mode: " << mode << "\n"
            << std::left << std::setw(30) << "scenario" << std::setw(11) << "half" << std::setw(9)
            << "policy" << std::right << std::setw(7) << "robots" << std::setw(7) << "seeds"
            << std::setw(11) << "time_s" << std::setw(11) << "reduct_%" << std::setw(9) << "t90_s"
            << std::setw(10) << "cov_min" << std::setw(11) << "dist_m" << std::setw(9) << "overlap"
            << std::setw(9) << "stalled";
  if (mode == "system") {
    std::cout << std::setw(7) << "rtf" << std::setw(8) << "cpu_s";
    for (const char* kind : kProcessKinds) std::cout << std::setw(9) << kind;
  }
  std::cout << "\n" << std::fixed;
  for (const Row& r : rows) {
    std::cout << std::left << std::setw(30) << r.scenario << std::setw(11) << r.half << std::setw(9)
              << r.policy << std::right << std::setw(7) << r.robots << std::setw(7) << r.seeds
              << std::setprecision(1) << std::setw(11) << r.mean_time_s << std::setw(11)
              << r.reduction_pct << std::setw(9) << r.t90_s << std::setprecision(3) << std::setw(10)
              << r.coverage_min << std::setprecision(1) << std::setw(11) << r.distance_m
              << std::setprecision(2) << std::setw(9) << r.overlap << std::setw(9) << r.stalled;
    if (mode == "system") {
      std::cout << std::setprecision(1) << std::setw(7) << r.realtime_factor << std::setw(8)
                << r.cpu_s;
      for (int k = 0; k < kNumProcessKinds; ++k) std::cout << std::setw(9) << r.cpu_by_kind[k];
    }
    std::cout << "\n";
  }
}

}  // namespace

// long because it declares every option of the benchmark in one place.
int main(int argc, char** argv) {
  CLI::App app{"mrslam-bench-explore: multi-robot exploration benchmark"};
  std::string mode = "model";
  std::string office = std::string(MRSLAM_SOURCE_DIR) + "/scenarios/office.yaml";
  std::string real_map = DataDirectory(std::string(MRSLAM_SOURCE_DIR) + "/../shared") +
                         "/maps/mit_building31/building_31.yaml";
  double real_time_limit = 1200.0;
  std::vector<double> real_crop = {24.0, 18.0};
  std::vector<std::string> robot_counts = {"1", "2", "3"};
  std::vector<std::string> policies = {"paper", "nearest", "utility"};
  std::vector<std::string> scenario_files;
  bool real_plans = false;
  int seeds = 5;
  int first_seed = 1;
  int jobs = 1;
  bool json = false;
  bool skip_office = false;
  std::string mrslam = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam";
  std::string work_dir = "/tmp/mrslam-bench-explore";
  app.add_option("--mode", mode, "model (kinematic team model) or system (mrslam run)")
      ->check(CLI::IsMember({"model", "system"}));
  app.add_option("--office", office, "the office scenario");
  app.add_option("--real-map", real_map,
                 "real map (ROS yaml or image) made into a floor plan; "
                 "'' to skip");
  app.add_option("--real-time-limit", real_time_limit, "simulated s for the real map");
  app.add_option("--real-crop", real_crop, "window of the real map, metres W,H around its centre")
      ->delimiter(',')
      ->expected(2);
  app.add_option("--scenarios", scenario_files, "more scenario files, run as they are")
      ->delimiter(',');
  app.add_flag("--real-plans", real_plans,
               "add every scenario of scenarios/real_plans (needs the data directory)");
  app.add_option("--robots", robot_counts, "team sizes (1 to 8), or 'team': each scenario's own")
      ->delimiter(',');
  app.add_option("--policies", policies, "policies")->delimiter(',');
  app.add_option("--seeds", seeds, "seeds per configuration")->check(CLI::PositiveNumber);
  app.add_option("--first-seed", first_seed, "seeds run from this one on")
      ->check(CLI::PositiveNumber);
  app.add_flag("--skip-office", skip_office, "leave the office out (real map only)");
  app.add_option("--jobs", jobs, "runs at a time (threads in model mode, processes in system)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--render", g_render, "system mode: render snapshots and final.png too");
  app.add_flag("--json", json, "print one JSON object");
  app.add_flag("--verbose", g_verbose, "model mode: one line per decision round on stderr");
  std::string save_plan;
  app.add_option("--save-real-plan", save_plan, "write the real map's floor plan image here");
  app.add_option("--mrslam", mrslam, "the mrslam launcher (system mode)");
  app.add_option("--work-dir", work_dir, "scratch directory (system mode)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<decide::Policy> policy_list;
    for (const auto& p : policies) policy_list.push_back(decide::ParsePolicy(p));
    std::vector<BenchScenario> scenarios;
    if (!skip_office) scenarios.push_back(ScenarioFromYaml(office));
    if (!real_map.empty()) {
      if (mode == "system") {
        std::cerr << "mrslam-bench-explore: system mode skips the real map (no scenario file)\n";
      } else {
        scenarios.push_back(RealMapScenario(real_map, real_time_limit, real_crop));
        if (!save_plan.empty()) SaveGridImage(scenarios.back().floor_plan, save_plan);
      }
    }
    if (real_plans) {
      for (const std::string& f : RealPlanScenarios()) scenario_files.push_back(f);
    }
    for (const std::string& f : scenario_files) scenarios.push_back(ScenarioFromYaml(f));
    if (mode == "system") fs::create_directories(work_dir);
    std::vector<Task> tasks;
    for (const BenchScenario& s : scenarios) {
      const std::vector<int> sizes = TeamSizes(robot_counts, s);
      for (const decide::Policy policy : policy_list) {
        for (const int n : sizes) {
          for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
            tasks.push_back({&s, policy, n, seed, {}});
          }
        }
      }
    }
    RunTasks(mode, mrslam, work_dir, jobs, &tasks);

    // The rows in the tasks' order: each configuration's seeds are consecutive.
    std::vector<Row> rows;
    double single_mean = kNaN;
    for (size_t i = 0; i < tasks.size(); i += seeds) {
      std::vector<const RunFigures*> runs;
      for (int k = 0; k < seeds; ++k) runs.push_back(&tasks[i + k].figures);
      const Task& first = tasks[i];
      const bool new_group =
          i == 0 || tasks[i - 1].scenario != first.scenario || tasks[i - 1].policy != first.policy;
      if (new_group) single_mean = kNaN;
      Row row = RowOf(runs, first, single_mean);
      if (first.robots == 1) {
        single_mean = row.mean_time_s;
        row.reduction_pct = 0.0;
      }
      rows.push_back(row);
    }
    if (json) {
      std::cout << RowsJson(mode, rows).dump() << "\n";
    } else {
      PrintTable(mode, rows);
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "mrslam-bench-explore: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mrslam-bench-explore: " << e.what() << "\n";
    return 1;
  }
}
