#ifndef MRSLAM_RENDER_SCENE_H_
#define MRSLAM_RENDER_SCENE_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"

namespace mrslam::render {

// 8-bit RGBA; alpha 255 is opaque.
struct Color {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  uint8_t a = 255;
};

// One laser beam's end, in beam order.
struct Ray {
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  bool hit = true;  // false: no return, the end is at range_max
};

// One robot as drawn. Every position is in the world frame (the floor plan's), in metres.
struct RobotView {
  std::string name;
  Color color;
  Rigid2 pose;                         // true pose
  double radius = 0.177;               // m
  std::string label;                   // drawn next to the robot; the name when empty
  std::vector<Ray> rays;               // the last scan, beams in order
  std::vector<Eigen::Vector2d> trail;  // past positions, oldest first
  std::vector<Eigen::Vector2d> path;   // planned path, start first
  bool has_target = false;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
};

// A marked point, e.g. a frontier centroid; size_m is the marker's diameter.
struct PointMark {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double size_m = 0.1;
  Color color;
};

// Everything one frame shows. Plain data: the renderer reads it and keeps nothing but
// texture caches keyed by the revision counters.
struct Scene {
  // The merged map, placed in the world by world_from_merged. Drawn semi-transparent over
  // the floor plan: free light, occupied dark, unknown not at all.
  const OccupancyGrid* merged_map = nullptr;  // null: none yet
  Rigid2 world_from_merged;
  // Bump whenever *merged_map changes; the renderer re-uploads its texture only then.
  uint64_t merged_map_revision = 0;

  std::vector<RobotView> robots;
  std::vector<PointMark> frontiers;
  std::vector<PointMark> left_frontiers;  // frontiers no robot is sent to: crossed rings
  std::vector<std::string> header_lines;  // drawn top-left in the header band
};

}  // namespace mrslam::render

#endif  // MRSLAM_RENDER_SCENE_H_
