#ifndef MRSLAM_LCMIO_CHANNELS_H_
#define MRSLAM_LCMIO_CHANNELS_H_

#include <string>

namespace mrslam::lcmio {

// Per-robot channels are "<ROBOT>_<KIND>" with the robot name upper-cased; the table is in
// lcmtypes/README.md.
std::string RobotChannel(const std::string& robot, const std::string& kind);
inline std::string ScanChannel(const std::string& r) { return RobotChannel(r, "SCAN"); }
inline std::string OdomChannel(const std::string& r) { return RobotChannel(r, "ODOM"); }
inline std::string GroundTruthChannel(const std::string& r) {
  return RobotChannel(r, "GROUND_TRUTH");
}
inline std::string PoseChannel(const std::string& r) { return RobotChannel(r, "POSE"); }
inline std::string MapChannel(const std::string& r) { return RobotChannel(r, "MAP"); }
inline std::string CmdChannel(const std::string& r) { return RobotChannel(r, "CMD"); }
inline std::string StatusChannel(const std::string& r) { return RobotChannel(r, "STATUS"); }
inline std::string TargetChannel(const std::string& r) { return RobotChannel(r, "TARGET"); }
inline std::string PathChannel(const std::string& r) { return RobotChannel(r, "PATH"); }

inline const char kMergedMapChannel[] = "MERGED_MAP";
inline const char kMapTransformsChannel[] = "MAP_TRANSFORMS";
inline const char kMergeAttemptChannel[] = "MERGE_ATTEMPTS";
inline const char kFrontiersChannel[] = "FRONTIERS";
inline const char kExplorationStatusChannel[] = "EXPLORATION_STATUS";
inline const char kClockChannel[] = "SIM_CLOCK";
inline const char kClockAckChannel[] = "SIM_CLOCK_ACK";
inline const char kParticipantsChannel[] = "PARTICIPANTS";
inline const char kFaultChannel[] = "FAULTS";

// The URL every process uses unless told otherwise: ttl=0 keeps traffic on this host.
inline const char kDefaultLcmUrl[] = "udpm://239.255.76.67:7667?ttl=0";

// The name of a robot_status_t state (operation, pause, stopped, failure), "unknown" else.
const char* RobotStateName(int state);

// flag (if not empty) > $MRSLAM_LCM_URL > $LCM_DEFAULT_URL (LCM's own variable) >
// kDefaultLcmUrl.
std::string ResolveLcmUrl(const std::string& flag_value);

}  // namespace mrslam::lcmio

#endif  // MRSLAM_LCMIO_CHANNELS_H_
