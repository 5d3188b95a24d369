#ifndef MRSLAM_SLAM_SLAM_OPTIONS_READER_H_
#define MRSLAM_SLAM_SLAM_OPTIONS_READER_H_

#include "common/options_section.h"
#include "slam/slam_processor.h"

namespace mrslam {
namespace slam {

// Reads SlamOptions from a scenario's `slam:` section over the defaults. Keys are the field
// names of SlamOptions (slam/slam_processor.h) and of its nested option structs, which are
// nested mappings (`map: {resolution: 0.05, log_odds: {hit_probability: 0.9}}`). Shorthands
// kept from the first scenario format: `resolution` (map.resolution), `update_distance`,
// `update_angle` (map_update_distance, map_update_angle), `line_smoothing`
// (line_smoother.enabled), `wall_landmarks` (line_landmarks.enabled), and `loop_closure:
// true|false` (loop_closure.enabled). Keys the caller read from `section` before (its
// process's own) are allowed; any other key, a wrong type or a value SlamProcessor would
// refuse throws InputError naming the file and the key.
SlamOptions ReadSlamOptions(Section& section);

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SLAM_OPTIONS_READER_H_
