#include "launcher/laser_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrslam::launcher {

void LaserCoverage::AddScan(const Rigid2& world_pose, double angle_min, double angle_increment,
                            double range_max, const std::vector<float>& ranges) {
  const double resolution = geometry_.resolution;
  const Eigen::Vector2d start = (world_pose.translation() - geometry_.origin) / resolution;
  const int start_x = static_cast<int>(std::floor(start.x()));
  const int start_y = static_cast<int>(std::floor(start.y()));
  const double infinity = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < ranges.size(); ++k) {
    const double range = ranges[k];
    if (!(range >= 0.0)) continue;
    const double length = std::min(range, range_max) / resolution;  // in cells
    const double angle = world_pose.angle() + angle_min + angle_increment * k;
    const double dx = std::cos(angle), dy = std::sin(angle);
    // Every cell the beam crosses, in order (Amanatides & Woo): t is the distance along the
    // beam, in cells, at which it leaves the current cell across x or across y.
    const int step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
    const double delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : infinity;
    const double delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : infinity;
    double t_x = dx != 0.0 ? (start_x + (dx > 0.0 ? 1 : 0) - start.x()) / dx : infinity;
    double t_y = dy != 0.0 ? (start_y + (dy > 0.0 ? 1 : 0) - start.y()) / dy : infinity;
    int x = start_x, y = start_y;
    while (geometry_.Contains(x, y)) {
      seen_[geometry_.Index(x, y)] = 1;
      if (t_x < t_y) {
        if (t_x > length) break;
        x += step_x;
        t_x += delta_x;
      } else {
        if (t_y > length) break;
        y += step_y;
        t_y += delta_y;
      }
    }
  }
}

}  // namespace mrslam::launcher
