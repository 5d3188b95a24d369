// mrslam-render on LCM next to mrslam-sim (wandering robots), inside this binary's own
// network namespace: snapshots, final.png and the video appear and show the robots.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "render/renderer.h"
#include "render/view.h"
#include "sim/scenario/scenario.h"
#include "tests/render/fake_run.h"

namespace {

namespace fs = std::filesystem;

std::string Bin(const std::string& name) { return std::string(MRSLAM_BINARY_DIR) + "/bin/" + name; }

int CountColor(const cv::Mat& image, const mrslam::render::Color& c) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b px = image.at<cv::Vec3b>(y, x);
      if (px == cv::Vec3b(c.b, c.g, c.r)) ++n;
    }
  }
  return n;
}

TEST_CASE("mrslam-render follows a lockstep run and writes snapshots, final.png and a video") {
  const std::string scenario_path = std::string(MRSLAM_SOURCE_DIR) + "/scenarios/small.yaml";
  const std::string out =
      (fs::temp_directory_path() / ("mrslam_render_e2e_" + std::to_string(getpid()))).string();
  fs::remove_all(out);
  fs::create_directories(out);
  // One script inside a private network namespace (tools/netns-run sets MRSLAM_LCM_URL):
  // the renderer and the fake merge/decide/nav publisher first, then the sim, which waits for
  // the renderer; SIGTERM once the sim is done.
  // A renderer that ignores SIGTERM is killed after 30 s and the test fails on its code.
  {
    std::ofstream script(out + "/run.sh");
    script
        << "render=" << Bin("mrslam-render") << "\n"
        << "sim=" << Bin("mrslam-sim") << "\n"
        << "\"$render\" " << scenario_path << " --robots Jade,Luna,Mars --out " << out
        << " --every 5 --video --lcm-url=\"$MRSLAM_LCM_URL\" --run-id=1 2> " << out
        << "/render.log &\n"
        << "rp=$!\n"
        << Bin("render_fake_publisher") << " " << scenario_path << " 1 &\n"
        << "fp=$!\n"
        << "\"$sim\" " << scenario_path << " --controller=wander --expect=render"
        << " --lcm-url=\"$MRSLAM_LCM_URL\" --run-id=1 --time-limit=12 --summary=" << out
        << "/summary.json > " << out << "/sim.log 2>&1\n"
        << "echo $? > " << out << "/sim.rc\n"
        << "kill -TERM $fp\n"
        << "kill -TERM $rp\n"
        << "i=0; while kill -0 $rp 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done\n"
        << "kill -KILL $rp 2>/dev/null\n"
        << "wait $rp; echo $? > " << out << "/render.rc\n"
        << "wait $fp\n";
  }
  // Already inside a namespace when the shared main put us there (MRSLAM_LCM_URL is set).
  const std::string netns = std::getenv("MRSLAM_LCM_URL") != nullptr
                                ? std::string()
                                : std::string(MRSLAM_SOURCE_DIR) + "/tools/netns-run ";
  const std::string command = netns + "sh " + out + "/run.sh";
  const int status = std::system(command.c_str());
  CHECK(WIFEXITED(status));
  auto read_code = [&](const std::string& name) {
    std::ifstream in(out + "/" + name);
    int code = -1;
    in >> code;
    return code;
  };
  // The wanderer never finishes, so the sim stops at the time limit (exit code 0).
  CHECK(read_code("sim.rc") == 0);
  CHECK(read_code("render.rc") == 0);

  // Snapshots every 5 s of simulation time from t = 0, then the final image.
  for (const char* name : {"snap_00000.png", "snap_00005.png", "snap_00010.png"}) {
    INFO(name);
    CHECK(fs::exists(out + "/snapshots/" + name));
  }
  CHECK_FALSE(fs::exists(out + "/snapshots/snap_00015.png"));
  REQUIRE(fs::exists(out + "/final.png"));
  const cv::Mat final_image = cv::imread(out + "/final.png", cv::IMREAD_COLOR);
  const cv::Mat first = cv::imread(out + "/snapshots/snap_00000.png", cv::IMREAD_COLOR);
  REQUIRE(!final_image.empty());
  REQUIRE(first.size() == final_image.size());
  CHECK(final_image.cols == 1024);
  CHECK(cv::norm(first, final_image, cv::NORM_INF) > 0.0);  // the robots moved

  // Each robot's disc is drawn in its colour at its final true pose (from the sim).
  std::ifstream summary_in(out + "/summary.json");
  nlohmann::json summary;
  summary_in >> summary;
  const mrslam::sim::Scenario scenario = mrslam::sim::LoadScenario(scenario_path);
  mrslam::render::View view(scenario.floor_plan.geometry, mrslam::render::ViewOptions{});
  REQUIRE(summary["robots"].size() == 3);
  for (int i = 0; i < 3; ++i) {
    const auto& robot = summary["robots"][i];
    INFO("robot " << robot["name"]);
    const mrslam::render::Color color = mrslam::render::RobotPaletteColor(i);
    CHECK(CountColor(final_image, color) > 300);
    const Eigen::Vector2d p =
        view.ToPixel({robot["final_pose"][0].get<double>(), robot["final_pose"][1].get<double>()});
    const cv::Vec3b px =
        final_image.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x()));
    CHECK(px == cv::Vec3b(color.b, color.g, color.r));
  }
  // What the fake publisher said, each at its place in the world (fake_run.h): the merged
  // map in Luna's (the reference robot's) frame, light where free and dark where occupied,
  // the group's frontier, Jade's path (Jade's map frame) and Luna's target.
  namespace fake = mrslam::render::fake_run;
  auto pixel = [&](const Eigen::Vector2d& world) {
    const Eigen::Vector2d p = view.ToPixel(world);
    return final_image.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  };
  // The merged grid's left half (its x < 0.5 m) is free. Luna's map x axis is world +y
  // (start heading 1.57), so the free half lies at lower world y.
  const cv::Vec3b merged_free = pixel(fake::kMergedCentre + Eigen::Vector2d(0.0, -0.25));
  const cv::Vec3b merged_occupied = pixel(fake::kMergedCentre + Eigen::Vector2d(0.0, 0.25));
  const cv::Vec3b outside = pixel(fake::kMergedCentre + Eigen::Vector2d(0.0, -0.7));
  INFO("free " << merged_free << " occupied " << merged_occupied << " outside " << outside);
  CHECK(outside == cv::Vec3b(255, 255, 255));
  CHECK(merged_free[0] == 255);  // light blue over white floor (BGR)
  CHECK(merged_free[2] < 230);
  CHECK(merged_occupied[0] + merged_occupied[1] + merged_occupied[2] < 300);
  CHECK(merged_occupied[0] > merged_occupied[2]);  // dark blue
  const cv::Vec3b frontier = pixel(fake::kFrontier);
  CHECK(frontier[2] > 240);  // magenta: red and blue high, green low
  CHECK(frontier[1] < 100);
  CHECK(frontier[0] > 180);
  // The frontier left is a crossed ring: orange at its centre, where the cross's lines meet.
  const cv::Vec3b left = pixel(fake::kLeftFrontier);
  INFO("left frontier " << left);
  CHECK(left == cv::Vec3b(mrslam::render::kLeftFrontierColor.b,
                          mrslam::render::kLeftFrontierColor.g,
                          mrslam::render::kLeftFrontierColor.r));
  const mrslam::render::Color jade = mrslam::render::RobotPaletteColor(0);
  const mrslam::render::Color luna = mrslam::render::RobotPaletteColor(1);
  CHECK(pixel(fake::kJadePathMiddle) == cv::Vec3b(jade.b, jade.g, jade.r));
  CHECK(pixel(fake::kLunaTarget) == cv::Vec3b(luna.b, luna.g, luna.r));

  // Walls: plenty of black pixels.
  CHECK(CountColor(final_image, mrslam::render::kWallColor) > 5000);

  // The video (H.264 MP4: Debian's OpenCV has FFmpeg with libx264) has a frame per simulated
  // second plus the final one.
  CHECK_FALSE(std::filesystem::exists(out + "/run.avi"));
  cv::VideoCapture capture(out + "/run.mp4");
  REQUIRE(capture.isOpened());
  int frames = 0;
  cv::Mat frame;
  while (capture.read(frame)) ++frames;
  CHECK(frames >= 13);
  CHECK(frame.empty());
}

TEST_CASE("mrslam-render exits 2 naming an unknown robot") {
  const std::string out =
      (fs::temp_directory_path() / ("mrslam_render_bad_" + std::to_string(getpid()))).string();
  fs::create_directories(out);
  const std::string command = Bin("mrslam-render") + " " + MRSLAM_SOURCE_DIR +
                              "/scenarios/small.yaml --robots Jade,Pluto --out " + out + " > " +
                              out + "/log 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  std::ifstream log(out + "/log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(text.find("Pluto") != std::string::npos);
}

}  // namespace
