#ifndef MRSLAM_DATASETS_REFERENCE_MAP_H_
#define MRSLAM_DATASETS_REFERENCE_MAP_H_

#include <vector>

#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "slam/sensor_data.h"

namespace mrslam {
namespace datasets {

struct ReferenceMapOptions {
  double resolution = 0.05;  // m per cell
  // Returns farther than this are left out: long real readings are sparse and noisy.
  double max_range = 20.0;  // m
  // A cell hit in at least this share of the beams that reached it is a wall.
  double occupied_share = 0.3;
  double margin = 1.0;  // m of unknown around the hits
};

// A log's scans inserted at their reference poses: the best map of the building that a
// report can compare the robots' maps against when there is no floor plan. Beams without a
// return mark nothing (the logs' no-return value says nothing about where the walls are).
OccupancyGrid BuildReferenceMap(const std::vector<slam::LaserScan>& scans,
                                const std::vector<Rigid2>& poses,
                                const ReferenceMapOptions& options = {});

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_REFERENCE_MAP_H_
