#ifndef MRSLAM_SIM_APP_SENSOR_PUBLISHER_H_
#define MRSLAM_SIM_APP_SENSOR_PUBLISHER_H_

#include <string>
#include <vector>

#include "lcmio/node.h"
#include "sim/world/sensor_data.h"

namespace mrslam::sim {

// Publishes what the world (or a log player) produced on the robots' sensor channels:
// <ROBOT>_ODOM, <ROBOT>_GROUND_TRUTH and <ROBOT>_SCAN, the messages the real robots' drivers
// would send. `robots[i]` is the name of robot index i.
class SensorPublisher {
 public:
  SensorPublisher(std::vector<std::string> robots, lcmio::Node* node)
      : robots_(std::move(robots)), node_(node) {}

  // Odometry first, then ground truth, then scans, so that a scan's odometry is there first.
  void Publish(const SensorOutput& output);

 private:
  std::vector<std::string> robots_;
  lcmio::Node* node_;
};

}  // namespace mrslam::sim

#endif  // MRSLAM_SIM_APP_SENSOR_PUBLISHER_H_
