#include "render/renderer.h"

// clang-format off
#include <GL/osmesa.h>
#include <GL/gl.h>
// clang-format on

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "common/errors.h"
#include "common/robot_palette.h"

namespace mrslam::render {
namespace {

enum class CellClass : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

CellClass Classify(int8_t value) {
  if (value < 0) return CellClass::kUnknown;
  return value >= 50 ? CellClass::kOccupied : CellClass::kFree;
}

// RGBA texels of a grid, pooled by `factor` cells per texel so that thin walls survive a
// view with fewer pixels than cells: in each block the "strongest" class wins.
std::vector<uint8_t> GridTexels(const OccupancyGrid& grid, int factor, const Color colors[3],
                                const CellClass priority[3], int* tex_w, int* tex_h) {
  *tex_w = (grid.width() + factor - 1) / factor;
  *tex_h = (grid.height() + factor - 1) / factor;
  std::vector<uint8_t> texels(static_cast<size_t>(*tex_w) * *tex_h * 4);
  int rank_of[3];
  for (int i = 0; i < 3; ++i) rank_of[static_cast<int>(priority[i])] = i;
  for (int ty = 0; ty < *tex_h; ++ty) {
    for (int tx = 0; tx < *tex_w; ++tx) {
      int best_rank = 3;
      for (int cy = ty * factor; cy < std::min(grid.height(), (ty + 1) * factor); ++cy) {
        const int8_t* row = &grid.cells[grid.geometry.Index(0, cy)];
        for (int cx = tx * factor; cx < std::min(grid.width(), (tx + 1) * factor); ++cx) {
          best_rank = std::min(best_rank, rank_of[static_cast<int>(Classify(row[cx]))]);
        }
      }
      const Color& c = colors[static_cast<int>(priority[std::min(best_rank, 2)])];
      uint8_t* t = &texels[(static_cast<size_t>(ty) * *tex_w + tx) * 4];
      t[0] = c.r;
      t[1] = c.g;
      t[2] = c.b;
      t[3] = c.a;
    }
  }
  return texels;
}

void SetColor(const Color& c, double alpha = -1.0) {
  glColor4ub(c.r, c.g, c.b, alpha < 0.0 ? c.a : static_cast<uint8_t>(std::lround(alpha * 255)));
}

void Disc(const Eigen::Vector2d& centre, double radius) {
  constexpr int kSegments = 40;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(centre.x(), centre.y());
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * M_PI * i / kSegments;
    glVertex2d(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  glEnd();
}

void Ring(const Eigen::Vector2d& centre, double radius) {
  constexpr int kSegments = 40;
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < kSegments; ++i) {
    const double a = 2.0 * M_PI * i / kSegments;
    glVertex2d(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  glEnd();
}

void Polyline(const std::vector<Eigen::Vector2d>& points) {
  glBegin(GL_LINE_STRIP);
  for (const auto& p : points) glVertex2d(p.x(), p.y());
  glEnd();
}

void TexturedQuad(GLuint texture, const Eigen::Vector2d& origin, double w, double h) {
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, texture);
  glColor4ub(255, 255, 255, 255);
  glBegin(GL_QUADS);
  glTexCoord2d(0, 0);
  glVertex2d(origin.x(), origin.y());
  glTexCoord2d(1, 0);
  glVertex2d(origin.x() + w, origin.y());
  glTexCoord2d(1, 1);
  glVertex2d(origin.x() + w, origin.y() + h);
  glTexCoord2d(0, 1);
  glVertex2d(origin.x(), origin.y() + h);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

cv::Scalar Bgr(const Color& c) { return cv::Scalar(c.b, c.g, c.r); }

// An orthographic projection onto the view's world extent, cleared to the background, with
// alpha blending on.
void BeginFrame(const View& view, int w, int h) {
  const double m_per_px = 1.0 / view.pixels_per_metre();
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(view.world_min().x(), view.world_min().x() + w * m_per_px, view.world_min().y(),
          view.world_min().y() + h * m_per_px, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(kBackgroundColor.r / 255.0f, kBackgroundColor.g / 255.0f,
               kBackgroundColor.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// The swept area as one light fan, every n-th beam as a line (a few hundred lines cost far
// less than all of them on llvmpipe and look the same), every hit as a dot.
void DrawLaser(const RobotView& robot, const RendererOptions& options) {
  const size_t stride = static_cast<size_t>(std::max(1, options.ray_line_stride));
  const Eigen::Vector2d origin = robot.pose.translation();
  if (options.scan_fan_alpha > 0.0) {
    SetColor(robot.color, options.scan_fan_alpha);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2d(origin.x(), origin.y());
    for (const Ray& ray : robot.rays) glVertex2d(ray.end.x(), ray.end.y());
    glEnd();
  }
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  for (size_t i = 0; i < robot.rays.size(); i += stride) {
    const Ray& ray = robot.rays[i];
    if (ray.hit) {
      SetColor(robot.color, options.ray_hit_alpha);
    } else {
      SetColor(kRayMissColor, 0.3);
    }
    glVertex2d(origin.x(), origin.y());
    glVertex2d(ray.end.x(), ray.end.y());
  }
  glEnd();
  if (options.hit_point_px > 0.0) {
    glPointSize(static_cast<float>(options.hit_point_px));
    SetColor(robot.color);
    glBegin(GL_POINTS);
    for (const Ray& ray : robot.rays) {
      if (ray.hit) glVertex2d(ray.end.x(), ray.end.y());
    }
    glEnd();
  }
}

// The trail, the planned path and the target as a ring with a cross.
void DrawTrailPathAndTarget(const RobotView& robot, const RendererOptions& options,
                            double m_per_px) {
  glLineWidth(static_cast<float>(options.trail_width_px));
  SetColor(robot.color, 0.6);
  Polyline(robot.trail);
  if (!robot.path.empty()) {
    glLineWidth(static_cast<float>(options.path_width_px));
    SetColor(robot.color);
    Polyline(robot.path);
  }
  if (robot.has_target) {
    const double r = std::max(robot.radius, 6.0 * m_per_px);
    glLineWidth(3.0f);
    SetColor(robot.color);
    Ring(robot.target, r);
    glBegin(GL_LINES);
    glVertex2d(robot.target.x() - r, robot.target.y() - r);
    glVertex2d(robot.target.x() + r, robot.target.y() + r);
    glVertex2d(robot.target.x() - r, robot.target.y() + r);
    glVertex2d(robot.target.x() + r, robot.target.y() - r);
    glEnd();
  }
}

// Live frontiers as discs, under the robots; frontiers left as crossed rings.
void DrawFrontiers(const Scene& scene, double m_per_px) {
  for (const PointMark& f : scene.frontiers) {
    SetColor(f.color, 0.8);
    Disc(f.position, std::max(0.5 * f.size_m, 2.0 * m_per_px));
  }
  // Frontiers left are crossed rings, so that they read apart from live ones without colour.
  glLineWidth(2.0f);
  for (const PointMark& f : scene.left_frontiers) {
    SetColor(f.color);
    const double r = std::max(0.5 * f.size_m, 4.0 * m_per_px);
    Ring(f.position, r);
    const Eigen::Vector2d d = Eigen::Vector2d(r, r) * M_SQRT1_2;
    const Eigen::Vector2d e(d.x(), -d.y());
    Polyline({f.position - d, f.position + d});
    Polyline({f.position - e, f.position + e});
  }
  glLineWidth(1.0f);
}

// The robot as a disc with an outline and a heading mark, at least a few pixels wide so that
// small robots on big maps stay visible.
void DrawRobot(const RobotView& robot, double m_per_px) {
  const double r = std::max(robot.radius, 5.0 * m_per_px);
  const Eigen::Vector2d c = robot.pose.translation();
  SetColor(robot.color, 1.0);
  Disc(c, r);
  glLineWidth(2.0f);
  SetColor(kWallColor);
  Ring(c, r);
  // The heading mark starts off-centre so that the centre pixel keeps the robot's colour.
  const Eigen::Vector2d heading(std::cos(robot.pose.angle()), std::sin(robot.pose.angle()));
  glLineWidth(3.0f);
  glBegin(GL_LINES);
  const Eigen::Vector2d a = c + 0.4 * r * heading;
  const Eigen::Vector2d b = c + r * heading;
  glVertex2d(a.x(), a.y());
  glVertex2d(b.x(), b.y());
  glEnd();
}

}  // namespace

Color RobotPaletteColor(int index) {
  const PaletteRgb c = RobotPaletteRgb(index);
  return {c.r, c.g, c.b, 255};
}

struct Renderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer;  // RGBA, bottom row first
  GLuint plan_texture = 0;
  GLuint merged_texture = 0;
  int max_texture = 0;
  // The merged texture's extent in the merged map's frame.
  Eigen::Vector2d merged_origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d merged_size = Eigen::Vector2d::Zero();

  void MakeCurrent(int w, int h) {
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
  void Upload(GLuint texture, const std::vector<uint8_t>& texels, int w, int h) {
    if (w > max_texture || h > max_texture) {
      throw std::runtime_error("render: a grid of " + std::to_string(w) + " x " +
                               std::to_string(h) + " exceeds the texture limit " +
                               std::to_string(max_texture));
    }
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
};

Renderer::Renderer(const OccupancyGrid& floor_plan, const RendererOptions& options)
    : options_(options),
      floor_plan_(floor_plan),
      view_(floor_plan.geometry, options.view),
      gl_(std::make_unique<Gl>()) {
  gl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  if (gl_->context == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  gl_->buffer.assign(static_cast<size_t>(view_.width()) * view_.height() * 4, 0);
  gl_->MakeCurrent(view_.width(), view_.height());
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &gl_->max_texture);
  glGenTextures(1, &gl_->plan_texture);
  glGenTextures(1, &gl_->merged_texture);

  const double px_per_cell = view_.pixels_per_metre() * floor_plan_.resolution();
  const int factor = std::max(1, static_cast<int>(std::floor(1.0 / px_per_cell)));
  const Color colors[3] = {kUnknownPlanColor, kFreeColor, kWallColor};
  const CellClass priority[3] = {CellClass::kOccupied, CellClass::kUnknown, CellClass::kFree};
  int tw = 0, th = 0;
  const std::vector<uint8_t> texels = GridTexels(floor_plan_, factor, colors, priority, &tw, &th);
  gl_->Upload(gl_->plan_texture, texels, tw, th);
}

Renderer::~Renderer() {
  if (gl_ && gl_->context != nullptr) {
    OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, view_.width(),
                      view_.height());
    glDeleteTextures(1, &gl_->plan_texture);
    glDeleteTextures(1, &gl_->merged_texture);
    OSMesaDestroyContext(gl_->context);
  }
}

void Renderer::UploadMergedMap(const OccupancyGrid& grid) {
  const double px_per_cell = view_.pixels_per_metre() * grid.resolution();
  const int factor = std::max(1, static_cast<int>(std::floor(1.0 / px_per_cell)));
  auto with_alpha = [](Color c, double alpha) {
    c.a = static_cast<uint8_t>(std::lround(std::clamp(alpha, 0.0, 1.0) * 255));
    return c;
  };
  const Color colors[3] = {Color{0, 0, 0, 0},
                           with_alpha(kMergedFreeColor, options_.merged_free_alpha),
                           with_alpha(kMergedOccupiedColor, options_.merged_occupied_alpha)};
  const CellClass priority[3] = {CellClass::kOccupied, CellClass::kFree, CellClass::kUnknown};
  int tw = 0, th = 0;
  const std::vector<uint8_t> texels = GridTexels(grid, factor, colors, priority, &tw, &th);
  gl_->Upload(gl_->merged_texture, texels, tw, th);
  gl_->merged_origin = grid.geometry.origin;
  gl_->merged_size = Eigen::Vector2d(grid.width(), grid.height()) * grid.resolution();
}

cv::Mat Renderer::Render(const Scene& scene) {
  const int w = view_.width();
  const int h = view_.height();
  gl_->MakeCurrent(w, h);
  if (scene.merged_map != nullptr && !scene.merged_map->empty() &&
      (!has_merged_texture_ || scene.merged_map_revision != merged_revision_)) {
    UploadMergedMap(*scene.merged_map);
    merged_revision_ = scene.merged_map_revision;
    has_merged_texture_ = true;
  }

  const double m_per_px = 1.0 / view_.pixels_per_metre();
  BeginFrame(view_, w, h);

  // True walls, opaque: no blending saves a read of every pixel.
  const GridGeometry& plan = floor_plan_.geometry;
  glDisable(GL_BLEND);
  TexturedQuad(gl_->plan_texture, plan.origin, plan.width * plan.resolution,
               plan.height * plan.resolution);
  glEnable(GL_BLEND);

  // Merged map, semi-transparent, placed in the world.
  if (scene.merged_map != nullptr && has_merged_texture_) {
    glPushMatrix();
    glTranslated(scene.world_from_merged.x(), scene.world_from_merged.y(), 0.0);
    glRotated(scene.world_from_merged.angle() * 180.0 / M_PI, 0.0, 0.0, 1.0);
    TexturedQuad(gl_->merged_texture, gl_->merged_origin, gl_->merged_size.x(),
                 gl_->merged_size.y());
    glPopMatrix();
  }

  DrawFrontiers(scene, m_per_px);

  // Laser rays, trails and paths, then targets, then the robots on top.
  for (const RobotView& robot : scene.robots) {
    if (!robot.rays.empty()) DrawLaser(robot, options_);
  }
  for (const RobotView& robot : scene.robots) DrawTrailPathAndTarget(robot, options_, m_per_px);
  for (const RobotView& robot : scene.robots) DrawRobot(robot, m_per_px);
  glFinish();

  cv::Mat rgba(h, w, CV_8UC4, gl_->buffer.data());
  cv::Mat flipped;
  cv::flip(rgba, flipped, 0);  // GL rows are bottom-up
  cv::Mat image;
  cv::cvtColor(flipped, image, cv::COLOR_RGBA2BGR);
  DrawText(scene, &image);
  return image;
}

void Renderer::DrawText(const Scene& scene, cv::Mat* image) const {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = options_.font_scale;
  if (view_.header_px() > 0) {
    cv::rectangle(*image, cv::Rect(0, 0, image->cols, view_.header_px()), Bgr(kHeaderColor),
                  cv::FILLED);
    cv::line(*image, cv::Point(0, view_.header_px() - 1),
             cv::Point(image->cols - 1, view_.header_px() - 1), Bgr({120, 120, 120, 255}), 1);
    int baseline = 0;
    const int line_h = cv::getTextSize("Ag", font, scale, 1, &baseline).height + baseline + 6;
    int y = line_h - baseline - 2;
    for (const std::string& line : scene.header_lines) {
      if (y > view_.header_px()) break;
      cv::putText(*image, line, cv::Point(8, y), font, scale, Bgr(kWallColor), 1, cv::LINE_AA);
      y += line_h;
    }
  }
  for (const RobotView& robot : scene.robots) {
    const std::string& text = robot.label.empty() ? robot.name : robot.label;
    const double r_px = std::max(robot.radius * view_.pixels_per_metre(), 5.0);
    const Eigen::Vector2d p = view_.ToPixel(robot.pose.translation());
    const cv::Point at(static_cast<int>(p.x() + r_px + 3), static_cast<int>(p.y() - r_px - 3));
    // A darker shade of the robot's colour stays legible on white floor, and a white halo
    // keeps it legible over walls and rays.
    const Color shade{static_cast<uint8_t>(robot.color.r * 0.7),
                      static_cast<uint8_t>(robot.color.g * 0.7),
                      static_cast<uint8_t>(robot.color.b * 0.7), 255};
    cv::putText(*image, text, at, font, scale, Bgr(kFreeColor), 4, cv::LINE_AA);
    cv::putText(*image, text, at, font, scale, Bgr(shade), 2, cv::LINE_AA);
  }
}

void SaveImage(const cv::Mat& image, const std::string& path) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot write image: " + e.what());
  }
  if (!ok) throw InputError(path + ": cannot write image");
}

}  // namespace mrslam::render
