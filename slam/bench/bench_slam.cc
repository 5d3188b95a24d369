// mrslam-bench-slam: drives a robot along a generated route through the office scenario
// and a real floor plan in the simulated world, runs SlamProcessor on its scans and
// odometry, and prints accuracy (ATE, 1 m RPE, reconstruction error) and per-scan time.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/data_directory.h"
#include "common/errors.h"
#include "common/map_image.h"
#include "sim/world/controllers.h"
#include "sim/world/world.h"
#include "slam/bench/log_cases.h"
#include "slam/bench/route_planner.h"
#include "slam/slam_processor.h"

namespace mrslam {
namespace slam {
namespace {

struct Case {
  std::string name;
  std::string map_path;
  double image_resolution = 0.05;  // used when the map has no yaml
  bool has_start = false;
  Rigid2 start;
};

struct Result {
  std::string scenario;
  uint64_t seed = 0;
  double duration_s = 0, route_length_m = 0, ate_rmse = 0, ate_max = 0, rpe_1m = 0;
  double reconstruction_cm = 0, occupied_within_2_cells = 0, scan_ms_median = 0, scan_ms_p99 = 0;
  double scan_ms_mean = 0;  // amortised: every scan's CPU, closures and rebuilds included
  // The trajectory as known at the end: each scan's pose relative to the newest node at its
  // time, carried by that node's final optimised pose (= the online ATE without loop closure).
  double final_ate_rmse = 0;
  // CPU time of the scans that searched for a loop closure, and of those that rebuilt the map.
  double search_ms_total = 0, rebuild_ms_total = 0, rebuild_ms_max = 0;
  int64_t scans = 0, map_updates = 0, degenerate = 0, rejected = 0;
  int64_t loop_searches = 0, loop_closures = 0, map_rebuilds = 0;
  int64_t local_matches = 0, local_constraints = 0, lines = 0, line_observations = 0;
  int collisions = 0;
  Eigen::Vector3d odometry_bias = Eigen::Vector3d::Zero();  // the run's (x, y, angle) fractions
};

// This thread's CPU time in ms: per-scan cost on one core, immune to the preemption that a
// loaded machine adds to wall-clock times.
double ThreadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t i = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  return values[i];
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / values.size();
}

double verbose_from = 0.0, verbose_to = 0.0;  // print every scan in this window
// Exploration-like spins: every spin_every_s seconds, turn in place one full turn at
// spin_rate rad/s (the navigator turns at up to ~3 rad/s). 0 disables.
double spin_every_s = 0.0, spin_rate = 3.0;

struct NoiseSwitches {
  bool laser = true;
  bool odometry = true;
  double sigma_constant = -1.0;  // < 0: the simulator's default
  double sigma_proportional = -1.0;
};

Result RunCase(const Case& c, const SlamOptions& slam_options, double min_seconds, uint64_t seed,
               const NoiseSwitches& noise, bool verbose) {
  MapImageOptions image_options;
  image_options.resolution = c.image_resolution;
  const LoadedMap loaded = LoadMapImage(c.map_path, image_options);
  const OccupancyGrid& plan = loaded.grid;

  RoutePlannerOptions route_options;
  const Route route = PlanRoute(plan, route_options, c.has_start ? &c.start : nullptr);
  sim::WorldOptions world_options;
  world_options.seed = seed;
  world_options.laser.noise = noise.laser;
  world_options.odometry_noise.noise = noise.odometry;
  if (noise.sigma_constant >= 0.0) world_options.laser.sigma_constant = noise.sigma_constant;
  if (noise.sigma_proportional >= 0.0) {
    world_options.laser.sigma_proportional = noise.sigma_proportional;
  }
  sim::World world(plan, {{"Jade", route.start, 0.0}}, world_options);
  sim::RouteFollowerOptions follower_options;
  follower_options.loop = true;  // the route returns to its start, so looping is safe
  sim::RouteFollower follower(follower_options, route.waypoints);

  SlamProcessor slam(slam_options);
  std::vector<Rigid2> truth, estimate;
  std::vector<std::pair<int, Rigid2>> from_node;  // newest node, pose relative to it
  std::vector<double> scan_ms;
  double search_ms = 0.0, rebuild_ms = 0.0, rebuild_ms_max = 0.0;
  std::vector<Rigid2> node_truth;  // true pose of each pose-graph node
  sim::SensorOutput out;
  const int64_t step = world.laser_period_us();
  Rigid2 last_truth = route.start;
  bool started = false;
  while (world.time_s() < min_seconds) {
    sim::VelocityCommand command = follower.Update(world.TruePose(0));
    if (spin_every_s > 0.0) {
      const double spin_seconds = 2.0 * M_PI / spin_rate;
      if (std::fmod(world.time_s(), spin_every_s) < spin_seconds && world.time_s() > 1.0) {
        command.linear = 0.0;
        command.angular = spin_rate;
      }
    }
    world.SetCommandUtime(0, command.linear, command.angular, world.utime());
    out.clear();
    world.AdvanceTo(world.utime() + step, &out);
    for (const sim::OdometryReading& o : out.odometry) {
      slam.AddOdometry({o.time_s, o.pose});
    }
    size_t gt_index = 0;
    for (const sim::LaserScan& s : out.scans) {
      while (gt_index < out.ground_truth.size() && out.ground_truth[gt_index].utime <= s.utime) {
        last_truth = out.ground_truth[gt_index++].pose;
      }
      LaserScan scan;
      scan.time = s.time_s;
      scan.angle_min = s.angle_min;
      scan.angle_increment = s.angle_increment;
      scan.range_min = s.range_min;
      scan.range_max = s.range_max;
      scan.ranges = s.ranges;
      const SlamCounters before = slam.counters();
      const double begin = ThreadCpuMs();
      const ScanOutcome outcome = slam.AddScan(scan);
      scan_ms.push_back(ThreadCpuMs() - begin);
      if (slam.counters().loop_searches > before.loop_searches) search_ms += scan_ms.back();
      if (slam.counters().nodes > before.nodes) node_truth.push_back(last_truth);
      if (slam.counters().map_rebuilds > before.map_rebuilds) {
        rebuild_ms += scan_ms.back();
        rebuild_ms_max = std::max(rebuild_ms_max, scan_ms.back());
      }
      // The map frame is the pose at the first usable scan: the trajectory starts there.
      if (outcome == ScanOutcome::kFirstScan) started = true;
      if (!started) continue;
      truth.push_back(last_truth);
      estimate.push_back(slam.pose().pose);
      const int node = slam.pose_graph().num_nodes() - 1;
      from_node.emplace_back(node, node < 0
                                       ? slam.pose().pose
                                       : slam.pose_graph().pose(node).inverse() * slam.pose().pose);
      if (verbose &&
          (truth.size() % 20 == 0 || (s.time_s > verbose_from && s.time_s < verbose_to))) {
        const Rigid2 aligned = truth.front() * estimate.back();
        const Eigen::Vector2d error = aligned.translation() - last_truth.translation();
        std::fprintf(stderr, "%7.1f s true (%.2f %.2f %.2f) error %.3f m (%+.3f %+.3f) %.4f rad\n",
                     s.time_s, last_truth.x(), last_truth.y(), last_truth.angle(), error.norm(),
                     error.x(), error.y(), NormalizeAngle(aligned.angle() - last_truth.angle()));
      }
    }
  }

  Result r;
  r.scenario = c.name;
  r.seed = seed;
  r.duration_s = world.time_s();
  r.route_length_m = world.stats(0).distance_travelled;
  r.collisions = world.stats(0).collisions;
  r.odometry_bias = world.OdometryBias(0);
  r.scans = slam.counters().scans;
  r.map_updates = slam.counters().map_updates;
  r.degenerate = slam.counters().degenerate;
  r.rejected = slam.counters().rejected_matches;
  r.scan_ms_median = Percentile(scan_ms, 0.5);
  r.scan_ms_p99 = Percentile(scan_ms, 0.99);
  r.scan_ms_mean = Mean(scan_ms);
  if (verbose) {
    // Each constraint against the truth: how far its measured relative pose is off, and the
    // standard deviations it claims.
    for (const PoseConstraint& c : slam.pose_graph().constraints()) {
      if (c.to >= static_cast<int>(node_truth.size())) continue;
      const Rigid2 true_relative = node_truth[c.from].inverse() * node_truth[c.to];
      const Rigid2 error = true_relative.inverse() * c.relative;
      const Eigen::Vector3d stddev = c.information.inverse().diagonal().cwiseSqrt();
      const Eigen::Vector3d e(error.x(), error.y(), error.angle());
      std::fprintf(stderr,
                   "%s %d -> %d: error %.4f %.4f m %.5f rad, stddev %.4f %.4f m %.5f rad, "
                   "weight %.2f dist %.2f dang %.3f maha %.2f\n",
                   c.robust ? "loop" : "sequential", c.from, c.to, error.x(), error.y(),
                   error.angle(), stddev.x(), stddev.y(), stddev.z(),
                   slam.pose_graph().RobustWeight(c), true_relative.translation().norm(),
                   std::abs(true_relative.angle()), std::sqrt(e.dot(c.information * e)));
    }
  }
  r.loop_searches = slam.counters().loop_searches;
  r.loop_closures = slam.counters().loop_closures;
  r.map_rebuilds = slam.counters().map_rebuilds;
  r.local_matches = slam.counters().local_matches;
  r.local_constraints = slam.counters().local_constraints;
  r.lines = slam.counters().lines;
  r.line_observations = slam.counters().line_observations;
  r.search_ms_total = search_ms;
  r.rebuild_ms_total = rebuild_ms;
  r.rebuild_ms_max = rebuild_ms_max;
  if (truth.empty()) return r;

  // ATE, aligned at the start pose: the map frame is the robot's true pose at its first
  // usable scan, where both trajectories start (no best-fit alignment).
  const Rigid2 align = truth.front();
  double sum2 = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double e = ((align * estimate[i]).translation() - truth[i].translation()).norm();
    sum2 += e * e;
    r.ate_max = std::max(r.ate_max, e);
  }
  r.ate_rmse = std::sqrt(sum2 / truth.size());
  double final_sum2 = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const auto& [node, relative] = from_node[i];
    const Rigid2 final_estimate = node < 0 ? relative : slam.pose_graph().pose(node) * relative;
    final_sum2 += ((align * final_estimate).translation() - truth[i].translation()).squaredNorm();
  }
  r.final_ate_rmse = std::sqrt(final_sum2 / truth.size());

