// The video writer: frames go in, a readable AVI (Motion-JPEG) or MP4 (H.264) comes out.
#include "render/video_recorder.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/errors.h"

namespace {

namespace fs = std::filesystem;

TEST_CASE("the video recorder writes an AVI that reads back frame by frame") {
  const fs::path dir = fs::temp_directory_path() / "mrslam_render_video_test";
  fs::create_directories(dir);
  const std::string path = (dir / "run.avi").string();
  fs::remove(path);
  const cv::Size size(320, 240);
  {
    mrslam::render::VideoRecorder recorder(path, size);
    for (int i = 0; i < 5; ++i) {
      cv::Mat frame(size, CV_8UC3, cv::Scalar(255, 255, 255));
      cv::rectangle(frame, cv::Rect(20 + 40 * i, 100, 40, 40), cv::Scalar(0, 0, 255), cv::FILLED);
      recorder.Add(frame);
    }
    // A frame of another size is scaled, not dropped.
    recorder.Add(cv::Mat(cv::Size(160, 120), CV_8UC3, cv::Scalar(0, 0, 0)));
    CHECK(recorder.frames() == 6);
    CHECK(recorder.backend() == "ffmpeg");  // Debian's OpenCV links FFmpeg
  }
  REQUIRE(fs::exists(path));
  CHECK(fs::file_size(path) > 1000);
  cv::VideoCapture capture(path);
  REQUIRE(capture.isOpened());
  int frames = 0;
  cv::Mat frame, first;
  while (capture.read(frame)) {
    if (frames == 0) first = frame.clone();
    ++frames;
  }
  CHECK(frames == 6);
  REQUIRE(first.size() == size);
  // The first frame's red square (JPEG: approximately red).
  const cv::Vec3b px = first.at<cv::Vec3b>(120, 40);
  CHECK(px[2] > 200);
  CHECK(px[1] < 60);
}

TEST_CASE("the video recorder writes H.264 into an .mp4 that reads back") {
  const fs::path dir = fs::temp_directory_path() / "mrslam_render_video_test";
  fs::create_directories(dir);
  const std::string stem = (dir / "run_h264").string();
  fs::remove(stem + ".mp4");
  const cv::Size odd(321, 241);  // x264 wants even sides: the recorder rounds down
  {
    std::unique_ptr<mrslam::render::VideoRecorder> recorder =
        mrslam::render::OpenRunVideo(stem, odd);
    CHECK(recorder->path() == stem + ".mp4");
    CHECK(recorder->backend() == "ffmpeg_h264");
    for (int i = 0; i < 8; ++i) {
      cv::Mat frame(odd, CV_8UC3, cv::Scalar(255, 255, 255));
      cv::rectangle(frame, cv::Rect(20 + 30 * i, 100, 40, 40), cv::Scalar(0, 0, 255), cv::FILLED);
      recorder->Add(frame);
    }
  }
  cv::VideoCapture capture(stem + ".mp4");
  REQUIRE(capture.isOpened());
  CHECK(static_cast<int>(capture.get(cv::CAP_PROP_FOURCC)) ==
        cv::VideoWriter::fourcc('a', 'v', 'c', '1'));
  int frames = 0;
  cv::Mat frame, first;
  while (capture.read(frame)) {
    if (frames == 0) first = frame.clone();
    ++frames;
  }
  CHECK(frames == 8);
  REQUIRE(first.size() == cv::Size(320, 240));
  const cv::Vec3b px = first.at<cv::Vec3b>(120, 40);
  CHECK(px[2] > 200);
  CHECK(px[1] < 60);
}

TEST_CASE("the video recorder names the path it cannot write") {
  try {
    mrslam::render::VideoRecorder recorder("/nonexistent/dir/run.avi", cv::Size(64, 64));
    FAIL("no error");
  } catch (const mrslam::InputError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/dir/run.avi") != std::string::npos);
  }
}

}  // namespace
