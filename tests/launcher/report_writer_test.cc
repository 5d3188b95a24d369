#include "launcher/report_writer.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "common/robot_palette.h"
#include "launcher/plot_axes.h"

namespace mrslam::launcher {
namespace {

// Pixels within `tolerance` of the colour in every channel.
int PixelsNear(const cv::Mat& image, const PaletteRgb& c, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);  // BGR
      if (std::abs(p[0] - c.b) <= tolerance && std::abs(p[1] - c.g) <= tolerance &&
          std::abs(p[2] - c.r) <= tolerance) {
        ++count;
      }
    }
  }
  return count;
}

TEST_CASE("coverage plot draws each robot in the renderer's colour for it") {
  nlohmann::json report = {{"robots", {{{"name", "Jade"}}, {{"name", "Luna"}}}},
                           {"coverage_series", nlohmann::json::array()}};
  for (int t = 0; t <= 100; t += 10) {
    report["coverage_series"].push_back(
        {{"t", t}, {"team", t / 100.0}, {"robots", {t / 200.0, t / 400.0}}});
  }
  const std::filesystem::path png =
      std::filesystem::temp_directory_path() / "mrslam_coverage_plot_test.png";
  REQUIRE(WriteCoveragePlot(report, png.string()));
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  std::filesystem::remove(png);
  REQUIRE_FALSE(image.empty());
  CHECK(PixelsNear(image, RobotPaletteRgb(0), 20) > 100);  // Jade: red
  CHECK(PixelsNear(image, RobotPaletteRgb(1), 20) > 100);  // Luna: green
  CHECK(PixelsNear(image, RobotPaletteRgb(2), 20) == 0);   // no third robot
}

TEST_CASE("coverage plot needs two samples") {
  const nlohmann::json report = {{"robots", nlohmann::json::array()},
                                 {"coverage_series", {{{"t", 0}, {"team", 0.0}}}}};
  CHECK_FALSE(WriteCoveragePlot(report, "/nonexistent/never_written.png"));
}

TEST_CASE("coverage csv holds the series with a column per robot") {
  nlohmann::json report = {{"robots", {{{"name", "Jade"}}, {{"name", "Luna"}}}},
                           {"coverage_series",
                            {{{"t", 0.0}, {"team", 0.0}, {"robots", {0.0, 0.0}}},
                             {{"t", 2.5}, {"team", 0.5}, {"robots", {0.25, 0.375}}}}}};
  const std::filesystem::path csv =
      std::filesystem::temp_directory_path() / "mrslam_coverage_csv_test.csv";
  REQUIRE(WriteCoverageCsv(report, csv.string()));
  std::ifstream in(csv);
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  std::filesystem::remove(csv);
  CHECK(header == "t_s,team,Jade,Luna");
  CHECK(first == "0,0,0,0");
  CHECK(second == "2.5,0.5,0.25,0.375");
  CHECK_FALSE(WriteCoverageCsv(report, "/nonexistent/never_written.csv"));
}