  // Relative translational error over 1 m of true path (Kümmerle et al. 2009), mean.
  std::vector<double> along(truth.size(), 0.0);
  for (size_t i = 1; i < truth.size(); ++i) {
    along[i] = along[i - 1] + (truth[i].translation() - truth[i - 1].translation()).norm();
  }
  double rpe_sum = 0.0;
  int rpe_count = 0;
  size_t j = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    j = std::max(j, i);
    while (j < truth.size() && along[j] - along[i] < 1.0) ++j;
    if (j >= truth.size()) break;
    const Rigid2 true_delta = truth[i].inverse() * truth[j];
    const Rigid2 estimated_delta = estimate[i].inverse() * estimate[j];
    rpe_sum += (estimated_delta.inverse() * true_delta).translation().norm();
    ++rpe_count;
  }
  r.rpe_1m = rpe_count > 0 ? rpe_sum / rpe_count : 0.0;

  // Reconstruction: mean distance from occupied map cells to the nearest true wall.
  const std::vector<float> wall_distance = WallDistanceField(plan);
  const OccupancyGrid map = slam.Map();
  double distance_sum = 0.0;
  size_t occupied = 0, within = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.at(x, y) != kCellOccupied) continue;
      const Eigen::Vector2i cell = plan.geometry.CellOf(align * map.geometry.CellCenter(x, y));
      const double d = plan.geometry.Contains(cell.x(), cell.y())
                           ? wall_distance[plan.geometry.Index(cell.x(), cell.y())]
                           : 0.0;
      distance_sum += d;
      ++occupied;
      if (d <= 2.0 * map.resolution()) ++within;
    }
  }
  r.reconstruction_cm = occupied ? 100.0 * distance_sum / occupied : 0.0;
  r.occupied_within_2_cells = occupied ? static_cast<double>(within) / occupied : 0.0;
  return r;
}

