#include "common/map_image.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/errors.h"

namespace mrslam {
namespace {

namespace fs = std::filesystem;

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

cv::Mat ReadGrey(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(path + ": cannot read map image: no such file");
  }
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot decode map image: " + e.what());
  }
  if (image.empty()) throw InputError(path + ": cannot decode map image (expected PGM or PNG)");
  if (image.channels() == 3) {
    cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, image, cv::COLOR_BGRA2GRAY);
  } else if (image.channels() != 1) {
    throw InputError(path + ": unsupported number of image channels");
  }
  if (image.depth() == CV_16U) image.convertTo(image, CV_8U, 1.0 / 257.0);
  if (image.depth() != CV_8U) throw InputError(path + ": unsupported image depth");
  return image;
}

template <typename T>
T YamlField(const YAML::Node& root, const std::string& key, const std::string& path) {
  const YAML::Node node = root[key];
  if (!node) throw InputError(path + ": missing key '" + key + "'");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(path + ": key '" + key + "' has the wrong type");
  }
}

LoadedMap LoadRosYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot parse YAML: " + e.what());
  }
  if (!root.IsMap()) throw InputError(path + ": expected a ROS map_server mapping");
  const std::string image_name = YamlField<std::string>(root, "image", path);
  const double resolution = YamlField<double>(root, "resolution", path);
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw InputError(path + ": key 'resolution' must be a finite number > 0");
  }
  std::vector<double> origin = {0.0, 0.0, 0.0};
  if (root["origin"]) {
    origin = YamlField<std::vector<double>>(root, "origin", path);
    if (origin.size() != 3) throw InputError(path + ": key 'origin' must be [x, y, yaw]");
    for (const double v : origin) {
      if (!std::isfinite(v)) throw InputError(path + ": key 'origin' must hold finite numbers");
    }
  }
  const int negate = root["negate"] ? YamlField<int>(root, "negate", path) : 0;
  const double occupied_thresh =
      root["occupied_thresh"] ? YamlField<double>(root, "occupied_thresh", path) : 0.65;
  const double free_thresh =
      root["free_thresh"] ? YamlField<double>(root, "free_thresh", path) : 0.196;

  fs::path image_path = image_name;
  if (image_path.is_relative()) image_path = fs::path(path).parent_path() / image_path;
  const cv::Mat image = ReadGrey(image_path.string());

  LoadedMap loaded;
  loaded.image_path = image_path.string();
  loaded.origin_yaw = origin[2];
  GridGeometry geometry;
  geometry.width = image.cols;
  geometry.height = image.rows;
  geometry.resolution = resolution;
  geometry.origin = Eigen::Vector2d(origin[0], origin[1]);
  loaded.grid = OccupancyGrid(geometry);
  for (int row = 0; row < image.rows; ++row) {
    const unsigned char* pixels = image.ptr<unsigned char>(row);
    const int cy = image.rows - 1 - row;
    for (int col = 0; col < image.cols; ++col) {
      // map_server's rule: p = (255 - v) / 255, inverted when negate is set.
      const double p = negate ? pixels[col] / 255.0 : (255.0 - pixels[col]) / 255.0;
      int8_t value = kCellUnknown;
      if (p > occupied_thresh) {
        value = kCellOccupied;
      } else if (p < free_thresh) {
        value = kCellFree;
      }
      loaded.grid.at(col, cy) = value;
    }
  }
  return loaded;
}

}  // namespace

OccupancyGrid GridFromGreyImage(const unsigned char* pixels, int width, int height,
                                const MapImageOptions& options) {
  GridGeometry geometry;
  geometry.width = width;
  geometry.height = height;
  geometry.resolution = options.resolution;
  OccupancyGrid grid(geometry);
  for (int row = 0; row < height; ++row) {
    const int cy = height - 1 - row;
    for (int col = 0; col < width; ++col) {
      const int grey = pixels[static_cast<size_t>(row) * width + col];
      int8_t value = kCellUnknown;
      if (grey >= options.free_at_least) {
        value = kCellFree;
      } else if (grey <= options.occupied_at_most) {
        value = kCellOccupied;
      }
      grid.at(col, cy) = value;
    }
  }
  return grid;
}

LoadedMap LoadMapImage(const std::string& path, const MapImageOptions& options) {
  if (EndsWith(path, ".yaml") || EndsWith(path, ".yml")) return LoadRosYaml(path);
  const cv::Mat image = ReadGrey(path);
  cv::Mat continuous = image.isContinuous() ? image : image.clone();
  LoadedMap loaded;
  loaded.image_path = path;
  loaded.grid = GridFromGreyImage(continuous.ptr<unsigned char>(0), continuous.cols,
                                  continuous.rows, options);
  return loaded;
}

void SaveGridImage(const OccupancyGrid& grid, const std::string& path) {
  cv::Mat image(grid.height(), grid.width(), CV_8UC1);
  for (int cy = 0; cy < grid.height(); ++cy) {
    unsigned char* row = image.ptr<unsigned char>(grid.height() - 1 - cy);
    for (int cx = 0; cx < grid.width(); ++cx) {
      const int8_t v = grid.at(cx, cy);
      row[cx] = v < 0 ? 205 : (v >= 50 ? 0 : 254);
    }
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError(path + ": cannot write image");
}

void SaveMapServerPair(const OccupancyGrid& grid, const std::string& base_path) {
  SaveGridImage(grid, base_path + ".pgm");
  std::ofstream yaml(base_path + ".yaml");
  if (!yaml) throw InputError(base_path + ".yaml: cannot write");
  // Enough digits that reading the yaml back gives the very same doubles.
  yaml.precision(std::numeric_limits<double>::max_digits10);
  yaml << "image: " << fs::path(base_path).filename().string() << ".pgm\n"
       << "resolution: " << grid.resolution() << "\n"
       << "origin: [" << grid.geometry.origin.x() << ", " << grid.geometry.origin.y() << ", 0.0]\n"
       << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  yaml.close();
  if (!yaml) throw InputError(base_path + ".yaml: cannot write");
}

}  // namespace mrslam
