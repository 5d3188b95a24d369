#include "datasets/carmen_log.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/errors.h"

namespace mrslam {
namespace datasets {
namespace {

// More beams than any planar laser has: a larger count is a corrupt field, not a scan.
constexpr long kMaxBeams = 100000;
// The no-return value is the largest reading when readings within this of it are at least
// kNoReturnMinCount and kNoReturnDominance times as many as those in the metre below them:
// a spike at the top of the range histogram that the scene's own ranges do not reach.
constexpr double kNoReturnClusterWidth = 0.1;  // m: a sensor's quantisation of its max
constexpr int kNoReturnMinCount = 10;
constexpr int kNoReturnDominance = 10;
// Odometry whose motion between two scans differs from the reference motion by more than
// this is real odometry (the corrected logs repeat the poses to their printed precision).
constexpr double kOdometryTolerance = 0.01;  // m and rad
// Shorter readings are a laser's error codes (0), not distances: invalid.
constexpr float kMinRange = 0.01f;  // m
// No laser measures this far; a larger length is a corrupt field, and it would overflow the
// float a scan stores.
constexpr double kMaxLength = 1e5;  // m

std::string FormatBound(double bound) {
  std::ostringstream text;
  text << bound;
  return text.str();
}

// One line split into fields, with what an error message needs to name it.
struct Fields {
  const std::string& file;
  int line;
  std::string type;
  std::vector<std::string> values;  // values[0] is the message type

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(file + ":" + std::to_string(line) + ": " + type + " " + field + ": " + what);
  }
  void RequireAtLeast(size_t count, const std::string& field) const {
    if (values.size() < count) {
      Fail(field, "truncated line: needs at least " + std::to_string(count) + " fields, has " +
                      std::to_string(values.size()));
    }
  }
  double Number(size_t index, const std::string& field) const {
    RequireAtLeast(index + 1, field);
    const std::string& text = values[index];
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE) {
      Fail(field, "not a number: '" + text + "'");
    }
    if (!std::isfinite(value)) Fail(field, "not finite: '" + text + "'");
    return value;
  }
  // A distance or an angle the scan stores as a float.
  float Bounded(size_t index, const std::string& field, double bound) const {
    const double value = Number(index, field);
    if (std::fabs(value) > bound) {
      Fail(field, "beyond +-" + FormatBound(bound) + ": '" + values[index] + "'");
    }
    return static_cast<float>(value);
  }
  float Length(size_t index, const std::string& field) const {
    return Bounded(index, field, kMaxLength);
  }
  long Count(size_t index, const std::string& field) const {
    const double value = Number(index, field);
    if (value < 0 || value > kMaxBeams || value != std::floor(value)) {
      Fail(field, "not a count in [0, " + std::to_string(kMaxBeams) + "]: '" + values[index] + "'");
    }
    return static_cast<long>(value);
  }
  Rigid2 Pose(size_t index, const std::string& field) const {
    return Rigid2(Number(index, field + " x"), Number(index + 1, field + " y"),
                  Number(index + 2, field + " theta"));
  }
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> values;
  std::istringstream stream(line);
  std::string value;
  while (stream >> value) values.push_back(value);
  return values;
}

std::vector<float> Ranges(const Fields& f, size_t first, long count) {
  std::vector<float> ranges(count);
  for (long i = 0; i < count; ++i) {
    ranges[i] = f.Length(first + i, "range " + std::to_string(i + 1));
  }
  return ranges;
}

// The fields after the poses: timestamp, host, logger timestamp (the last two optional).
void CheckTail(const Fields& f, size_t timestamp_index, long beams) {
  if (f.values.size() > timestamp_index + 3) {
    f.Fail("beam count", std::to_string(beams) + " beams need " +
                             std::to_string(timestamp_index + 3) + " fields, the line has " +
                             std::to_string(f.values.size()));
  }
}

// FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp [host logger_timestamp]. The
// n ranges span 180 degrees from -90 counter-clockwise; an even count leaves out the beam
// at +90 (CARMEN: 180 beams are 1 degree apart, 361 are 0.5 degree apart).
LogScan ParseFlaser(const Fields& f, double* timestamp) {
  const long n = f.Count(1, "beam count");
  if (n < 2) f.Fail("beam count", "needs at least 2 beams, has " + std::to_string(n));
  f.RequireAtLeast(n + 9, "timestamp");
  CheckTail(f, n + 8, n);
  LogScan s;
  s.line = f.line;
  s.scan.ranges = Ranges(f, 2, n);
  s.scan.angle_min = static_cast<float>(-M_PI / 2.0);
  s.scan.angle_increment = static_cast<float>(M_PI / static_cast<double>(n % 2 ? n - 1 : n));
  s.reference_pose = f.Pose(n + 2, "pose");
  s.odometry_pose = f.Pose(n + 5, "odometry");
  *timestamp = f.Number(n + 8, "timestamp");
  return s;
}

// ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r1..rn
// m e1..em laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv forward_safety
// side_safety turn_axis timestamp [host logger_timestamp]. Both poses are in the same
// corrected frame and the scan is taken at the laser: the laser pose is reference and
// odometry alike.
LogScan ParseRobotLaser(const Fields& f, double* timestamp) {
  const long n = f.Count(8, "beam count");
  if (n < 2) f.Fail("beam count", "needs at least 2 beams, has " + std::to_string(n));
  const long m = f.Count(n + 9, "remission count");
  const size_t pose_index = n + m + 10;
  f.RequireAtLeast(pose_index + 12, "timestamp");
  CheckTail(f, pose_index + 11, n);
  LogScan s;
  s.line = f.line;
  s.scan.angle_min = f.Bounded(2, "start angle", 2.0 * M_PI);
  const double resolution = f.Number(4, "angular resolution");
  // The beams must turn counter-clockwise and cover at most one full turn.
  if (!(resolution > 0.0) || (n - 1) * resolution > 2.0 * M_PI + 1e-6) {
    f.Fail("angular resolution",
           "must be > 0 rad and give at most 2 pi over " + std::to_string(n) + " beams");
  }
  s.scan.angle_increment = static_cast<float>(resolution);
  const double max_range = f.Length(5, "maximum range");
  if (!(max_range > kMinRange)) f.Fail("maximum range", "must be > 0.01 m");
  s.scan.range_max = static_cast<float>(max_range);
  s.scan.ranges = Ranges(f, 9, n);
  for (long i = 0; i < m; ++i) f.Number(n + 10 + i, "remission " + std::to_string(i + 1));
  s.reference_pose = f.Pose(pose_index, "laser pose");
  f.Pose(pose_index + 3, "robot pose");
  s.odometry_pose = s.reference_pose;
  *timestamp = f.Number(pose_index + 11, "timestamp");
  return s;
}

// The value of PARAM robot_front_laser_max, the laser's configured maximum, if present.
void ReadParam(const Fields& f, double* laser_max) {
  if (f.values.size() < 3 || f.values[1] != "robot_front_laser_max") return;
  const double value = f.Length(2, "robot_front_laser_max");
  if (value > 0.0) *laser_max = value;
}

// The log's no-return reading (see kNoReturnClusterWidth), or 0 when there is none.
double DetectNoReturnRange(const std::vector<LogScan>& scans) {
  std::vector<float> all;
  for (const LogScan& s : scans) all.insert(all.end(), s.scan.ranges.begin(), s.scan.ranges.end());
  if (all.empty()) return 0.0;
  const float top = *std::max_element(all.begin(), all.end());
  float cluster_low = top;
  int cluster = 0, below = 0;
  for (float r : all) {
    if (r >= top - kNoReturnClusterWidth) {
      ++cluster;
      cluster_low = std::min(cluster_low, r);
    } else if (r >= top - kNoReturnClusterWidth - 1.0) {
      ++below;
    }
  }
  if (cluster < kNoReturnMinCount || cluster < kNoReturnDominance * below) return 0.0;
  return cluster_low;
}

// Sets each scan's range limits: readings at or above the no-return value (or the PARAM
// maximum, or a ROBOTLASER1 line's own maximum, whichever is smallest) are "no return".
void ApplyRangeLimits(double param_max, CarmenLog* log) {
  const double detected = DetectNoReturnRange(log->scans);
  double limit = std::numeric_limits<double>::infinity();
  if (detected > 0.0) limit = detected;
  if (param_max > 0.0) limit = std::min(limit, param_max);
  log->no_return_range = std::isfinite(limit) ? limit : 0.0;
  for (LogScan& s : log->scans) {
    double scan_limit = limit;
    if (s.scan.range_max > 0.0f) scan_limit = std::min<double>(scan_limit, s.scan.range_max);
    if (!std::isfinite(scan_limit)) {
      // No no-return value: every finite reading is a return.
      const float top = *std::max_element(s.scan.ranges.begin(), s.scan.ranges.end());
      scan_limit = std::nextafter(std::max(top, 0.0f), std::numeric_limits<float>::max());
    }
    // A limit at or under the shortest valid reading leaves every reading "no return"; just
    // above it says the same with ordered limits, which the SLAM relies on.
    s.scan.range_max = std::max(static_cast<float>(scan_limit),
                                std::nextafter(kMinRange, std::numeric_limits<float>::max()));
    s.scan.range_min = kMinRange;
    for (float r : s.scan.ranges) log->no_return_readings += slam::IsNoReturn(s.scan, r);
  }
}

// Timestamps that do not strictly increase (repeated, all zero, wrapped) are replaced by
// times from the scan order: evenly spread over the log's span when it is positive, else
// 1 s apart.
void AssignTimes(const std::vector<double>& stamps, CarmenLog* log) {
  bool increasing = true;
  for (size_t i = 1; i < stamps.size(); ++i) increasing = increasing && stamps[i] > stamps[i - 1];
  log->times_from_order = !increasing;
  const size_t n = stamps.size();
  double period = 1.0;
  if (n > 1 && stamps.back() > stamps.front()) period = (stamps.back() - stamps.front()) / (n - 1);
  for (size_t i = 0; i < n; ++i) {
    LogScan& s = log->scans[i];
    s.time = increasing ? stamps[i] - stamps.front() : period * static_cast<double>(i);
    s.scan.time = s.time;
  }
}

bool OdometryDiffers(const std::vector<LogScan>& scans) {
  for (size_t i = 1; i < scans.size(); ++i) {
    const Rigid2 reference = scans[i - 1].reference_pose.inverse() * scans[i].reference_pose;
    const Rigid2 odometry = scans[i - 1].odometry_pose.inverse() * scans[i].odometry_pose;
    const Rigid2 difference = reference.inverse() * odometry;
    if (difference.translation().norm() > kOdometryTolerance ||
        std::abs(difference.angle()) > kOdometryTolerance) {
      return true;
    }
  }
  return false;
}

std::string ReadGzip(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(path + ": cannot open");
  std::string text;
  char buffer[1 << 16];
  int read = 0;
  while ((read = gzread(file, buffer, sizeof(buffer))) > 0) text.append(buffer, read);
  int error = Z_OK;
  const char* message = gzerror(file, &error);
  const bool failed = read < 0 || (error != Z_OK && error != Z_STREAM_END);
  const std::string reason = failed ? message : "";
  gzclose(file);
  if (failed) throw InputError(path + ": gzip data is corrupt: " + reason);
  return text;
}

}  // namespace

