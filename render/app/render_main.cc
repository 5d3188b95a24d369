// mrslam-render SCENARIO --robots A,B --out DIR [--every N] [--video]: draws the run
// offscreen (OSMesa) as a lockstep participant named "render". A thin shell: LCM in,
// render::RunView and render::Renderer, PNG/AVI out. See render/README.md.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mrslam/frontier_set_t.hpp>
#include <mrslam/laser_scan_t.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <mrslam/merge_attempt_t.hpp>
#include <mrslam/nav_target_t.hpp>
#include <mrslam/occupancy_grid_t.hpp>
#include <mrslam/odometry_t.hpp>
#include <mrslam/path2d_t.hpp>
#include <mrslam/robot_status_t.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"
#include "datasets/log_team.h"
#include "lcmio/channels.h"
#include "lcmio/grid_message.h"
#include "lcmio/node.h"
#include "render/app/render_options.h"
#include "render/renderer.h"
#include "render/run_view.h"
#include "render/video_recorder.h"
#include "sim/scenario/scenario.h"

namespace mrslam::render {
namespace {

namespace fs = std::filesystem;

void Validate(const RenderProcessOptions& options) {
  if (!(options.every_s > 0.0)) throw InputError("--every: expected a value > 0");
  if (!(options.video_period_s > 0.0)) throw InputError("--video-period: expected a value > 0");
  if (!(options.video_fps > 0.0)) throw InputError("--video-fps: expected a value > 0");
  if (options.width_px < 64 || options.width_px > 8192) {
    throw InputError("--width: expected 64 to 8192 pixels");
  }
}

std::vector<RunRobot> SelectRobots(const sim::Scenario& scenario, const std::string& list) {
  std::vector<RunRobot> robots;
  if (list.empty()) {
    for (const auto& r : scenario.robots) robots.push_back({r.name, r.start});
    return robots;
  }
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const sim::ScenarioRobot* found = nullptr;
    for (const auto& r : scenario.robots) {
      if (r.name == name) found = &r;
    }
    if (found == nullptr) {
      throw InputError("--robots: '" + name + "' is not a robot of " + scenario.path);
    }
    for (const auto& r : robots) {
      if (r.name == name) throw InputError("--robots: '" + name + "' appears twice");
    }
    robots.push_back({found->name, found->start});
  }
  if (robots.empty()) throw InputError("--robots: expected at least one robot name");
  return robots;
}

std::string SnapshotName(double t, double every_s) {
  char name[64];
  if (std::abs(every_s - std::round(every_s)) < 1e-9) {
    std::snprintf(name, sizeof(name), "snap_%05lld.png", static_cast<long long>(std::llround(t)));
  } else {
    std::snprintf(name, sizeof(name), "snap_%08.2f.png", t);
  }
  return name;
}

class RenderProcess {
 public:
  RenderProcess(const sim::Scenario& scenario, std::vector<RunRobot> robots,
                const RenderProcessOptions& options, lcmio::Node* node)
      : options_(options), node_(node), resolution_(scenario.floor_plan.resolution()) {
    RunViewOptions view_options;
    view_options.robot_radius = scenario.robot.radius;
    run_ = std::make_unique<RunView>(std::move(robots), view_options);
    RendererOptions renderer_options;
    renderer_options.view.width_px = options.width_px;
    renderer_ = std::make_unique<Renderer>(scenario.floor_plan, renderer_options);
    fs::create_directories(fs::path(options.out_dir) / "snapshots");
    if (options.video) {
      VideoRecorderOptions video_options;
      video_options.frames_per_second = options.video_fps;
      const std::string stem = (fs::path(options.out_dir) / "run").string();
      video_ = OpenRunVideo(stem, cv::Size(renderer_->view().width(), renderer_->view().height()),
                            video_options);
    }
    Subscribe();
  }

  // Draws DIR/final.png and closes the video; prints the frame timings.
  void Finish() {
    const double t = node_->utime() * 1e-6;
    const cv::Mat frame = RenderFrame(t);
    SaveImage(frame, (fs::path(options_.out_dir) / "final.png").string());
    if (video_) {
      video_->Add(frame);
      video_->Close();
    }
    // The first frame includes compiling llvmpipe's shaders, so it is reported apart.
    const int warm = frames_ - 1;
    std::cerr << "mrslam-render: " << frames_ << " frames, " << snapshots_ << " snapshots"
              << (video_ ? ", " + std::to_string(video_->frames()) + " video frames (" +
                               video_->backend() + ")"
                         : "")
              << ", " << renderer_->view().width() << "x" << renderer_->view().height()
              << " px: first frame " << first_frame_ms_ << " ms, then mean "
              << (warm > 0 ? (render_ms_ - first_frame_ms_) / warm : 0.0) << " ms per frame\n";
  }