// The single-seed ATE is chaotic (one bad match early on rotates all that follows), so
// several seeds are summarised by their means.
void PrintMeans(const std::string& scenario, const std::vector<Result>& all) {
  double ate = 0, ate_max = 0, rpe = 0, reconstruction = 0, median = 0, p99 = 0, final_ate = 0;
  double closures = 0, rebuilds = 0, amortised = 0;
  int n = 0;
  for (const Result& r : all) {
    if (r.scenario != scenario) continue;
    ate += r.ate_rmse;
    ate_max += r.ate_max;
    rpe += r.rpe_1m;
    reconstruction += r.reconstruction_cm;
    median += r.scan_ms_median;
    p99 += r.scan_ms_p99;
    amortised += r.scan_ms_mean;
    final_ate += r.final_ate_rmse;
    closures += r.loop_closures;
    rebuilds += r.map_rebuilds;
    ++n;
  }
  if (n == 0) return;
  std::printf(
      "%-15s mean of %d seeds | ATE rmse %.3f m max %.3f m, final trajectory %.3f m | RPE(1 m) "
      "%.3f m | recon %.2f cm | scan amortised %.3f ms median %.3f ms p99 %.3f ms | %.1f loop "
      "closures, %.1f rebuilds\n",
      scenario.c_str(), n, ate / n, ate_max / n, final_ate / n, rpe / n, reconstruction / n,
      amortised / n, median / n, p99 / n, closures / n, rebuilds / n);
  std::fflush(stdout);
}