// The report.md that WriteMarkdownReport writes for `report`, in a folder of this process's own.
std::string MarkdownOf(const nlohmann::json& report, const std::string& tag) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("mrslam_report_writer_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  WriteMarkdownReport(report, dir.string());
  std::ifstream in(dir / "report.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove_all(dir);
  return text;
}

TEST_CASE("the markdown report of a run that ended early shows missing robot fields as dashes") {
  // A crashed simulator leaves the robots with a name only.
  const nlohmann::json report = {
      {"scenario", "small"},
      {"end_reason", "sim_failed"},
      {"robots", {{{"name", "Jade"}}, {{"name", "Luna"}, {"state", nullptr}}}}};
  const std::string text = MarkdownOf(report, "early_end");
  CHECK(text.find("| Jade | – | – | – | – | no | – | – |") != std::string::npos);
  CHECK(text.find("| Luna | – |") != std::string::npos);
}

TEST_CASE("the markdown report lists the frontiers left at the end with why") {
  const nlohmann::json report = {{"scenario", "small_narrow"},
                                 {"robots", nlohmann::json::array()},
                                 {"frontiers_at_end",
                                  {{"offered", 0},
                                   {"left", 1},
                                   {"time_s", 61.0},
                                   {"left_items",
                                    {{{"map", "Jade_Luna"},
                                      {"reason", "too_narrow"},
                                      {"size_m", 0.6},
                                      {"world_x", 7.25},
                                      {"world_y", 5.1}}}}}}};
  const std::string text = MarkdownOf(report, "frontiers");
  CHECK(text.find("offered 0 frontier(s) and left 1") != std::string::npos);
  CHECK(text.find("| Jade_Luna | too_narrow | 0.60 m | 7.25, 5.10 |") != std::string::npos);
}

TEST_CASE("the markdown report lists the reachable area left unknown, largest first") {
  nlohmann::json report = {{"scenario", "office"}, {"robots", nlohmann::json::array()}};
  CHECK(MarkdownOf(report, "no_missed").find("left unknown") == std::string::npos);
  report["coverage_missed"] = {{"area_m2", 3.5},
                               {"regions", 4},
                               {"largest",
                                {{{"area_m2", 2.25}, {"world_x", 1.5}, {"world_y", -2.0}},
                                 {{"area_m2", 1.0}, {"world_x", 4.0}, {"world_y", 3.25}}}}};
  const std::string text = MarkdownOf(report, "missed");
  CHECK(text.find("3.5 m² in 4 piece(s)") != std::string::npos);
  const size_t first = text.find("| 2.25 m² | 1.50, -2.00 |");
  CHECK(first != std::string::npos);
  const size_t second = text.find("| 1.00 m² | 4.00, 3.25 |");
  CHECK(second != std::string::npos);
  CHECK(second > first);
}

TEST_CASE("the markdown report names what holds the lockstep clock up, slowest first") {
  nlohmann::json report = {{"scenario", "office"}, {"robots", nlohmann::json::array()}};
  CHECK(MarkdownOf(report, "no_lockstep").find("Lockstep clock") == std::string::npos);
  report["sim"] = {
      {"lockstep",
       {{"ticks", 100},
        {"wait_s", 2.0},
        {"owner_s", 0.5},
        {"participants",
         {{{"name", "nav_Jade"}, {"median_ms", 3.0}, {"p95_ms", 6.0}, {"last_share", 0.1}},
          {{"name", "slam_Jade"}, {"median_ms", 12.5}, {"p95_ms", 30.0}, {"last_share", 0.7}}}}}}};
  const std::string text = MarkdownOf(report, "lockstep");
  CHECK(text.find("100 ticks: 2.0 s of wall time waiting for acknowledgements (20.0 ms per "
                  "tick), 0.5 s in the clock owner's own steps.") != std::string::npos);
  const size_t slam = text.find("| slam_Jade | 12.5 ms | 30.0 ms | 70 % of ticks |");
  const size_t nav = text.find("| nav_Jade | 3.0 ms | 6.0 ms | 10 % of ticks |");
  REQUIRE(slam != std::string::npos);
  REQUIRE(nav != std::string::npos);
  CHECK(slam < nav);
}

TEST_CASE("plot ticks are 1, 2 or 5 times a power of ten and cover the range") {
  CHECK(NiceTicks(150.0, 8) == std::vector<double>{0, 20, 40, 60, 80, 100, 120, 140});
  CHECK(NiceTicks(100.0, 5) == std::vector<double>{0, 20, 40, 60, 80, 100});
  const std::vector<double> fractions = NiceTicks(1.0, 5);
  REQUIRE(fractions.size() == 6);
  CHECK(fractions[1] == Approx(0.2));
  CHECK(fractions.back() == Approx(1.0));
  CHECK(NiceTicks(0.0, 5) == std::vector<double>{0.0});
}

}  // namespace
}  // namespace mrslam::launcher
