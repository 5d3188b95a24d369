#include "merge/corner_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mrslam {
namespace merge {
namespace {

struct Detection {
  int x, y;
  float ux, uy;  // unit bisector
};

// The test of one occupied cell: the classes on the ring around it must show exactly two
// walls leaving it at a corner angle.
class RingTest {
 public:
  RingTest(const CornerDetectorOptions& options, const std::vector<int>& ring_dx,
           const std::vector<int>& ring_dy, int width)
      : n_(options.ring_samples),
        max_arc_(options.max_arc_samples),
        max_unknown_(static_cast<int>(options.max_unknown_fraction * n_)),
        step_rad_(2.0 * M_PI / n_),
        min_angle_(options.min_corner_angle_deg * M_PI / 180.0),
        max_angle_(options.max_corner_angle_deg * M_PI / 180.0),
        offsets_(n_) {
    for (int k = 0; k < n_; ++k) offsets_[k] = ring_dy[k] * width + ring_dx[k];
  }

  // True when `centre` is a corner cell; sets the unit bisector of its two walls.
  bool IsCorner(const uint8_t* centre, float* ux, float* uy) const {
    uint8_t ring[128];  // the ring twice over, so runs can be followed without a modulo
    int occupied = 0, unknown = 0;
    for (int k = 0; k < n_; ++k) {
      const uint8_t c = centre[offsets_[k]];
      ring[k] = c;
      occupied += c == kClassOccupied;
      unknown += c == kClassUnknown;
    }
    // A ring with no gap is inside a blob, and TwoWalls needs a gap to start from.
    if (occupied < 2 || occupied >= n_ || occupied > 2 * max_arc_ || unknown > max_unknown_) {
      return false;
    }
    std::memcpy(ring + n_, ring, n_);
    double run_centre[2];
    if (!TwoWalls(ring, run_centre)) return false;
    double between = std::fabs(run_centre[1] - run_centre[0]);
    if (between > M_PI) between = 2.0 * M_PI - between;
    if (between < min_angle_ || between > max_angle_) return false;
    const float bx = static_cast<float>(std::cos(run_centre[0]) + std::cos(run_centre[1]));
    const float by = static_cast<float>(std::sin(run_centre[0]) + std::sin(run_centre[1]));
    const float norm = std::sqrt(bx * bx + by * by);
    if (norm < 1e-6f) return false;
    *ux = bx / norm;
    *uy = by / norm;
    return true;
  }

 private:
  // True when the doubled ring holds exactly two runs of occupied samples, neither wider than
  // a wall; sets the runs' centres (rad).
  bool TwoWalls(const uint8_t* ring, double* centres) const {
    // Find runs of occupied samples, starting after a non-occupied one.
    int start = 0;
    while (ring[start] == kClassOccupied) ++start;
    int runs = 0;
    double run_centre[3];
    int run_length[3];
    for (int i = start + 1; i <= start + n_ && runs <= 2; ++i) {
      if (ring[i] != kClassOccupied) continue;
      int len = 0;
      while (ring[i + len] == kClassOccupied) ++len;
      if (runs < 3) {
        run_centre[runs] = (i + (len - 1) * 0.5) * step_rad_;
        run_length[runs] = len;
      }
      ++runs;
      i += len;
    }
    if (runs != 2) return false;
    if (run_length[0] > max_arc_ || run_length[1] > max_arc_) return false;
    centres[0] = run_centre[0];
    centres[1] = run_centre[1];
    return true;
  }

