#ifndef MRSLAM_DATASETS_CARMEN_LOG_H_
#define MRSLAM_DATASETS_CARMEN_LOG_H_

#include <istream>
#include <string>
#include <vector>

#include "common/rigid2.h"
#include "slam/sensor_data.h"

namespace mrslam {
namespace datasets {

// One laser scan of a CARMEN log (an FLASER or ROBOTLASER1 line).
struct LogScan {
  int line = 0;           // 1-based line number in the file
  double time = 0.0;      // s since the log's first scan (from the log, or from order)
  slam::LaserScan scan;   // ranges and the laser geometry from the log (time = this->time)
  Rigid2 reference_pose;  // the pose on the scan line (the reference trajectory)
  Rigid2 odometry_pose;   // the scan line's odometry fields
};

struct CarmenLog {
  std::string path;
  std::vector<LogScan> scans;      // in file order
  bool times_from_order = false;   // timestamps unusable: times made from scan order
  bool has_real_odometry = false;  // odometry differs from the reference poses
  // The reading taken as "no return" (every scan's range_max); 0 when the log has none.
  double no_return_range = 0.0;
  // How many readings were at or above no_return_range (made "no return" for the SLAM).
  int no_return_readings = 0;
};

// Reads a CARMEN log, gzip-compressed or plain text (told apart by the gzip magic bytes).
// Throws InputError naming the file, the line and the field on malformed input.
CarmenLog ReadCarmenLog(const std::string& path);
// Parses a plain-text CARMEN log; `name` is the file name that error messages carry.
CarmenLog ParseCarmenLog(std::istream& in, const std::string& name);

// Scans with from <= time <= to (s since the first scan); to < 0 means to the end.
std::vector<LogScan> SelectStretch(const CarmenLog& log, double from, double to);

// The CARMEN logs in a folder (*.log, *.clf, either also .gz), sorted by path. Throws
// InputError naming the folder when it cannot be listed.
std::vector<std::string> CarmenLogsIn(const std::string& dir);
// A log's name: its file name up to the first '.' ("intel-corrected" for
// intel-corrected.log.gz).
std::string CarmenLogName(const std::string& path);

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_CARMEN_LOG_H_
