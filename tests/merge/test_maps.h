#ifndef MRSLAM_TESTS_MERGE_TEST_MAPS_H_
#define MRSLAM_TESTS_MERGE_TEST_MAPS_H_

// Real maps cut at run time from the data directory (MRSLAM_DATA_DIR, see tests/data_dir.h;
// the maps are never committed), and ways to cut, turn and shift them by a known transform.
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/map_image.h"
#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "merge/map_matcher.h"
#include "merge/multi_map_merger.h"
#include "tests/data_dir.h"

namespace mrslam {
namespace merge {
namespace testing {

inline OccupancyGrid Window(const OccupancyGrid& g, int x0, int y0, int w, int h);

// A test map: a window of a real map, in image pixels (top row first), loaded through its
// map_server yaml (so its thresholds decide free, occupied and unknown).
struct TestMapSource {
  const char* name;
  const char* yaml;                // relative to the data directory
  int column, row, width, height;  // width 0: the whole image
};

inline const TestMapSource& FindTestMap(const std::string& name) {
  static const TestMapSource kSources[] = {
      // UT Austin GDC floor 3, its office wing (700 x 420 px).
      {"gdc3_offices", "maps/ut_gdc3/3.yaml", 440, 700, 700, 420},
      // The Intel Research Lab, whole (579 x 581 px).
      {"intel_lab", "maps/intel_lab/intel.yaml", 0, 0, 0, 0},
  };
  for (const TestMapSource& source : kSources) {
    if (name == source.name) return source;
  }
  throw std::invalid_argument("no test map named " + name);
}

// True (and the test is reported as skipped) when the real maps are not in the data directory.
inline bool TestMapsMissing() {
  return mrslam::testing::SkipWithoutData(FindTestMap("gdc3_offices").yaml) ||
         mrslam::testing::SkipWithoutData(FindTestMap("intel_lab").yaml);
}

// The tests were written for 0.05 m cells and a frame at the window's corner, whatever the
// source's yaml says (the Intel map's says 0.1 m).
inline OccupancyGrid LoadTestMap(const std::string& name) {
  const TestMapSource& source = FindTestMap(name);
  const OccupancyGrid whole = LoadMapImage(mrslam::testing::DataFile(source.yaml)).grid;
  OccupancyGrid map = whole;
  if (source.width > 0) {
    // Grid row 0 is the image's bottom row.
    const int bottom = whole.height() - source.row - source.height;
    map = Window(whole, source.column, bottom, source.width, source.height);
  }
  map.geometry.resolution = 0.05;
  map.geometry.origin = Eigen::Vector2d::Zero();
  return map;
}

// Cells [x0, x0 + w) x [y0, y0 + h) of g, unknown outside it.
inline OccupancyGrid Window(const OccupancyGrid& g, int x0, int y0, int w, int h) {
  GridGeometry geometry = g.geometry;
  geometry.width = w;
  geometry.height = h;
  OccupancyGrid out(geometry);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) out.at(x, y) = g.ValueOr(x0 + x, y0 + y);
  }
  return out;
}

// src turned by theta about its centre (nearest neighbour) and shifted by (sx, sy) cells,
// in a canvas big enough to hold it. *canvas_to_src takes canvas cells to src cells.
inline OccupancyGrid Turn(const OccupancyGrid& src, double theta, double sx, double sy,
                          Rigid2* canvas_to_src) {
  const double ext_w =
      src.width() * std::fabs(std::cos(theta)) + src.height() * std::fabs(std::sin(theta));
  const double ext_h =
      src.width() * std::fabs(std::sin(theta)) + src.height() * std::fabs(std::cos(theta));
  GridGeometry geometry = src.geometry;
  geometry.width = static_cast<int>(std::ceil(ext_w)) + 24;
  geometry.height = static_cast<int>(std::ceil(ext_h)) + 24;
  OccupancyGrid out(geometry);
  const double scx = (src.width() - 1) * 0.5, scy = (src.height() - 1) * 0.5;
  const double ccx = (geometry.width - 1) * 0.5 + sx, ccy = (geometry.height - 1) * 0.5 + sy;
  *canvas_to_src = Rigid2(scx, scy, 0.0) * Rigid2(0.0, 0.0, -theta) * Rigid2(-ccx, -ccy, 0.0);
  for (int y = 0; y < geometry.height; ++y) {
    for (int x = 0; x < geometry.width; ++x) {
      const Eigen::Vector2d q = *canvas_to_src * Eigen::Vector2d(x, y);
      out.at(x, y) =
          src.ValueOr(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
    }
  }
  return out;
}

// Two 420 x 420 windows overlapping by about half, with their truth: A at cells [0, 420) of
// map_a, B at [b_x0, b_x0 + 420) of map_b, turned by theta (rad) and shifted by (sx, sy)
// cells. map_b may be another mapping of map_a's place, in map_a's cells.
struct KnownPair {
  OccupancyGrid a, b;
  Rigid2 truth;  // B cells -> A cells
};

inline double Radians(double deg) { return deg * M_PI / 180.0; }

inline KnownPair MakeKnownPair(const OccupancyGrid& map_a, const OccupancyGrid& map_b, double theta,
                               double sx = 0.0, double sy = 0.0, int b_x0 = 220) {
  KnownPair pair;
  pair.a = Window(map_a, 0, 0, 420, 420);
  const OccupancyGrid b_window = Window(map_b, b_x0, 0, 420, 420);
  Rigid2 canvas_to_window;
  pair.b = Turn(b_window, theta, sx, sy, &canvas_to_window);
  pair.truth = Rigid2(b_x0, 0.0, 0.0) * canvas_to_window;
  return pair;
}

// Mean distance (cells) between where two transforms put the known cells of g.
inline double MeanPointError(const OccupancyGrid& g, const Rigid2& estimate, const Rigid2& truth) {
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < g.height(); y += 3) {
    for (int x = 0; x < g.width(); x += 3) {
      if (g.at(x, y) < 0) continue;
      sum += (estimate * Eigen::Vector2d(x, y) - truth * Eigen::Vector2d(x, y)).norm();
      ++n;
    }
  }
  return n > 0 ? sum / n : 1e9;
}

inline double AngleErrorDeg(const Rigid2& a, const Rigid2& b) {
  return std::fabs(NormalizeAngle(a.angle() - b.angle())) * 180.0 / M_PI;
}

// Three maps cut from one real map: R1 and R2 don't overlap, R3 overlaps both. Each map has
// its own frame (origin and rotation); the truth is where each frame lies in the source.
struct ThreeMaps {
  std::vector<NamedGrid> maps;
  std::map<std::string, Rigid2> frame_to_source;  // metres
};

inline ThreeMaps MakeThreeMaps() {
  const OccupancyGrid source = LoadTestMap("gdc3_offices");
  ThreeMaps out;
  const struct {
    const char* name;
    int x0;
    double theta;
  } cuts[] = {{"R1", 0, 0.0}, {"R2", 370, 2.1}, {"R3", 180, -0.9}};
  for (const auto& cut : cuts) {
    const OccupancyGrid window = Window(source, cut.x0, 0, 310, 420);
    Rigid2 canvas_to_window;
    NamedGrid g;
    g.name = cut.name;
    g.grid = Turn(window, cut.theta, 0.0, 0.0, &canvas_to_window);
    g.grid.geometry.origin = Eigen::Vector2d(cut.x0 * 0.1, -3.0);  // an arbitrary frame
    // frame -> canvas cells -> window cells -> source cells -> source frame (res 0.05).
    const GridGeometry& geo = g.grid.geometry;
    const Rigid2 cells_to_source = Rigid2(cut.x0, 0.0, 0.0) * canvas_to_window;
    GridGeometry src_geo = source.geometry;
    out.frame_to_source[cut.name] = CellToFrameTransform(cells_to_source, src_geo, geo);
    out.maps.push_back(std::move(g));
  }
  return out;
}

}  // namespace testing
}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_TESTS_MERGE_TEST_MAPS_H_
