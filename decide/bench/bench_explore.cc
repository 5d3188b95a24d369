// mrslam-bench-explore: exploration time, T90, coverage, distance and overlap for 1..3 robots,
// each policy and several seeds, on the office scenario and a floor plan made from a real map.
//
//   --mode model  (default) runs the kinematic team model (decide/bench/explore_model.h): the
//                 real Navigator and Decider, perfect poses, ray-cast maps, no LCM.
//   --mode system runs `mrslam run` on a generated scenario per configuration and reads its
//                 report.json (needs every process built, SLAM and merge included).
// See decide/README.md for the rerun command.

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
  std::string yaml_path;  // for system mode
  OccupancyGrid floor_plan;
  std::vector<decide::ExploreModelRobot> robots;  // up to 3
  double time_limit_s = 900.0;
};

struct RunFigures {
  bool finished = false;
  double time_s = 0.0;
  double t90_s = std::numeric_limits<double>::quiet_NaN();
  double coverage = 0.0;
  double distance_m = std::numeric_limits<double>::quiet_NaN();
  double overlap = std::numeric_limits<double>::quiet_NaN();
};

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

// One `mrslam run` on a copy of the scenario with the first `robots` robots and the policy.
RunFigures RunSystem(const BenchScenario& s, decide::Policy policy, int robots, uint64_t seed,
                     const std::string& mrslam, const fs::path& work_dir) {
  if (s.yaml_path.empty()) {
    throw InputError(s.name + ": system mode needs a scenario file (real maps: model mode only)");
  }
  const sim::Scenario scenario = sim::LoadScenario(s.yaml_path);
  const std::string tag = s.name + "_" + decide::PolicyName(policy) + "_" + std::to_string(robots) +
                          "_" + std::to_string(seed);
  const fs::path yaml = work_dir / (tag + ".yaml");
  {
    std::ofstream out(yaml);
    out << "name: " << s.name << "\n"
        << "floor_plan: {image: " << fs::absolute(scenario.floor_plan_path).string()
        << ", resolution: " << scenario.floor_plan.resolution() << "}\n"
        << "robots:\n";
    for (int i = 0; i < robots; ++i) {
      const auto& r = scenario.robots[i];
      out << "  - {name: " << r.name << ", pose: [" << r.start.x() << ", " << r.start.y() << ", "
          << r.start.angle() << "]}\n";
    }
    out << "time_limit: " << s.time_limit_s << "\nseed: " << seed << "\n"
        << "decide: {policy: " << decide::PolicyName(policy) << "}\n";
  }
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
  return f;
}