 private:
  void Subscribe() {
    for (const RunRobot& robot : run_->robots()) SubscribeRobot(robot.name);
    SubscribeTeam();
    node_->OnTick([this](const mrslam::clock_tick_t& tick) { OnTick(tick.utime * 1e-6); });
  }

  // The channels of one robot: its true pose, scan, state, path and target.
  void SubscribeRobot(const std::string& r) {
    node_->Subscribe<mrslam::odometry_t>(
        lcmio::GroundTruthChannel(r), [this, r](const mrslam::odometry_t& m) {
          if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.theta)) {
            throw InputError(lcmio::GroundTruthChannel(r) + ": non-finite pose");
          }
          run_->SetTruePose(r, Rigid2(m.x, m.y, m.theta));
        });
    node_->Subscribe<mrslam::laser_scan_t>(
        lcmio::ScanChannel(r), [this, r](const mrslam::laser_scan_t& m) {
          run_->SetScan(r, m.angle_min, m.angle_increment, m.range_max, m.ranges);
        });
    node_->Subscribe<mrslam::robot_status_t>(lcmio::StatusChannel(r),
                                             [this, r](const mrslam::robot_status_t& m) {
                                               run_->SetState(r, lcmio::RobotStateName(m.state));
                                             });
    node_->Subscribe<mrslam::path2d_t>(lcmio::PathChannel(r), [this, r](const mrslam::path2d_t& m) {
      std::vector<Eigen::Vector2d> points;
      const size_t n = std::min(m.xs.size(), m.ys.size());
      for (size_t i = 0; i < n; ++i) points.emplace_back(m.xs[i], m.ys[i]);
      run_->SetPath(r, points);
    });
    node_->Subscribe<mrslam::nav_target_t>(lcmio::TargetChannel(r),
                                           [this, r](const mrslam::nav_target_t& m) {
                                             if (m.cancel) {
                                               run_->ClearTarget(r);
                                             } else {
                                               run_->SetTarget(r, Eigen::Vector2d(m.x, m.y));
                                             }
                                           });
  }

  // The channels shared by the team: frontiers, merged map, map transforms and merge attempts.
  void SubscribeTeam() {
    node_->Subscribe<mrslam::frontier_set_t>(
        lcmio::kFrontiersChannel, [this](const mrslam::frontier_set_t& m) { OnFrontiers(m); });
    node_->Subscribe<mrslam::occupancy_grid_t>(
        lcmio::kMergedMapChannel, [this](const mrslam::occupancy_grid_t& m) {
          run_->SetMergedMap(lcmio::GridFromMessage(m, lcmio::kMergedMapChannel), m.robot);
        });
    node_->Subscribe<mrslam::map_transform_set_t>(
        lcmio::kMapTransformsChannel,
        [this](const mrslam::map_transform_set_t& m) { OnTransforms(m); });
    node_->Subscribe<mrslam::merge_attempt_t>(
        lcmio::kMergeAttemptChannel, [this](const mrslam::merge_attempt_t& m) {
          run_->NoteMergeAttempt(m.map_a, m.map_b, m.accepted, m.reason);
        });
  }

  // The offered frontiers, then those left, each as centroids and cell counts.
  void OnFrontiers(const mrslam::frontier_set_t& m) {
    std::vector<Eigen::Vector2d> centroids, left;
    std::vector<int> sizes, left_sizes;
    const auto unpack = [](const std::vector<float>& xs, const std::vector<float>& ys,
                           const std::vector<int32_t>& cells, std::vector<Eigen::Vector2d>* points,
                           std::vector<int>* counts) {
      const size_t n = std::min({xs.size(), ys.size(), cells.size()});
      for (size_t i = 0; i < n; ++i) {
        points->emplace_back(xs[i], ys[i]);
        counts->push_back(cells[i]);
      }
    };
    unpack(m.xs, m.ys, m.sizes, &centroids, &sizes);
    unpack(m.left_xs, m.left_ys, m.left_sizes, &left, &left_sizes);
    run_->SetFrontiers(m.map, centroids, sizes, resolution_, m.utime * 1e-6);
    run_->SetLeftFrontiers(m.map, left, left_sizes, resolution_);
  }

  void OnTransforms(const mrslam::map_transform_set_t& m) {
    std::vector<GroupTransform> transforms;
    for (const auto& t : m.transforms) {
      GroupTransform g;
      g.robot = t.robot;
      g.group = t.group;
      g.valid = t.valid && std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.theta);
      if (g.valid) g.map_to_global = Rigid2(t.x, t.y, t.theta);
      transforms.push_back(g);
    }
    run_->SetTransforms(transforms);
  }

  void OnTick(double t) {
    constexpr double kSlack = 1e-6;  // ticks are integer microseconds
    const bool snapshot = t + kSlack >= next_snapshot_s_;
    const bool video_frame = video_ && t + kSlack >= next_video_s_;
    if (!snapshot && !video_frame) return;
    const cv::Mat frame = RenderFrame(t);
    if (snapshot) {
      SaveImage(
          frame,
          (fs::path(options_.out_dir) / "snapshots" / SnapshotName(t, options_.every_s)).string());
      ++snapshots_;
      while (next_snapshot_s_ <= t + kSlack) next_snapshot_s_ += options_.every_s;
    }
    if (video_frame) {
      video_->Add(frame);
      while (next_video_s_ <= t + kSlack) next_video_s_ += options_.video_period_s;
    }
  }

  cv::Mat RenderFrame(double t) {
    const auto start = std::chrono::steady_clock::now();
    const cv::Mat frame = renderer_->Render(run_->BuildScene(t));
    render_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (frames_ == 0) first_frame_ms_ = render_ms_;
    ++frames_;
    return frame;
  }

  RenderProcessOptions options_;
  lcmio::Node* node_;
  double resolution_;
  std::unique_ptr<RunView> run_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoRecorder> video_;
  double next_snapshot_s_ = 0.0;
  double next_video_s_ = 0.0;
  double render_ms_ = 0.0;
  double first_frame_ms_ = 0.0;
  int frames_ = 0;
  int snapshots_ = 0;
};

}  // namespace
}  // namespace mrslam::render

