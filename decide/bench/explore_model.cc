#include "decide/bench/explore_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>

#include "nav/cost_map.h"
#include "nav/reachable_area.h"

namespace mrslam::decide {
namespace {

struct ModelRobot {
  std::string name;
  Rigid2 pose;
  OccupancyGrid map;
  std::vector<int8_t> evidence;  // hits +3, misses -1, clamped: 0 means never seen
  nav::Navigator navigator;
  double distance_m = 0.0;
};

// Casts one beam; returns the range to the first wall cell or robot disc (or range_max+1).
double CastBeam(const OccupancyGrid& plan, const Eigen::Vector2d& from, double angle,
                double range_max, const std::vector<ModelRobot>& robots, size_t self,
                double robot_radius) {
  const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
  double hit = range_max + 1.0;
  for (size_t j = 0; j < robots.size(); ++j) {
    if (j == self) continue;
    const Eigen::Vector2d rel = robots[j].pose.translation() - from;
    const double along = rel.dot(dir);
    if (along <= 0.0) continue;
    const double off_sq = rel.squaredNorm() - along * along;
    const double r_sq = robot_radius * robot_radius;
    if (off_sq > r_sq) continue;
    hit = std::min(hit, along - std::sqrt(r_sq - off_sq));
  }
  const double step = plan.resolution() * 0.5;
  for (double r = 0.0; r <= std::min(range_max, hit); r += step) {
    const Eigen::Vector2i c = plan.geometry.CellOf(from + r * dir);
    if (plan.ValueOr(c.x(), c.y(), kCellOccupied) >= 50) return r;
  }
  return hit;
}

// A tiny evidence mapper, like SLAM's log-odds: a robot seen once in passing is erased again
// once the cell is seen free a few times.
void Observe(OccupancyGrid& map, std::vector<int8_t>& evidence, size_t index, int delta) {
  int e = evidence[index];
  if (e == 0) e = delta > 0 ? 0 : 1;  // first sight of a free cell makes it free at once
  e = std::clamp(e + delta, -20, 20);
  if (e == 0) e = delta > 0 ? 1 : -1;
  evidence[index] = static_cast<int8_t>(e);
  map.cells[index] = e > 0 ? kCellOccupied : kCellFree;
}

void IntegrateBeam(OccupancyGrid& map, std::vector<int8_t>& evidence, const Eigen::Vector2d& from,
                   double angle, double range, double range_max) {
  const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
  const bool hit = range <= range_max;
  const double free_to = std::min(range, range_max);
  const double step = map.resolution() * 0.5;
  size_t last = static_cast<size_t>(-1);
  for (double r = 0.0; r < free_to; r += step) {
    const Eigen::Vector2i c = map.geometry.CellOf(from + r * dir);
    if (!map.geometry.Contains(c.x(), c.y())) return;
    const size_t index = map.geometry.Index(c.x(), c.y());
    if (index != last) Observe(map, evidence, index, -1);
    last = index;
  }
  if (hit) {
    const Eigen::Vector2i c = map.geometry.CellOf(from + range * dir);
    if (map.geometry.Contains(c.x(), c.y())) {
      Observe(map, evidence, map.geometry.Index(c.x(), c.y()), 3);
    }
  }
}

double KnownShareOf(const OccupancyGrid& map, const std::vector<uint8_t>& reachable,
                    size_t reachable_count) {
  size_t known = 0;
  for (size_t i = 0; i < map.cells.size(); ++i) {
    if (reachable[i] && map.cells[i] >= 0) ++known;
  }
  return reachable_count == 0 ? 0.0 : static_cast<double>(known) / reachable_count;
}

}  // namespace

ExploreModelResult RunExploreModel(const OccupancyGrid& floor_plan,
                                   const std::vector<ExploreModelRobot>& starts,
                                   const ExploreModelOptions& options) {
  ExploreModelResult result;
  const double radius = options.navigator.cost_map.robot_radius_m;
  nav::CostMapOptions truth_options;
  truth_options.robot_radius_m = radius;
  const nav::CostMap truth = nav::BuildCostMap(floor_plan, truth_options);
  std::vector<Eigen::Vector2d> start_points;
  for (const auto& s : starts) start_points.push_back(s.start.translation());
  const std::vector<uint8_t> reachable =
      nav::ReachableFreeArea(floor_plan, radius, start_points, options.reachable_rim_m);
  const size_t reachable_count = std::count(reachable.begin(), reachable.end(), 1);

  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> jitter(-options.start_jitter_m, options.start_jitter_m);
  std::vector<ModelRobot> robots;
  std::vector<std::string> names;
  for (const auto& s : starts) {
    Rigid2 start = s.start;
    if (options.seed != 0) {
      // One draw per statement, in the order GCC happened to use (arguments right to
      // left): argument order is the compiler's, and the runs must not depend on it.
      const double angle_jitter = 4.0 * jitter(rng);
      const double y_jitter = jitter(rng);
      const double x_jitter = jitter(rng);
      start = Rigid2(start.x() + x_jitter, start.y() + y_jitter, start.angle() + angle_jitter);
    }
    robots.push_back({s.name, start, OccupancyGrid(floor_plan.geometry, kCellUnknown),
                      std::vector<int8_t>(floor_plan.geometry.NumCells(), 0),
                      nav::Navigator(options.navigator), 0.0});
    names.push_back(s.name);
  }
  DeciderOptions decider_options = options.decider;
  decider_options.policy = options.policy;
  decider_options.cost_map = options.navigator.cost_map;
  Decider decider(names, decider_options);

  // Union-find of merged robots: merging only ever joins groups, as Algorithm 1 does.
  std::vector<int> parent(robots.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  const auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double cell_area = floor_plan.resolution() * floor_plan.resolution();

  const double fov = 240.0 * M_PI / 180.0;
  double last_decide = -1e9, last_map = -1e9;
  const int ticks = static_cast<int>(std::ceil(options.time_limit_s / options.tick_s));
  for (int tick = 0; tick <= ticks; ++tick) {
    const double t = tick * options.tick_s;
    // Sense and map.
    std::vector<std::vector<Eigen::Vector2d>> scans(robots.size());
    for (size_t i = 0; i < robots.size(); ++i) {
      ModelRobot& r = robots[i];
      for (int b = 0; b < options.laser_beams; ++b) {
        const double a = -fov / 2 + fov * b / (options.laser_beams - 1);
        const double world_angle = r.pose.angle() + a;
        const double range = CastBeam(floor_plan, r.pose.translation(), world_angle,
                                      options.laser_range_m, robots, i, radius);
        IntegrateBeam(r.map, r.evidence, r.pose.translation(), world_angle, range,
                      options.laser_range_m);
        if (range <= options.laser_range_m)
          scans[i].emplace_back(range * std::cos(a), range * std::sin(a));
      }
    }
    // Coverage.
    OccupancyGrid union_map(floor_plan.geometry, kCellUnknown);
    for (const auto& r : robots) {
      for (size_t c = 0; c < r.map.cells.size(); ++c) {
        if (r.map.cells[c] >= 0) union_map.cells[c] = r.map.cells[c];
      }
    }
    result.coverage = KnownShareOf(union_map, reachable, reachable_count);
    if (result.t90_s < 0.0 && result.coverage >= 0.9) result.t90_s = t;

    // Merging and decisions.
    if (t - last_decide >= options.decide_period_s - 1e-9) {
      last_decide = t;
      for (size_t i = 0; i < robots.size(); ++i) {
        for (size_t j = i + 1; j < robots.size(); ++j) {
          if (find(i) == find(j)) continue;
          size_t shared = 0;
          for (size_t c = 0; c < robots[i].map.cells.size(); ++c) {
            shared += robots[i].map.cells[c] >= 0 && robots[j].map.cells[c] >= 0;
          }
          if (shared * cell_area >= options.merge_overlap_m2) parent[find(i)] = find(j);
        }
      }
      std::vector<MapGroup> groups;
      for (size_t i = 0; i < robots.size(); ++i) {
        if (find(i) != static_cast<int>(i)) continue;
        MapGroup group;
        std::vector<const OccupancyGrid*> maps;
        for (size_t j = 0; j < robots.size(); ++j) {
          if (find(j) != static_cast<int>(i)) continue;
          group.name += (group.name.empty() ? "" : "_") + robots[j].name;
          group.members.push_back({robots[j].name, Rigid2::Identity()});
          maps.push_back(&robots[j].map);
        }
        if (maps.size() == 1) {
          group.grid = *maps.front();
        } else {
          group.grid = OccupancyGrid(floor_plan.geometry, kCellUnknown);
          for (size_t c = 0; c < group.grid.cells.size(); ++c) {
            for (const OccupancyGrid* m : maps) {
              const int8_t v = m->cells[c];
              if (v >= 50) {
                group.grid.cells[c] = kCellOccupied;
              } else if (v >= 0 && group.grid.cells[c] < 0) {
                group.grid.cells[c] = kCellFree;
              }
            }
          }
        }
        groups.push_back(std::move(group));
      }
      for (auto& r : robots) decider.ReportPose(r.name, r.pose, t);
      const RoundResult round = decider.Decide(t, groups);
      if (options.verbose) {
        std::fprintf(stderr, "t=%.0f cov=%.3f groups=%zu frontiers=%d", t, result.coverage,
                     groups.size(), round.num_frontiers);
        for (const auto& c : round.commands) {
          std::fprintf(stderr, " %s->%lld%s(%s)", c.robot.c_str(),
                       static_cast<long long>(c.target_id), c.cancel ? "C" : "",
                       BranchName(c.branch));
        }
        for (const auto& r : robots) {
          std::fprintf(stderr, " |%s %.1f,%.1f", r.name.c_str(), r.pose.x(), r.pose.y());
        }
        std::fprintf(stderr, "\n");
      }
      for (const TargetCommand& c : round.commands) {
        for (auto& r : robots) {
          if (r.name != c.robot) continue;
          if (c.cancel) {
            r.navigator.CancelTarget(c.target_id);
          } else {
            r.navigator.SetTarget(c.target_id, c.point, t);
          }
        }
      }
      if (round.finished) {
        result.finished = true;
        result.reason = round.reason;
        result.time_s = t;
        break;
      }
    }
    // Navigate and move.
    const bool new_maps = t - last_map >= options.map_period_s - 1e-9;
    if (new_maps) last_map = t;
    for (size_t i = 0; i < robots.size(); ++i) {
      ModelRobot& r = robots[i];
      if (new_maps) r.navigator.UpdateMap(r.map);
      r.navigator.UpdatePose(r.pose, t);
      r.navigator.UpdateScan(scans[i], t);
      const nav::NavOutput out = r.navigator.Step(t);
      RobotReport report;
      report.state = out.status.state;
      report.drest = out.status.drest;
      report.mapkno = out.status.mapkno;
      report.dtrav = out.status.dtrav;
      report.has_target = out.status.has_target;
      report.target_id = out.status.target_id;
      report.target = out.status.target;
      report.outcome = out.status.outcome;
      decider.ReportStatus(r.name, report, t);
      const double theta = r.pose.angle() + out.command.angular * options.tick_s / 2;
      const Rigid2 next(r.pose.x() + out.command.linear * options.tick_s * std::cos(theta),
                        r.pose.y() + out.command.linear * options.tick_s * std::sin(theta),
                        r.pose.angle() + out.command.angular * options.tick_s);
      // Refuse moves into walls or other robots (the physics would stop them).
      const Eigen::Vector2i c = floor_plan.geometry.CellOf(next.translation());
      bool blocked = !truth.Contains(c.x(), c.y()) ||
                     truth.Clearance(c.x(), c.y()) < radius - 0.5 * floor_plan.resolution();
      for (size_t j = 0; j < robots.size() && !blocked; ++j) {
        if (j == i) continue;
        const double now = (r.pose.translation() - robots[j].pose.translation()).norm();
        const double then = (next.translation() - robots[j].pose.translation()).norm();
        blocked = then < 2 * radius && then < now;
      }
      if (blocked) {
        ++result.collisions;
        r.pose = Rigid2(r.pose.translation(), next.angle());
      } else {
        r.distance_m += (next.translation() - r.pose.translation()).norm();
        r.pose = next;
      }
    }
    result.time_s = t;
  }
  double sum = 0.0;
  for (const auto& r : robots) {
    result.distance_m += r.distance_m;
    const double own = KnownShareOf(r.map, reachable, reachable_count);
    result.robot_coverage.push_back(own);
    sum += own;
  }
  result.overlap = sum - 1.0;
  return result;
}

}  // namespace mrslam::decide
