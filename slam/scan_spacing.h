#ifndef MRSLAM_SLAM_SCAN_SPACING_H_
#define MRSLAM_SLAM_SCAN_SPACING_H_

#include <deque>
#include <vector>

namespace mrslam {
namespace slam {

// How far apart consecutive scans are: the median of the odometry's steps between the most
// recent scans. The loop search's defaults assume a node every map_update_distance of a
// 10 Hz laser; a sparse log (a scan every 0.7-1 m) gathers more drift per node, and
// LoopClosureForScanSpacing scales the search to it. A median over a bounded window follows
// a change of scan rate and ignores the odd long gap.
class ScanSpacing {
 public:
  // Throws std::invalid_argument for a window below 1.
  explicit ScanSpacing(int window = 500);

  // A step of metres between two consecutive scans; a negative or non-finite one is ignored.
  void Add(double step);
  // 0 before any step.
  double Median() const;
  // Median() / map_update_distance, at least 1: how many times sparser than the defaults'.
  double RatioTo(double map_update_distance) const;

  // The steps kept, oldest first, and their restoration (a checkpoint's).
  std::vector<double> steps() const { return {steps_.begin(), steps_.end()}; }
  void Restore(const std::vector<double>& steps);

 private:
  int window_;
  std::deque<double> steps_;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SCAN_SPACING_H_
