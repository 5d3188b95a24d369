#ifndef MRSLAM_RENDER_RENDERER_H_
#define MRSLAM_RENDER_RENDERER_H_

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "common/occupancy_grid.h"
#include "render/scene.h"
#include "render/view.h"

namespace mrslam::render {

struct RendererOptions {
  ViewOptions view;                     // image size, margin, header band
  double ray_hit_alpha = 0.35;          // laser rays are drawn in the robot's colour at this alpha
  int ray_line_stride = 3;              // every n-th beam is drawn as a line (all hits as dots)
  double hit_point_px = 3.0;            // size of the dot at each laser hit (0: none)
  double scan_fan_alpha = 0.0;          // > 0: fill the swept area (costs ~3 ms per robot)
  double merged_free_alpha = 0.45;      // merged map overlay: free cells
  double merged_occupied_alpha = 0.85;  // merged map overlay: occupied cells
  double trail_width_px = 2.0;
  double path_width_px = 3.0;
  double font_scale = 0.55;  // Hershey simplex, for the header and the robot names
};

// Fixed colours (see README.md). Robots take palette colours in scenario order.
Color RobotPaletteColor(int index);
inline constexpr Color kBackgroundColor{225, 225, 225, 255};   // outside the floor plan
inline constexpr Color kFreeColor{255, 255, 255, 255};         // free floor
inline constexpr Color kWallColor{0, 0, 0, 255};               // true walls
inline constexpr Color kUnknownPlanColor{160, 160, 160, 255};  // floor plan's unknown cells
inline constexpr Color kMergedFreeColor{150, 200, 255, 255};   // alpha from the options
inline constexpr Color kMergedOccupiedColor{0, 40, 140, 255};
inline constexpr Color kRayMissColor{150, 150, 150, 255};
inline constexpr Color kFrontierColor{255, 0, 200, 255};
inline constexpr Color kLeftFrontierColor{230, 120, 0, 255};  // frontiers left: no robot goes
inline constexpr Color kHeaderColor{250, 250, 250, 255};

// Draws Scenes over one floor plan offscreen with OSMesa (software OpenGL: no display, no
// GPU), then writes the text with OpenCV's Hershey fonts. One OSMesa context per Renderer;
// use a Renderer from one thread only.
class Renderer {
 public:
  // Throws std::runtime_error when OSMesa cannot make a context, std::invalid_argument on an
  // empty floor plan or a bad image size.
  Renderer(const OccupancyGrid& floor_plan, const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const View& view() const { return view_; }

  // Draws a frame: an 8-bit BGR image of view().width() x view().height(), top row first.
  cv::Mat Render(const Scene& scene);

 private:
  struct Gl;
  void UploadMergedMap(const OccupancyGrid& grid);
  void DrawText(const Scene& scene, cv::Mat* image) const;

  RendererOptions options_;
  OccupancyGrid floor_plan_;
  View view_;
  std::unique_ptr<Gl> gl_;
  uint64_t merged_revision_ = 0;
  bool has_merged_texture_ = false;
};

// Writes an image as PNG (or whatever the extension says). Throws InputError naming the
// path when it cannot.
void SaveImage(const cv::Mat& image, const std::string& path);

}  // namespace mrslam::render

#endif  // MRSLAM_RENDER_RENDERER_H_