struct Row {
  std::string scenario, policy;
  int robots = 0, seeds = 0, stalled = 0;
  double mean_time_s = 0, reduction_pct = 0, t90_s = 0, coverage_min = 1, distance_m = 0,
         overlap = 0;
};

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mrslam-bench-explore: multi-robot exploration benchmark"};
  std::string mode = "model";
  std::string office = std::string(MRSLAM_SOURCE_DIR) + "/scenarios/office.yaml";
  std::string real_map = DataDirectory(std::string(MRSLAM_SOURCE_DIR) + "/../shared") +
                         "/maps/mit_building31/building_31.yaml";
  double real_time_limit = 1200.0;
  std::vector<double> real_crop = {24.0, 18.0};
  std::vector<int> robot_counts = {1, 2, 3};
  std::vector<std::string> policies = {"paper", "nearest", "utility"};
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
  app.add_option("--robots", robot_counts, "robot counts")->delimiter(',');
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
    for (int n : robot_counts) {
      if (n < 1 || n > 3) throw InputError("--robots: counts must be 1, 2 or 3");
    }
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
    if (mode == "system") fs::create_directories(work_dir);
    // Every run first (on --jobs threads; each run is deterministic on its own), then the
    // rows in a fixed order.
    struct Task {
      const BenchScenario* scenario;
      decide::Policy policy;
      int robots;
      int seed;
      RunFigures figures;
    };
    std::vector<Task> tasks;
    for (const BenchScenario& s : scenarios) {
      for (const decide::Policy policy : policy_list) {
        for (const int n : robot_counts) {
          if (n > static_cast<int>(s.robots.size())) continue;
          for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
            tasks.push_back({&s, policy, n, seed, {}});
          }
        }
      }
    }
    std::atomic<size_t> next_task{0};
    std::mutex mutex;
    std::exception_ptr failure;
    const auto worker = [&] {
      for (size_t i = next_task++; i < tasks.size(); i = next_task++) {
        Task& t = tasks[i];
        try {
          t.figures = mode == "model"
                          ? RunModel(*t.scenario, t.policy, t.robots, t.seed)
                          : RunSystem(*t.scenario, t.policy, t.robots, t.seed, mrslam, work_dir);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          next_task = tasks.size();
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

    std::vector<Row> rows;
    size_t task = 0;
    for (const BenchScenario& s : scenarios) {
      for (const decide::Policy policy : policy_list) {
        double single_mean = std::numeric_limits<double>::quiet_NaN();
        for (const int n : robot_counts) {
          if (n > static_cast<int>(s.robots.size())) continue;
          std::vector<double> times, t90s, distances, overlaps;
          Row row;
          row.scenario = s.name;
          row.policy = decide::PolicyName(policy);
          row.robots = n;
          row.seeds = seeds;
          for (int k = 0; k < seeds; ++k) {
            const RunFigures& f = tasks[task++].figures;
            times.push_back(f.time_s);
            t90s.push_back(f.t90_s);
            distances.push_back(f.distance_m);
            overlaps.push_back(f.overlap);
            row.coverage_min = std::min(row.coverage_min, f.coverage);
            if (!f.finished) ++row.stalled;
          }
          row.mean_time_s = Mean(times);
          if (n == 1) single_mean = row.mean_time_s;
          row.reduction_pct = 100.0 * (1.0 - row.mean_time_s / single_mean);
          row.t90_s = Mean(t90s);
          row.distance_m = Mean(distances);
          row.overlap = Mean(overlaps);
          rows.push_back(row);
        }
      }
    }
    if (json) {
      nlohmann::json out;
      out["mode"] = mode;
      out["results"] = nlohmann::json::array();
      for (const Row& r : rows) {
        out["results"].push_back({{"scenario", r.scenario},
                                  {"policy", r.policy},
                                  {"robots", r.robots},
                                  {"seeds", r.seeds},
                                  {"mean_time_s", JsonNumber(r.mean_time_s)},
                                  {"reduction_pct", JsonNumber(r.reduction_pct)},
                                  {"t90_s", JsonNumber(r.t90_s)},
                                  {"coverage_min", JsonNumber(r.coverage_min)},
                                  {"distance_m", JsonNumber(r.distance_m)},
                                  {"overlap", JsonNumber(r.overlap)},
                                  {"stalled", r.stalled}});
      }
      std::cout << out.dump() << "\n";
    } else {
      std::cout << "mode: " << mode << "\n"
                << std::left << std::setw(22) << "scenario" << std::setw(9) << "policy"
                << std::right << std::setw(7) << "robots" << std::setw(7) << "seeds"
                << std::setw(11) << "time_s" << std::setw(11) << "reduct_%" << std::setw(9)
                << "t90_s" << std::setw(10) << "cov_min" << std::setw(11) << "dist_m"
                << std::setw(9) << "overlap" << std::setw(9) << "stalled"
                << "\n";
      std::cout << std::fixed;
      for (const Row& r : rows) {
        std::cout << std::left << std::setw(22) << r.scenario << std::setw(9) << r.policy
                  << std::right << std::setw(7) << r.robots << std::setw(7) << r.seeds
                  << std::setprecision(1) << std::setw(11) << r.mean_time_s << std::setw(11)
                  << r.reduction_pct << std::setw(9) << r.t90_s << std::setprecision(3)
                  << std::setw(10) << r.coverage_min << std::setprecision(1) << std::setw(11)
                  << r.distance_m << std::setprecision(2) << std::setw(9) << r.overlap
                  << std::setw(9) << r.stalled << "\n";
      }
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
