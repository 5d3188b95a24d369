#ifndef MRSLAM_SLAM_APP_SLAM_CONFIG_H_
#define MRSLAM_SLAM_APP_SLAM_CONFIG_H_

#include "common/options_section.h"
#include "slam/slam_processor.h"

namespace mrslam {
namespace slam {

struct SlamProcessOptions {
  SlamOptions slam;
  // Simulation seconds between two <ROBOT>_MAP messages (key `map_period`).
  double map_period_s = 1.0;
};

// The scenario's `slam:` section: `map_period` and every key of ReadSlamOptions
// (slam/slam_options_reader.h). Throws InputError naming the file and key on a bad value or
// an unknown key.
SlamProcessOptions ReadSlamProcessOptions(Section& section);

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_APP_SLAM_CONFIG_H_
