#include "sim/app/sensor_publisher.h"

#include <mrslam/laser_scan_t.hpp>
#include <mrslam/odometry_t.hpp>

#include "lcmio/channels.h"

namespace mrslam::sim {
namespace {

// Odometry and ground truth share the wire type and the fields.
template <typename Reading>
mrslam::odometry_t OdometryMessage(const Reading& reading, const std::string& robot) {
  mrslam::odometry_t msg{};
  msg.utime = reading.utime;
  msg.robot = robot;
  msg.x = reading.pose.x();
  msg.y = reading.pose.y();
  msg.theta = reading.pose.angle();
  msg.linear_velocity = reading.linear_velocity;
  msg.angular_velocity = reading.angular_velocity;
  return msg;
}

}  // namespace

void SensorPublisher::Publish(const SensorOutput& output) {
  for (const auto& odom : output.odometry) {
    mrslam::odometry_t msg = OdometryMessage(odom, robots_.at(odom.robot));
    node_->Publish(lcmio::OdomChannel(msg.robot), &msg);
  }
  for (const auto& truth : output.ground_truth) {
    mrslam::odometry_t msg = OdometryMessage(truth, robots_.at(truth.robot));
    node_->Publish(lcmio::GroundTruthChannel(msg.robot), &msg);
  }
  for (const auto& scan : output.scans) {
    mrslam::laser_scan_t msg{};
    msg.utime = scan.utime;
    msg.robot = robots_.at(scan.robot);
    msg.angle_min = scan.angle_min;
    msg.angle_increment = scan.angle_increment;
    msg.range_min = scan.range_min;
    msg.range_max = scan.range_max;
    msg.num_ranges = static_cast<int32_t>(scan.ranges.size());
    msg.ranges = scan.ranges;
    node_->Publish(lcmio::ScanChannel(msg.robot), &msg);
  }
}

}  // namespace mrslam::sim