CarmenLog ParseCarmenLog(std::istream& in, const std::string& name) {
  CarmenLog log;
  log.path = name;
  std::vector<double> stamps;
  double param_max = 0.0;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    Fields f{name, number, "", Split(line)};
    if (f.values.empty()) continue;
    f.type = f.values[0];
    double stamp = 0.0;
    if (f.type == "FLASER") {
      log.scans.push_back(ParseFlaser(f, &stamp));
    } else if (f.type == "ROBOTLASER1") {
      log.scans.push_back(ParseRobotLaser(f, &stamp));
    } else {
      if (f.type == "PARAM") ReadParam(f, &param_max);
      continue;  // ODOM, NEFF, SYNC, comments and other messages carry no scan
    }
    stamps.push_back(stamp);
  }
  ApplyRangeLimits(param_max, &log);
  AssignTimes(stamps, &log);
  log.has_real_odometry = OdometryDiffers(log.scans);
  return log;
}

CarmenLog ReadCarmenLog(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open");
  char magic[2] = {0, 0};
  file.read(magic, 2);
  const bool gzip = file.gcount() == 2 && static_cast<unsigned char>(magic[0]) == 0x1f &&
                    static_cast<unsigned char>(magic[1]) == 0x8b;
  std::string text;
  if (gzip) {
    file.close();
    text = ReadGzip(path);
  } else {
    file.seekg(0);
    std::ostringstream buffer;
    buffer << file.rdbuf();
    text = buffer.str();
  }
  std::istringstream in(text);
  return ParseCarmenLog(in, path);
}

std::vector<LogScan> SelectStretch(const CarmenLog& log, double from, double to) {
  std::vector<LogScan> stretch;
  for (const LogScan& s : log.scans) {
    if (s.time >= from && (to < 0.0 || s.time <= to)) stretch.push_back(s);
  }
  return stretch;
}

std::vector<std::string> CarmenLogsIn(const std::string& dir) {
  namespace fs = std::filesystem;
  const auto is_log = [](const fs::path& path) {
    std::string file = path.filename().string();
    if (file.size() > 3 && file.compare(file.size() - 3, 3, ".gz") == 0)
      file.resize(file.size() - 3);
    const std::string extension = fs::path(file).extension().string();
    return extension == ".log" || extension == ".clf";
  };
  std::error_code error;
  std::vector<std::string> logs;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.is_regular_file() && is_log(entry.path())) logs.push_back(entry.path().string());
  }
  if (error) throw InputError(dir + ": cannot list the folder: " + error.message());
  std::sort(logs.begin(), logs.end());
  return logs;
}

std::string CarmenLogName(const std::string& path) {
  const std::string file = std::filesystem::path(path).filename().string();
  return file.substr(0, file.find('.'));
}

}  // namespace datasets
}  // namespace mrslam