int main(int argc, char** argv) {
  CLI::App app{"mrslam-render: offscreen snapshots (and a video) of a run, drawn with OSMesa"};
  std::string scenario_path;
  std::string robots;
  std::optional<double> every, video_period, video_fps;
  std::optional<int> width;
  bool video = false;
  mrslam::render::RenderProcessOptions options;
  mrslam::lcmio::NodeOptions node_options;
  app.add_option("scenario", scenario_path, "scenario YAML (floor plan, robots, render:)")
      ->required();
  app.add_option("--robots", robots, "comma-separated robot names (default: all)");
  app.add_option("--out", options.out_dir,
                 "output directory (snapshots/, final.png, run.mp4 or run.avi)")
      ->required();
  app.add_option("--every", every, "simulated seconds between snapshots (default 10)");
  app.add_flag("--video", video,
               "also write DIR/run.mp4 (H.264; DIR/run.avi, Motion-JPEG, without it)");
  app.add_option("--video-period", video_period, "simulated seconds per video frame (default 1)");
  app.add_option("--video-fps", video_fps, "video playback rate (default 10)");
  app.add_option("--width", width, "image width in pixels (default 1024)");
  mrslam::lcmio::AddNodeOptions(app, &node_options);
  CLI11_PARSE(app, argc, argv);
  try {
    // Log robots: their starts from the logs, the reference map as the floor plan.
    const mrslam::sim::Scenario scenario = mrslam::datasets::LoadScenarioWithLogs(scenario_path);
    mrslam::Section section(scenario.path, "render", scenario.render);
    const std::string out_dir = options.out_dir;
    options = mrslam::render::ReadRenderOptions(section);
    options.out_dir = out_dir;
    if (every) options.every_s = *every;
    if (video) options.video = true;
    if (video_period) options.video_period_s = *video_period;
    if (video_fps) options.video_fps = *video_fps;
    if (width) options.width_px = *width;
    mrslam::render::Validate(options);
    std::vector<mrslam::render::RunRobot> names = mrslam::render::SelectRobots(scenario, robots);
    std::error_code error;
    std::filesystem::create_directories(std::filesystem::path(options.out_dir) / "snapshots",
                                        error);
    if (error)
      throw mrslam::InputError("--out: cannot create " + options.out_dir + ": " + error.message());
    if (node_options.name.empty()) node_options.name = "render";
    mrslam::lcmio::Node node(node_options);
    mrslam::render::RenderProcess process(scenario, std::move(names), options, &node);
    const int code = node.Run();
    process.Finish();
    return code;
  } catch (const mrslam::InputError& e) {
    std::cerr << "mrslam-render: " << e.what() << "\n";
    return mrslam::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mrslam-render: " << e.what() << "\n";
    return 1;
  }
}