  const int n_;
  const int max_arc_;
  const int max_unknown_;
  const double step_rad_;
  const double min_angle_;
  const double max_angle_;
  std::vector<int> offsets_;
};

// The corner cells of the grid, in raster order.
std::vector<Detection> FindDetections(const ClassifiedGrid& grid, int r, const RingTest& test) {
  std::vector<Detection> detections;
  const int w = grid.width;
  const int x_begin = std::max(grid.min_x, r), x_end = std::min(grid.max_x, grid.width - 1 - r);
  const int y_begin = std::max(grid.min_y, r), y_end = std::min(grid.max_y, grid.height - 1 - r);
  static_assert(kClassOccupied == 2 && kClassFree == 1 && kClassUnknown == 0,
                "the word scan below tests bit 1 for occupied");
  constexpr uint64_t kOccupiedBits = 0x0202020202020202ull;
  for (int y = y_begin; y <= y_end; ++y) {
    const uint8_t* row = grid.cells.data() + static_cast<size_t>(y) * w;
    for (int x = x_begin; x <= x_end; ++x) {
      // Most cells are not walls: skip eight at a time.
      if (x + 8 <= x_end + 1) {
        uint64_t word;
        std::memcpy(&word, row + x, sizeof(word));
        if ((word & kOccupiedBits) == 0) {
          x += 7;
          continue;
        }
      }
      if (row[x] != kClassOccupied) continue;
      const uint8_t* centre = row + x;
      // Inside a blob or a thick wall (all four neighbours occupied): its border cells speak
      // for it, and skipping it saves a third of the ring tests.
      if (centre[-1] == kClassOccupied && centre[1] == kClassOccupied &&
          centre[-w] == kClassOccupied && centre[w] == kClassOccupied) {
        continue;
      }
      float ux, uy;
      if (test.IsCorner(centre, &ux, &uy)) detections.push_back({x, y, ux, uy});
    }
  }
  return detections;
}

// The cluster of each detection (the index of its first member): detections closer than
// `cluster_radius` are joined with a union-find. Detections come in raster order, so the
// ones in the rows above are found by binary search in each row's slice: no image-sized
// buffer is needed.
std::vector<int> ClusterDetections(const std::vector<Detection>& detections,
                                   const ClassifiedGrid& grid, int cluster_radius) {
  const int cr = std::max(1, cluster_radius);
  const int n_det = static_cast<int>(detections.size());
  std::vector<int> parent(n_det);
  for (int i = 0; i < n_det; ++i) parent[i] = i;
  auto find = [&parent](int i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  const int rows = grid.max_y - grid.min_y + 1;
  std::vector<int> row_start(rows + 1, 0);
  for (const Detection& d : detections) ++row_start[d.y - grid.min_y + 1];
  for (int r = 0; r < rows; ++r) row_start[r + 1] += row_start[r];
  for (int i = 0; i < n_det; ++i) {
    const Detection& d = detections[i];
    for (int yy = std::max(grid.min_y, d.y - cr); yy <= d.y; ++yy) {
      const int r = yy - grid.min_y;
      auto begin = detections.begin() + row_start[r];
      auto end = detections.begin() + (yy == d.y ? i : row_start[r + 1]);
      auto it =
          std::lower_bound(begin, end, d.x - cr, [](const Detection& e, int x) { return e.x < x; });
      for (; it != end && it->x <= d.x + cr; ++it) {
        const int j = static_cast<int>(it - detections.begin());
        const int ri = find(i), rj = find(j);
        if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
      }
    }
  }
  std::vector<int> cluster(n_det);
  for (int i = 0; i < n_det; ++i) cluster[i] = find(i);
  return cluster;
}

// One corner per cluster whose bisectors agree: at the detections' centroid, along their
// mean bisector.
std::vector<Corner> CornersOfClusters(const std::vector<Detection>& detections,
                                      const std::vector<int>& cluster,
                                      double orientation_step_deg) {
  struct Sum {
    double x = 0, y = 0, ux = 0, uy = 0;
    int count = 0;
  };
  const int n_det = static_cast<int>(detections.size());
  std::vector<Sum> sums(n_det);
  for (int i = 0; i < n_det; ++i) {
    Sum& s = sums[cluster[i]];
    s.x += detections[i].x;
    s.y += detections[i].y;
    s.ux += detections[i].ux;
    s.uy += detections[i].uy;
    ++s.count;
  }
  std::vector<Corner> corners;
  for (int i = 0; i < n_det; ++i) {
    const Sum& s = sums[i];
    if (s.count == 0) continue;
    if (std::hypot(s.ux, s.uy) < 0.3 * s.count) continue;  // bisectors disagree: not one corner
    Corner c;
    c.x = static_cast<float>(s.x / s.count);
    c.y = static_cast<float>(s.y / s.count);
    double a = std::atan2(s.uy, s.ux);
    if (orientation_step_deg > 0.0) {
      const double q = orientation_step_deg * M_PI / 180.0;
      a = std::round(a / q) * q;
    }
    c.orientation = static_cast<float>(a);
    c.support = s.count;
    corners.push_back(c);
  }
  return corners;
}

}  // namespace

CornerDetector::CornerDetector(const CornerDetectorOptions& options) : options_(options) {
  options_.ring_samples = std::max(8, std::min(options_.ring_samples, 64));
  options_.ring_radius = std::max(2, options_.ring_radius);
  for (int k = 0; k < options_.ring_samples; ++k) {
    const double a = 2.0 * M_PI * k / options_.ring_samples;
    ring_dx_.push_back(static_cast<int>(std::lround(options_.ring_radius * std::cos(a))));
    ring_dy_.push_back(static_cast<int>(std::lround(options_.ring_radius * std::sin(a))));
  }
}

std::vector<Corner> CornerDetector::Detect(const ClassifiedGrid& grid) const {
  if (grid.num_occupied == 0) return {};
  const RingTest test(options_, ring_dx_, ring_dy_, grid.width);
  const std::vector<Detection> detections = FindDetections(grid, options_.ring_radius, test);
  if (detections.empty()) return {};
  const std::vector<int> cluster = ClusterDetections(detections, grid, options_.cluster_radius);
  std::vector<Corner> corners =
      CornersOfClusters(detections, cluster, options_.orientation_step_deg);
  if (options_.max_corners > 0 && static_cast<int>(corners.size()) > options_.max_corners) {
    std::stable_sort(corners.begin(), corners.end(),
                     [](const Corner& a, const Corner& b) { return a.support > b.support; });
    corners.resize(options_.max_corners);
  }
  return corners;
}

}  // namespace merge
}  // namespace mrslam
