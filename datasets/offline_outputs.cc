#include "datasets/offline_outputs.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/map_image.h"

namespace mrslam {
namespace datasets {
namespace {

// The grid as a colour image in map_server's grey levels, top row first.
cv::Mat GridImage(const OccupancyGrid& grid) {
  cv::Mat image(grid.height(), grid.width(), CV_8UC3);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const int8_t v = grid.at(x, y);
      const uchar grey = v == kCellOccupied ? 0 : (v == kCellFree ? 254 : 205);
      image.at<cv::Vec3b>(grid.height() - 1 - y, x) = cv::Vec3b(grey, grey, grey);
    }
  }
  return image;
}

void DrawTrajectory(const OccupancyGrid& grid, const Rigid2& log_to_map,
                    const std::vector<Rigid2>& poses, const cv::Scalar& colour, cv::Mat* image) {
  std::vector<cv::Point> points;
  for (const Rigid2& pose : poses) {
    const Eigen::Vector2d cell =
        ((log_to_map * pose).translation() - grid.geometry.origin) / grid.resolution();
    points.emplace_back(static_cast<int>(std::lround(cell.x())),
                        grid.height() - 1 - static_cast<int>(std::lround(cell.y())));
  }
  cv::polylines(*image, points, false, colour, 1, cv::LINE_AA);
}

}  // namespace

void WriteTum(const std::string& path, const std::vector<double>& times,
              const std::vector<Rigid2>& poses) {
  std::ofstream out(path);
  out.precision(std::numeric_limits<double>::max_digits10);
  for (size_t i = 0; i < poses.size() && i < times.size(); ++i) {
    const double half = 0.5 * poses[i].angle();
    out << times[i] << " " << poses[i].x() << " " << poses[i].y() << " 0 0 0 " << std::sin(half)
        << " " << std::cos(half) << "\n";
  }
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

void WriteFinalImage(const std::string& path, const OfflineSlamRun& run) {
  if (run.map.empty()) throw std::runtime_error(path + ": no map to draw");
  cv::Mat image = GridImage(run.map);
  const Rigid2 log_to_map = run.map_to_log.inverse();
  DrawTrajectory(run.map, log_to_map, run.reference, cv::Scalar(0, 160, 0), &image);
  DrawTrajectory(run.map, log_to_map, run.estimate, cv::Scalar(0, 0, 220), &image);
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw std::runtime_error(path + ": cannot write");
}

void WriteOfflineOutputs(const std::string& dir, const OfflineSlamRun& run) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error(dir + ": cannot create the folder");
  }
  const std::string base = (std::filesystem::path(dir) / "").string();
  try {
    SaveMapServerPair(run.map, base + "map");
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
  WriteTum(base + "trajectory.tum", run.times, run.estimate);
  WriteTum(base + "reference.tum", run.times, run.reference);
  WriteFinalImage(base + "final.png", run);
}

}  // namespace datasets
}  // namespace mrslam
