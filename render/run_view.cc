#include "render/run_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "render/renderer.h"

namespace mrslam::render {
namespace {

bool NearIdentity(const Rigid2& t) {
  return t.translation().norm() < 1e-6 && std::abs(t.angle()) < 1e-6;
}

}  // namespace

RunView::RunView(std::vector<RunRobot> robots, const RunViewOptions& options)
    : robots_(std::move(robots)), options_(options) {
  for (const RunRobot& r : robots_) tracks_[r.name];
}

RunView::RobotTrack* RunView::Track(const std::string& robot) {
  auto it = tracks_.find(robot);
  return it == tracks_.end() ? nullptr : &it->second;
}

const RunRobot* RunView::Robot(const std::string& name) const {
  for (const RunRobot& r : robots_) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

void RunView::SetTruePose(const std::string& robot, const Rigid2& pose) {
  RobotTrack* track = Track(robot);
  if (track == nullptr) return;
  track->pose = pose;
  if (track->trail.empty() ||
      (track->trail.back() - pose.translation()).norm() >= options_.trail_min_step_m) {
    track->trail.push_back(pose.translation());
  }
  if (track->trail.size() > options_.trail_max_points) {
    // Keep every other point: the shape survives, the memory stays bounded.
    std::vector<Eigen::Vector2d> thinned;
    thinned.reserve(track->trail.size() / 2 + 1);
    for (size_t i = 0; i < track->trail.size(); i += 2) thinned.push_back(track->trail[i]);
    thinned.push_back(track->trail.back());
    track->trail = std::move(thinned);
  }
}

void RunView::SetScan(const std::string& robot, double angle_min, double angle_increment,
                      double range_max, const std::vector<float>& ranges) {
  RobotTrack* track = Track(robot);
  if (track == nullptr) return;
  track->rays_body.clear();
  for (size_t i = 0; i < ranges.size(); ++i) {
    const double r = ranges[i];
    if (!std::isfinite(r) || r < 0.0) continue;
    const double a = angle_min + angle_increment * static_cast<double>(i);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    // A reading at range_max is the laser's "no return" (slam::IsNoReturn), not a wall there.
    if (r < range_max) {
      track->rays_body.push_back({r * dir, true});
    } else if (options_.draw_ray_misses) {
      track->rays_body.push_back({range_max * dir, false});
    }
  }
}

void RunView::SetState(const std::string& robot, const std::string& state) {
  if (RobotTrack* track = Track(robot)) track->state = state;
}

void RunView::SetPath(const std::string& robot, const std::vector<Eigen::Vector2d>& in_map) {
  if (RobotTrack* track = Track(robot)) track->path_map = in_map;
}

void RunView::SetTarget(const std::string& robot, const Eigen::Vector2d& in_map) {
  if (RobotTrack* track = Track(robot)) track->target_map = in_map;
}

void RunView::ClearTarget(const std::string& robot) {
  if (RobotTrack* track = Track(robot)) track->target_map.reset();
}

namespace {
// A frontier of n cells spans about n cells; half that reads well as a marker.
std::vector<double> MarkerSizes(size_t count, const std::vector<int>& sizes, double resolution) {
  std::vector<double> sizes_m;
  for (size_t i = 0; i < count; ++i) {
    const int cells = i < sizes.size() ? sizes[i] : 1;
    sizes_m.push_back(std::clamp(0.5 * cells * resolution, 0.12, 0.8));
  }
  return sizes_m;
}
}  // namespace

void RunView::SetFrontiers(const std::string& map, const std::vector<Eigen::Vector2d>& centroids,
                           const std::vector<int>& sizes, double resolution, double t) {
  FrontierSet set;
  set.map = map;
  set.t = t;
  set.centroids = centroids;
  set.sizes_m = MarkerSizes(centroids.size(), sizes, resolution);
  frontiers_[map] = std::move(set);
}

void RunView::SetLeftFrontiers(const std::string& map,
                               const std::vector<Eigen::Vector2d>& centroids,
                               const std::vector<int>& sizes, double resolution) {
  FrontierSet& set = frontiers_[map];
  set.map = map;
  set.left_centroids = centroids;
  // At least the robot's size, so that a left frontier stays visible next to a robot.
  set.left_sizes_m = MarkerSizes(centroids.size(), sizes, resolution);
  for (double& size : set.left_sizes_m) size = std::max(size, 2.0 * options_.robot_radius);
}

void RunView::SetMergedMap(OccupancyGrid grid, const std::string& owner) {
  merged_map_ = std::move(grid);
  merged_owner_ = owner;
  ++merged_revision_;
}

void RunView::SetTransforms(const std::vector<GroupTransform>& transforms) {
  transforms_ = transforms;
}

void RunView::NoteMergeAttempt(const std::string& map_a, const std::string& map_b, bool accepted,
                               const std::string& reason) {
  ++merge_attempts_;
  if (accepted) ++merge_accepted_;
  last_attempt_ = map_a + "-" + map_b + (accepted ? " accepted" : " rejected");
  if (!accepted && !reason.empty()) last_attempt_ += " (" + reason + ")";
}

std::string RunView::ReferenceOf(const std::string& group) const {
  if (Robot(group) != nullptr) return group;
  // Members as the merger lists them; "MERGED" (or an unknown owner) means every merged robot.
  std::vector<const GroupTransform*> members;
  for (const GroupTransform& t : transforms_) {
    if (t.valid && (t.group == group || group == "MERGED") && Robot(t.robot) != nullptr) {
      members.push_back(&t);
    }
  }
  if (members.empty()) {
    for (const GroupTransform& t : transforms_) {
      if (t.valid && Robot(t.robot) != nullptr) members.push_back(&t);
    }
  }
  for (const GroupTransform* m : members) {
    if (NearIdentity(m->map_to_global)) return m->robot;
  }
  std::string best;
  for (const GroupTransform* m : members) {
    if (best.empty() || m->robot < best) best = m->robot;
  }
  if (!best.empty()) return best;
  // Nothing known yet: the first robot in name order whose name starts the group's name.
  for (const RunRobot& r : robots_) {
    if (group.rfind(r.name + "_", 0) == 0 && (best.empty() || r.name < best)) best = r.name;
  }
  return best;
}

Rigid2 RunView::WorldFromMap(const std::string& map) const {
  const RunRobot* robot = Robot(ReferenceOf(map));
  return robot != nullptr ? robot->start : Rigid2::Identity();
}

std::vector<std::string> RunView::HeaderLines(double t) const {
  std::ostringstream first;
  char time[32];
  std::snprintf(time, sizeof(time), "t = %.1f s", t);
  first << time;
  // Next to the time, where a long line is not cut: the second line ends in the last attempt.
  size_t live = 0, left = 0;
  for (const FrontierSet* set : CurrentFrontierSets()) {
    live += set->centroids.size();
    left += set->left_centroids.size();
  }
  if (left > 0) first << "   frontiers: " << live << " live, " << left << " left (crossed rings)";
  for (const RunRobot& r : robots_) first << "   " << r.name << ": " << tracks_.at(r.name).state;

  std::ostringstream second;
  std::map<std::string, std::set<std::string>> groups;
  for (const GroupTransform& g : transforms_) {
    if (g.valid) groups[g.group].insert(g.robot);
  }
  std::string merged;
  for (const auto& [name, members] : groups) {
    if (members.size() < 2) continue;
    std::string joined;
    for (const std::string& m : members) joined += (joined.empty() ? "" : "+") + m;
    merged += (merged.empty() ? "" : ", ") + joined;
  }
  second << "merge: " << (merged.empty() ? "no group yet" : merged) << "   attempts "
         << merge_attempts_ << ", accepted " << merge_accepted_;
  if (!last_attempt_.empty()) second << "   last: " << last_attempt_;
  return {first.str(), second.str()};
}

std::vector<const RunView::FrontierSet*> RunView::CurrentFrontierSets() const {
  double newest = -1e300;
  for (const auto& [map, set] : frontiers_) newest = std::max(newest, set.t);
  std::vector<const FrontierSet*> current;
  for (const auto& [map, set] : frontiers_) {
    if (set.t >= newest - options_.frontier_max_age_s) current.push_back(&set);
  }
  return current;
}

// The current frontier sets, placed in the world.
void RunView::AddFrontierMarks(Scene* scene) const {
  for (const FrontierSet* current : CurrentFrontierSets()) {
    const FrontierSet& set = *current;
    const Rigid2 world_from_map = WorldFromMap(set.map);
    const auto place = [&](const std::vector<Eigen::Vector2d>& centroids,
                           const std::vector<double>& sizes_m, const Color& color,
                           std::vector<PointMark>* marks) {
      for (size_t i = 0; i < centroids.size(); ++i) {
        marks->push_back({world_from_map * centroids[i], sizes_m[i], color});
      }
    };
    place(set.centroids, set.sizes_m, kFrontierColor, &scene->frontiers);
    place(set.left_centroids, set.left_sizes_m, kLeftFrontierColor, &scene->left_frontiers);
  }
}

Scene RunView::BuildScene(double t) const {
  Scene scene;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RunRobot& r = robots_[i];
    const RobotTrack& track = tracks_.at(r.name);
    RobotView view;
    view.name = r.name;
    view.color = RobotPaletteColor(static_cast<int>(i));
    view.radius = options_.robot_radius;
    view.pose = track.pose.value_or(r.start);
    for (const Ray& ray : track.rays_body) view.rays.push_back({view.pose * ray.end, ray.hit});
    view.trail = track.trail;
    for (const auto& p : track.path_map) view.path.push_back(r.start * p);
    if (track.target_map) {
      view.has_target = true;
      view.target = r.start * *track.target_map;
    }
    scene.robots.push_back(std::move(view));
  }
  AddFrontierMarks(&scene);
  if (merged_map_) {
    scene.merged_map = &*merged_map_;
    scene.merged_map_revision = merged_revision_;
    scene.world_from_merged = WorldFromMap(merged_owner_);
  }
  scene.header_lines = HeaderLines(t);
  return scene;
}

}  // namespace mrslam::render