// The entries of `only` that name no simulated case: with --logs, the logs to run.
std::vector<std::string> LogNamesIn(const std::vector<std::string>& only,
                                    const std::vector<Case>& cases) {
  std::vector<std::string> names;
  for (const std::string& name : only) {
    const bool simulated =
        std::any_of(cases.begin(), cases.end(), [&](const Case& c) { return c.name == name; });
    if (!simulated) names.push_back(name);
  }
  return names;
}

int ReportBadInput(const std::exception& e) {
  std::cerr << "mrslam-bench-slam: " << e.what() << "\n";
  return kExitBadInput;
}

int Main(int argc, char** argv) {
  CLI::App app{"mrslam-bench-slam: SLAM accuracy and speed along routes in simulated buildings"};
  std::string source_dir = MRSLAM_SOURCE_DIR;
  std::string scenarios_dir = source_dir + "/scenarios";
  std::string maps_dir = DataDirectory(source_dir + "/../shared") + "/maps";
  std::vector<std::string> only;
  std::vector<double> office_start;
  double seconds = 200.0;
  std::vector<uint64_t> seeds = {1};
  bool json = false;
  bool verbose = false;
  NoiseSwitches noise;
  bool no_laser_noise = false, no_odometry_noise = false;
  SlamOptions options;
  app.add_option("--scenarios-dir", scenarios_dir, "folder with office.png");
  app.add_option("--maps-dir", maps_dir,
                 "folder of real floor plans (default $MRSLAM_DATA_DIR/maps, else ../shared/maps)");
  app.add_option("--only", only,
                 "run only these cases: office, mit_building31, intel_lab, and with --logs the "
                 "logs by name (intel, aces, ...)")
      ->delimiter(',');
  std::string logs_dir;
  app.add_option("--logs", logs_dir,
                 "also run every CARMEN log in this folder, whole, with the default odometry "
                 "drift (e.g. ../shared/logs, or $MRSLAM_DATA_DIR/logs)");
  app.add_option("--office-start", office_start, "x y theta of the office start")->expected(3);
  app.add_option("--seconds", seconds, "simulated seconds per route (>= 180)");
  app.add_option("--seed,--seeds", seeds,
                 "world seeds (noise); several: one result per case and seed, then the means");
  app.add_option("--resolution", options.map.resolution, "finest map level, m per cell");
  app.add_option("--update-distance", options.map_update_distance, "map update gate, m");
  app.add_option("--update-angle", options.map_update_angle, "map update gate, rad");
  app.add_option("--levels", options.map.num_levels, "map levels (>= 3)");
  app.add_option("--hit", options.map.log_odds.hit_probability, "hit probability");
  app.add_option("--miss", options.map.log_odds.miss_probability, "miss probability");
  app.add_option("--max-log-odds", options.map.log_odds.max_log_odds, "upper clamp");
  app.add_option("--min-log-odds", options.map.log_odds.min_log_odds, "lower clamp");
  app.add_option("--occupied-log-odds", options.map.log_odds.occupied_log_odds, "export");
  app.add_option("--match-log-odds", options.map.log_odds.match_on_log_odds, "0/1");
  app.add_option("--fine-iterations", options.matcher.finest_iterations, "GN iterations");
  app.add_option("--scan-variance", options.scan_residual_variance, "prior scale");
  app.add_option("--miss-margin-constant", options.miss_margin_constant, "m");
  app.add_option("--miss-margin-fraction", options.miss_margin_fraction, "of range");
  app.add_option("--odom-t-fraction", options.odometry_translation_fraction, "");
  app.add_option("--odom-r-fraction", options.odometry_rotation_fraction, "");
  app.add_option("--odom-t-min", options.odometry_min_translation_stddev, "m");
  app.add_option("--odom-r-min", options.odometry_min_rotation_stddev, "rad");
  app.add_option("--max-insert-range", options.max_insert_range, "m");
  app.add_option("--blur", options.map.log_odds.match_blur, "0/1");
  app.add_option("--foreground-width", options.max_foreground_cluster_width,
                 "drop smaller foreground clusters, m (0: off)");
  app.add_option("--foreground-jump", options.foreground_cluster_jump, "m");
  app.add_option("--calibrate-odometry", options.calibrate_odometry, "0/1");
  app.add_option("--calibration-prior-rad", options.calibration_prior_rad, "rad");
  app.add_option("--calibration-prior-m", options.calibration_prior_m, "m");
  app.add_option("--range-weight", options.matcher.range_weight_scale, "per m");
  app.add_option("--loop-closure", options.loop_closure.enabled, "0/1 (default 1)");
  app.add_option("--loop-min-score", options.loop_closure.min_score, "");
  app.add_option("--loop-radius", options.loop_closure.search_radius, "m");
  app.add_option("--loop-gap", options.loop_closure.min_node_gap, "nodes");
  app.add_option("--loop-every", options.loop_closure.every_n_nodes, "nodes");
  app.add_option("--loop-info-scale", options.loop_closure.information_scale, "");
  app.add_option("--loop-max-stddev", options.loop_closure.max_translation_stddev, "m");
  app.add_option("--loop-half-width", options.loop_closure.submap_half_width, "nodes");
  app.add_option("--line-smoother", options.line_smoother.enabled, "0/1");
  app.add_option("--line-split-z", options.line_smoother.split_max_z, "");
  app.add_option("--line-split-chi2", options.line_smoother.split_max_chi2, "");
  app.add_option("--line-split-window", options.line_smoother.split_max_window, "");
  app.add_option("--line-end-guard", options.line_smoother.end_guard, "beams");
  app.add_option("--line-min-points", options.line_smoother.min_points, "");
  app.add_option("--line-min-length", options.line_smoother.min_length, "m");
  app.add_option("--local", options.local_constraints.enabled, "local constraints 0/1");
  app.add_option("--local-radius", options.local_constraints.search_radius, "m");
  app.add_option("--local-max", options.local_constraints.max_per_node, "per node");
  app.add_option("--local-gap", options.local_constraints.min_node_gap, "nodes");
  app.add_option("--local-info-scale", options.local_constraints.information_scale, "");
  app.add_option("--lines", options.line_landmarks.enabled, "wall landmarks 0/1");
  app.add_option("--lines-min-length", options.line_landmarks.min_length, "m");
  app.add_option("--lines-min-points", options.line_landmarks.min_points, "");
  app.add_option("--lines-max-angle", options.line_landmarks.max_angle, "rad");
  app.add_option("--lines-max-offset", options.line_landmarks.max_offset, "m");
  app.add_option("--lines-max-gap", options.line_landmarks.max_gap, "m");
  app.add_option("--lines-info-scale", options.line_landmarks.information_scale, "");
  app.add_option("--lines-min-angle-stddev", options.line_landmarks.min_angle_stddev, "rad");
  app.add_option("--lines-min-offset-stddev", options.line_landmarks.min_offset_stddev, "m");
  app.add_option("--local-fit-lines", options.local_constraints.matcher.fit_returns_to_lines,
                 "0/1");
  app.add_option("--local-min-overlap", options.local_constraints.matcher.min_overlap, "");
  app.add_option("--local-max-correction",
                 options.local_constraints.matcher.max_correction_distance, "m");
  app.add_option("--local-max-correction-angle",
                 options.local_constraints.matcher.max_correction_angle, "rad");
  app.add_option("--local-huber", options.local_constraints.matcher.huber_scale, "");
  app.add_option("--local-normal-radius", options.local_constraints.matcher.normal_radius, "m");
  app.add_option("--local-thickness", options.local_constraints.matcher.line_thickness_noise, "");
  app.add_option("--rebuild-interval", options.rebuild_min_node_interval, "nodes");
  app.add_option("--window-nodes", options.optimization_window_nodes, "0: whole graph");
  app.add_option("--full-interval", options.full_optimization_interval, "nodes");
  app.add_option("--robust-scale", options.pose_graph.robust_scale, "Cauchy");
  app.add_option("--graph-iterations", options.pose_graph.max_iterations, "per optimisation");
  app.add_option("--graph-min-step-m", options.pose_graph.min_translation_step, "m");
  app.add_option("--graph-min-step-rad", options.pose_graph.min_angle_step, "rad");
  app.add_option("--rebuild-min-translation", options.rebuild_min_translation, "m");
  app.add_option("--rebuild-min-angle", options.rebuild_min_angle, "rad");
  app.add_option("--node-t-stddev", options.node_translation_stddev, "m");
  app.add_option("--node-t-fraction", options.node_translation_fraction, "");
  app.add_option("--node-r-stddev", options.node_rotation_stddev, "rad");
  app.add_option("--node-r-fraction", options.node_rotation_fraction, "");
  app.add_option("--node-r-per-metre", options.node_rotation_per_metre, "rad/m");
  app.add_flag("--json", json, "print one JSON object");
  app.add_flag("--no-laser-noise", no_laser_noise, "exact ranges (default: simulator noise)");
  app.add_option("--laser-sigma-constant", noise.sigma_constant, "m (default: simulator's)");
  app.add_option("--laser-sigma-proportional", noise.sigma_proportional, "fraction of range");
  app.add_flag("--no-odometry-noise", no_odometry_noise, "exact odometry");
  app.add_flag("--verbose", verbose, "print the pose error every 2 s on stderr");
  app.add_option("--spin-every", spin_every_s, "turn in place a full turn every S s (0: off)");
  app.add_option("--spin-rate", spin_rate, "in-place turn rate for --spin-every, rad/s");
  app.add_option("--verbose-from", verbose_from, "with --verbose: every scan from here (s)");
  app.add_option("--verbose-to", verbose_to, "with --verbose: every scan until here (s)");
  CLI11_PARSE(app, argc, argv);
  noise.laser = !no_laser_noise;
  noise.odometry = !no_odometry_noise;

  std::vector<Case> cases;
  Case office{"office", scenarios_dir + "/office.png", 0.05, true, Rigid2(2.0, 3.0, 0.0)};
  cases.push_back(office);
  cases.push_back(
      {"mit_building31", maps_dir + "/mit_building31/building_31.yaml", 0.05, false, Rigid2()});
  cases.push_back({"intel_lab", maps_dir + "/intel_lab/intel.yaml", 0.1, false, Rigid2()});
  const std::vector<std::string> logs_only = LogNamesIn(only, cases);
  const bool run_logs = !logs_dir.empty() && (only.empty() || !logs_only.empty());
  if (only.empty()) only = {"office", "mit_building31"};
  if (office_start.size() == 3) {
    cases[0].start = Rigid2(office_start[0], office_start[1], office_start[2]);
  }

  nlohmann::json results = nlohmann::json::array();
  std::vector<Result> all;
  try {
    for (const Case& c : cases) {
      if (std::find(only.begin(), only.end(), c.name) == only.end()) continue;
      for (const uint64_t seed : seeds) {
        const Result r = RunCase(c, options, seconds, seed, noise, verbose);
        all.push_back(r);
        results.push_back(
            {{"scenario", r.scenario},
             {"seed", r.seed},
             {"ate_rmse_m", r.ate_rmse},
             {"ate_max_m", r.ate_max},
             {"rpe_1m_m", r.rpe_1m},
             {"reconstruction_error_cm", r.reconstruction_cm},
             {"occupied_within_2_cells", r.occupied_within_2_cells},
             {"scan_ms_mean", r.scan_ms_mean},
             {"scan_ms_median", r.scan_ms_median},
             {"scan_ms_p99", r.scan_ms_p99},
             {"duration_s", r.duration_s},
             {"distance_m", r.route_length_m},
             {"scans", r.scans},
             {"map_updates", r.map_updates},
             {"degenerate_scans", r.degenerate},
             {"rejected_matches", r.rejected},
             {"odometry_bias", {r.odometry_bias.x(), r.odometry_bias.y(), r.odometry_bias.z()}},
             {"final_ate_rmse_m", r.final_ate_rmse},
             {"loop_searches", r.loop_searches},
             {"loop_closures", r.loop_closures},
             {"map_rebuilds", r.map_rebuilds},
             {"local_matches", r.local_matches},
             {"local_constraints", r.local_constraints},
             {"wall_landmarks", r.lines},
             {"wall_observations", r.line_observations},
             {"loop_search_ms_total", r.search_ms_total},
             {"rebuild_ms_total", r.rebuild_ms_total},
             {"rebuild_ms_max", r.rebuild_ms_max},
             {"collisions", r.collisions}});
        if (!json) {
          std::printf(
              "%-15s seed %2lu %5.0f s %6.1f m | ATE rmse %.3f m max %.3f m | RPE(1 m) %.3f m | "
              "recon %.2f cm (%.1f%% within 2 cells) | scan amortised %.3f ms median %.3f ms p99 "
              "%.3f ms | "
              "%ld scans, %ld updates, %ld degenerate, %ld rejected, %d collisions | final ATE "
              "%.3f m | loop: %ld searches (%.0f ms), %ld closures, %ld rebuilds (%.0f ms, max "
              "%.1f ms) | local: %ld / %ld | walls: %ld seen %ld times\n",
              r.scenario.c_str(), static_cast<unsigned long>(r.seed), r.duration_s,
              r.route_length_m, r.ate_rmse, r.ate_max, r.rpe_1m, r.reconstruction_cm,
              100.0 * r.occupied_within_2_cells, r.scan_ms_mean, r.scan_ms_median, r.scan_ms_p99,
              static_cast<long>(r.scans), static_cast<long>(r.map_updates),
              static_cast<long>(r.degenerate), static_cast<long>(r.rejected), r.collisions,
              r.final_ate_rmse, static_cast<long>(r.loop_searches), r.search_ms_total,
              static_cast<long>(r.loop_closures), static_cast<long>(r.map_rebuilds),
              r.rebuild_ms_total, r.rebuild_ms_max, static_cast<long>(r.local_constraints),
              static_cast<long>(r.local_matches), static_cast<long>(r.lines),
              static_cast<long>(r.line_observations));
          std::fflush(stdout);
        }
      }
      if (!json && seeds.size() > 1) PrintMeans(c.name, all);
    }
    if (run_logs) {
      LogCaseOptions log_options{logs_dir, logs_only, seeds, !json, options};
      for (auto& row : RunLogCases(log_options)) results.push_back(std::move(row));
    }
  } catch (const InputError& e) {
    return ReportBadInput(e);
  } catch (const std::invalid_argument& e) {  // options that SlamProcessor refuses
    return ReportBadInput(e);
  }
  if (json) std::cout << nlohmann::json{{"results", results}}.dump() << "\n";
  return 0;
}

}  // namespace
}  // namespace slam
}  // namespace mrslam

int main(int argc, char** argv) { return mrslam::slam::Main(argc, argv); }
