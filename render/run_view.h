#ifndef MRSLAM_RENDER_RUN_VIEW_H_
#define MRSLAM_RENDER_RUN_VIEW_H_

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "render/scene.h"

namespace mrslam::render {

struct RunViewOptions {
  double trail_min_step_m = 0.05;   // a trail point is added once the robot moved this far
  size_t trail_max_points = 50000;  // older points are thinned out beyond this
  bool draw_ray_misses = true;      // beams without a return, grey, drawn to range_max
  double frontier_max_age_s = 5.0;  // frontier sets older than the newest by this are dropped
  double robot_radius = 0.177;      // m
};

// A robot of the run: its name and its true start pose in the world. Its map frame is that
// start pose (SLAM starts at the identity), so world = start * p for anything in its map.
struct RunRobot {
  std::string name;
  Rigid2 start;
};

// One entry of the merger's transform set: robot map frame -> its group's global frame.
struct GroupTransform {
  std::string robot;
  std::string group;
  bool valid = false;
  Rigid2 map_to_global;
};

// Collects what a run says (true poses, scans, paths, targets, frontiers, the merged map and
// its transforms) and turns it into Scenes. No LCM here: the mrslam-render process feeds it.
// Frames: robot map frame = its start pose in the world; a group's global frame is the map
// frame of its reference robot (the member whose transform is the identity, else the first
// in name order), so world = start(reference) * p. Unknown robot names are ignored.
class RunView {
 public:
  RunView(std::vector<RunRobot> robots, const RunViewOptions& options = {});

  const std::vector<RunRobot>& robots() const { return robots_; }

  void SetTruePose(const std::string& robot, const Rigid2& pose);
  // A scan in the robot's base frame; a range at or above range_max is a beam without a return,
  // drawn as a miss to range_max (or not at all without draw_ray_misses).
  void SetScan(const std::string& robot, double angle_min, double angle_increment, double range_max,
               const std::vector<float>& ranges);
  void SetState(const std::string& robot, const std::string& state);
  void SetPath(const std::string& robot, const std::vector<Eigen::Vector2d>& in_map_frame);
  void SetTarget(const std::string& robot, const Eigen::Vector2d& in_map_frame);
  void ClearTarget(const std::string& robot);
  // Frontier centroids of one map ("Jade" or a group such as "Jade_Luna"), in its frame;
  // sizes in cells.
  void SetFrontiers(const std::string& map, const std::vector<Eigen::Vector2d>& centroids,
                    const std::vector<int>& sizes, double resolution, double t);
  // The frontiers of that map that no robot is sent to (given up, unobservable, no path, too
  // narrow), drawn apart from the live ones; call after SetFrontiers of the same message.
  void SetLeftFrontiers(const std::string& map, const std::vector<Eigen::Vector2d>& centroids,
                        const std::vector<int>& sizes, double resolution);
  // owner: the (virtual) robot the merged map belongs to, e.g. "Jade_Luna" or "MERGED".
  void SetMergedMap(OccupancyGrid grid, const std::string& owner);
  void SetTransforms(const std::vector<GroupTransform>& transforms);
  void NoteMergeAttempt(const std::string& map_a, const std::string& map_b, bool accepted,
                        const std::string& reason);

  // The pose in the world of a map frame: a robot's or a group's (see the class comment).
  Rigid2 WorldFromMap(const std::string& map) const;

  // Everything as of simulation time t (s). The Scene points into this RunView's merged
  // map: keep the RunView alive and unchanged while rendering it.
  Scene BuildScene(double t) const;
  std::vector<std::string> HeaderLines(double t) const;

 private:
  struct RobotTrack {
    std::optional<Rigid2> pose;
    std::vector<Eigen::Vector2d> trail;
    std::vector<Ray> rays_body;  // in the robot's base frame
    std::vector<Eigen::Vector2d> path_map;
    std::optional<Eigen::Vector2d> target_map;
    std::string state = "waiting";
  };
  struct FrontierSet {
    std::string map;  // its key in frontiers_, the frame it is in
    std::vector<Eigen::Vector2d> centroids;
    std::vector<double> sizes_m;
    std::vector<Eigen::Vector2d> left_centroids;
    std::vector<double> left_sizes_m;
    double t = 0.0;
  };
  RobotTrack* Track(const std::string& robot);
  const RunRobot* Robot(const std::string& name) const;
  std::string ReferenceOf(const std::string& group) const;
  // The frontier sets not older than the newest by frontier_max_age_s.
  std::vector<const FrontierSet*> CurrentFrontierSets() const;
  void AddFrontierMarks(Scene* scene) const;

  std::vector<RunRobot> robots_;
  RunViewOptions options_;
  std::map<std::string, RobotTrack> tracks_;
  std::map<std::string, FrontierSet> frontiers_;
  std::optional<OccupancyGrid> merged_map_;
  std::string merged_owner_;
  uint64_t merged_revision_ = 0;
  std::vector<GroupTransform> transforms_;
  int merge_attempts_ = 0;
  int merge_accepted_ = 0;
  std::string last_attempt_;
};

}  // namespace mrslam::render

#endif  // MRSLAM_RENDER_RUN_VIEW_H_
