#ifndef MRSLAM_DATASETS_OFFLINE_OUTPUTS_H_
#define MRSLAM_DATASETS_OFFLINE_OUTPUTS_H_

#include <string>
#include <vector>

#include "common/rigid2.h"
#include "datasets/offline_slam.h"

namespace mrslam {
namespace datasets {

// What `mrslam slam --out DIR` writes. Each throws std::runtime_error naming the path when
// the file cannot be written.

// TUM trajectory: `t x y z qx qy qz qw` per pose, in order, at full precision.
void WriteTum(const std::string& path, const std::vector<double>& times,
              const std::vector<Rigid2>& poses);

// The SLAM map with the estimated trajectory (red) and the reference (green) drawn on it,
// both in the map's frame.
void WriteFinalImage(const std::string& path, const OfflineSlamRun& run);

// DIR/map.pgm + map.yaml, trajectory.tum, reference.tum and final.png.
void WriteOfflineOutputs(const std::string& dir, const OfflineSlamRun& run);

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_OFFLINE_OUTPUTS_H_
