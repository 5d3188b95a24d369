// Runs the standalone `mrslam-merge-tool` (the same code as `mrslam merge`) on files.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "common/map_image.h"
#include "test_maps.h"

namespace {

namespace fs = std::filesystem;

struct Run {
  int exit_code = -1;
  std::string out;
};

Run RunTool(const std::string& args) {
  const std::string command = std::string(MRSLAM_MERGE_TOOL) + " " + args + " 2>/dev/null";
  Run run;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) run.out.append(buf, n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

fs::path TempDir() {
  // One folder per process: ctest runs the cases side by side, and a case reading a PNG that
  // another is still writing fails (libpng "Read Error").
  const fs::path dir =
      fs::temp_directory_path() / ("mrslam_merge_command_test_" + std::to_string(getpid()));
  // Removed when the process ends, so that per-process folders do not pile up.
  static const struct Remover {
    fs::path path;
    ~Remover() {
      std::error_code error;
      fs::remove_all(path, error);
    }
  } remover{dir};
  fs::create_directories(dir);
  return dir;
}

// The test map `name` (test_maps.h) written as a map_server-levels PNG for the tool to read.
std::string Data(const std::string& name) {
  const fs::path path = TempDir() / (name + ".png");
  mrslam::SaveGridImage(mrslam::merge::testing::LoadTestMap(name), path.string());
  return path.string();
}

// A is columns [0, 400) of the office crop; B is columns [200, 600) turned by 90 degrees in
// image coordinates, so that xa = -yb + 599, ya = xb.
void WriteKnownPair(const fs::path& a_path, const fs::path& b_path) {
  const cv::Mat src = cv::imread(Data("gdc3_offices"), cv::IMREAD_GRAYSCALE);
  REQUIRE(src.cols == 700);
  REQUIRE(src.rows == 420);
  const cv::Mat a = src(cv::Rect(0, 0, 400, 420)).clone();
  cv::Mat b(400, 420, CV_8UC1);
  for (int yb = 0; yb < 400; ++yb) {
    for (int xb = 0; xb < 420; ++xb) b.at<uchar>(yb, xb) = src.at<uchar>(xb, 599 - yb);
  }
  REQUIRE(cv::imwrite(a_path.string(), a));
  REQUIRE(cv::imwrite(b_path.string(), b));
}

TEST_CASE("merge command prints the known pixel transform as JSON") {
  if (mrslam::merge::testing::TestMapsMissing()) return;
  const fs::path dir = TempDir();
  const fs::path a = dir / "a.png", b = dir / "b.png", merged = dir / "merged.png";
  WriteKnownPair(a, b);
  fs::remove(merged);
  const Run run = RunTool(a.string() + " " + b.string() + " --json --out " + merged.string());
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  REQUIRE(j.at("accepted").get<bool>());
  CHECK(std::fabs(j.at("theta_deg").get<double>() - 90.0) < 0.5);
  CHECK(std::fabs(j.at("tx").get<double>() - 599.0) < 1.0);
  CHECK(std::fabs(j.at("ty").get<double>() - 0.0) < 1.0);
  CHECK(j.at("similarity").get<double>() >= 0.9);
  CHECK(j.at("wall_agreement").get<double>() >= 0.8);
  CHECK(j.at("inliers").get<int>() > 4);
  CHECK(j.at("time_ms").get<double>() > 0.0);
  CHECK_FALSE(j.contains("reason"));
  // The merged map covers both: 600 columns by 420 rows.
  const cv::Mat m = cv::imread(merged.string(), cv::IMREAD_GRAYSCALE);
  REQUIRE_FALSE(m.empty());
  CHECK(std::abs(m.cols - 600) <= 2);
  CHECK(std::abs(m.rows - 420) <= 2);
}

TEST_CASE("merge command rejects a non-overlapping pair with a reason") {
  if (mrslam::merge::testing::TestMapsMissing()) return;
  const fs::path dir = TempDir();
  const cv::Mat src = cv::imread(Data("gdc3_offices"), cv::IMREAD_GRAYSCALE);
  const fs::path a = dir / "left.png";
  REQUIRE(cv::imwrite(a.string(), src(cv::Rect(0, 0, 300, 420)).clone()));
  for (const std::string method : {"paper", "akaze", "orb"}) {
    const Run run = RunTool(a.string() + " " + Data("intel_lab") + " --json --method " + method);
    INFO(method << ": " << run.out);
    REQUIRE(run.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(run.out);
    CHECK_FALSE(j.at("accepted").get<bool>());
    CHECK_FALSE(j.at("reason").get<std::string>().empty());
    if (method == "paper") {
      // A rejection by the staged matcher reports the first stage, after every stage ran.
      CHECK(j.at("stage").get<std::string>() == "paper");
      CHECK(j.at("stage_cpu_ms").at("fallback").get<double>() > 0.0);
      CHECK(j.at("stage_cpu_ms").at("dense").get<double>() > 0.0);
    }
  }
}

TEST_CASE("merge command exits 2 on bad input") {
  if (mrslam::merge::testing::TestMapsMissing()) return;
  const fs::path dir = TempDir();
  const std::string good = Data("intel_lab");
  const fs::path empty = dir / "empty.png";
  std::ofstream(empty.string()).close();
  const fs::path text = dir / "text.pgm";
  std::ofstream(text.string()) << "this is not an image\n";
  const fs::path unknown = dir / "unknown.png";
  REQUIRE(cv::imwrite(unknown.string(), cv::Mat(50, 60, CV_8UC1, cv::Scalar(205))));
  const fs::path bad_yaml = dir / "bad.yaml";
  std::ofstream(bad_yaml.string()) << "image: missing.pgm\nresolution: -1\n";
  const std::string cases[] = {
      good + " " + (dir / "does_not_exist.png").string(),
      (dir / "does_not_exist.png").string() + " " + good,
      empty.string() + " " + good,
      good + " " + text.string(),
      good + " " + unknown.string(),
      unknown.string() + " " + good,
      good + " " + bad_yaml.string(),
      good + " " + dir.string(),
      good + " " + good + " --method sift",
      good,
      "",
  };
  for (const std::string& args : cases) {
    INFO("args: " << args);
    CHECK(RunTool(args + " --json").exit_code == 2);
  }
}

}  // namespace
