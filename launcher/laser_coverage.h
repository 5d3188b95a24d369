#ifndef MRSLAM_LAUNCHER_LASER_COVERAGE_H_
#define MRSLAM_LAUNCHER_LASER_COVERAGE_H_

#include <cstdint>
#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"

namespace mrslam::launcher {

// What the robots' lasers saw, cast from their true poses onto the floor plan's cells: the
// area a run explored, whatever its SLAM and merger then made of it. Coverage measured on the
// placed maps also loses the cells that drift or a misplaced merge moved; the two figures
// side by side tell exploration from map error. For reports only: never robot-side.
class LaserCoverage {
 public:
  explicit LaserCoverage(const GridGeometry& floor_plan) : geometry_(floor_plan) {
    seen_.assign(geometry_.NumCells(), 0);
  }

  // One scan taken at `world_pose` (the laser at the robot's centre, as the simulator and the
  // log player publish it): every cell a beam crosses up to its return, or up to range_max for
  // a beam without one. Beams with a NaN or negative range are skipped.
  void AddScan(const Rigid2& world_pose, double angle_min, double angle_increment, double range_max,
               const std::vector<float>& ranges);
  bool Seen(size_t cell) const { return seen_[cell] != 0; }
  const GridGeometry& geometry() const { return geometry_; }

 private:
  GridGeometry geometry_;
  std::vector<uint8_t> seen_;
};

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_LASER_COVERAGE_H_
