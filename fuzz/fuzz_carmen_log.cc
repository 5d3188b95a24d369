// Fuzzes the CARMEN log reader. The first input byte picks the path; the rest is the log:
//   even: parsed from memory (ParseCarmenLog);
//   odd:  written to a file and read as a user's log would be (ReadCarmenLog: gzip or plain,
//         told apart by the magic bytes, so compressed inputs reach zlib too).
// Bad input must come out as mrslam::InputError; any other exception or crash is a bug, and so
// is a log that parses into scans the SLAM could not trust.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "common/errors.h"
#include "datasets/carmen_log.h"
#include "fuzz/fuzz_util.h"

namespace {

const mrslam::fuzz::ScratchDir& Dir() {
  static const mrslam::fuzz::ScratchDir* dir = new mrslam::fuzz::ScratchDir();
  return *dir;
}

bool Finite(const mrslam::Rigid2& pose) {
  return std::isfinite(pose.translation().x()) && std::isfinite(pose.translation().y()) &&
         std::isfinite(pose.angle());
}

void CheckScan(const mrslam::datasets::LogScan& s) {
  const mrslam::slam::LaserScan& scan = s.scan;
  if (scan.ranges.empty()) mrslam::fuzz::Fail("a scan without ranges was accepted");
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) ||
      !(scan.angle_increment > 0.0f)) {
    mrslam::fuzz::Fail("a scan's angles are not finite and increasing");
  }
  if (!std::isfinite(scan.range_max) || !(scan.range_max > scan.range_min)) {
    mrslam::fuzz::Fail("a scan's range limits are not finite and ordered");
  }
  if (!Finite(s.reference_pose) || !Finite(s.odometry_pose) || !std::isfinite(s.time)) {
    mrslam::fuzz::Fail("a scan's pose or time is not finite");
  }
}

void CheckLog(const mrslam::datasets::CarmenLog& log) {
  for (size_t i = 0; i < log.scans.size(); ++i) {
    CheckScan(log.scans[i]);
    if (i > 0 && log.scans[i].time < log.scans[i - 1].time) {
      mrslam::fuzz::Fail("scan times go backwards");
    }
  }
  // Every stretch of a readable log is readable too.
  (void)mrslam::datasets::SelectStretch(log, 0.0, -1.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const bool from_file = (data[0] & 1) != 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    if (from_file) {
      const std::string path = Dir().File("input.log");
      mrslam::fuzz::WriteFile(path, text);
      CheckLog(mrslam::datasets::ReadCarmenLog(path));
    } else {
      std::istringstream in(text);
      CheckLog(mrslam::datasets::ParseCarmenLog(in, "input.log"));
    }
  } catch (const mrslam::InputError&) {
    // Expected for malformed logs.
  }
  return 0;
}
