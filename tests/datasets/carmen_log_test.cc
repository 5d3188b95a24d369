#include "datasets/carmen_log.h"

#include <zlib.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"

namespace mrslam {
namespace datasets {
namespace {

// An FLASER line: ranges, pose, odometry (the pose unless given), timestamp.
std::string Flaser(const std::vector<double>& ranges, const Rigid2& pose, double stamp,
                   const Rigid2* odometry = nullptr) {
  const Rigid2& odom = odometry ? *odometry : pose;
  std::ostringstream line;
  line.precision(10);
  line << "FLASER " << ranges.size();
  for (double r : ranges) line << " " << r;
  line << " " << pose.x() << " " << pose.y() << " " << pose.angle() << " " << odom.x() << " "
       << odom.y() << " " << odom.angle() << " " << stamp << " pippo " << stamp << "\n";
  return line.str();
}

std::vector<double> Ranges(int beams, double value) { return std::vector<double>(beams, value); }

CarmenLog Parse(const std::string& text) {
  std::istringstream in(text);
  return ParseCarmenLog(in, "test.log");
}

// The message of the InputError that parsing `text` throws ("" when none is thrown).
std::string ParseError(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST_CASE("FLASER with 180 beams: 1 degree apart from -90 degrees, poses and times") {
  const std::string text = "# comment\nPARAM robot_frontlaser_offset 0.0 nohost 0\n" +
                           Flaser(Ranges(180, 2.0), Rigid2(1.0, 2.0, 0.5), 100.0) +
                           "ODOM 1 2 0.5 0 0 0 100.1 pippo 100.1\nNEFF 15\n" +
                           Flaser(Ranges(180, 3.0), Rigid2(1.5, 2.0, 0.6), 102.5);
  const CarmenLog log = Parse(text);
  REQUIRE(log.scans.size() == 2);
  const LogScan& first = log.scans[0];
  CHECK(first.line == 3);
  CHECK(log.scans[1].line == 6);
  CHECK(first.scan.ranges.size() == 180);
  CHECK(first.scan.angle_min == Approx(-M_PI / 2));
  CHECK(first.scan.angle_increment == Approx(M_PI / 180));
  CHECK(first.reference_pose.x() == Approx(1.0));
  CHECK(first.reference_pose.y() == Approx(2.0));
  CHECK(first.reference_pose.angle() == Approx(0.5));
  CHECK(first.time == 0.0);
  CHECK(log.scans[1].time == Approx(2.5));
  CHECK(log.scans[1].scan.time == Approx(2.5));
  CHECK_FALSE(log.times_from_order);
  CHECK_FALSE(log.has_real_odometry);
  // No reading stands out at the top: every reading is a return.
  CHECK(log.no_return_readings == 0);
  CHECK(slam::IsReturn(log.scans[1].scan, 3.0f));
}

TEST_CASE("FLASER with 361 beams spans 180 degrees at 0.5 degree") {
  const CarmenLog log = Parse(Flaser(Ranges(361, 1.0), Rigid2(), 1.0));
  REQUIRE(log.scans.size() == 1);
  const slam::LaserScan& scan = log.scans[0].scan;
  CHECK(scan.ranges.size() == 361);
  CHECK(scan.angle_increment == Approx(M_PI / 360));
  CHECK(scan.angle_min + 360 * scan.angle_increment == Approx(M_PI / 2));
}

TEST_CASE("the frequent largest reading, apart from the rest, is the no-return value") {
  std::string text;
  for (int i = 0; i < 4; ++i) {
    std::vector<double> ranges = Ranges(180, 1.0 + i);
    for (int b = 0; b < 10; ++b) ranges[b] = 81.83;  // the sensor's "nothing seen"
    text += Flaser(ranges, Rigid2(0.5 * i, 0.0, 0.0), i);
  }
  const CarmenLog log = Parse(text);
  CHECK(log.no_return_range == Approx(81.83));
  CHECK(log.no_return_readings == 40);
  const slam::LaserScan& scan = log.scans[2].scan;
  CHECK(slam::IsNoReturn(scan, scan.ranges[0]));
  CHECK(slam::IsReturn(scan, scan.ranges[50]));
}

TEST_CASE("a largest reading that is rare or not apart from the rest stays a return") {
  std::vector<double> ranges = Ranges(180, 5.0);
  for (int b = 0; b < 5; ++b) ranges[b] = 40.0;  // too few to be the no-return value
  CarmenLog log = Parse(Flaser(ranges, Rigid2(), 0.0));
  CHECK(log.no_return_readings == 0);
  CHECK(slam::IsReturn(log.scans[0].scan, 40.0f));
  // Many readings at the top, but as many just below it: the scene's own far walls.
  for (int b = 0; b < 90; ++b) ranges[b] = b % 2 ? 40.0 : 39.5;
  log = Parse(Flaser(ranges, Rigid2(), 0.0));
  CHECK(log.no_return_readings == 0);
}

TEST_CASE("PARAM robot_front_laser_max caps the range") {
  const CarmenLog log = Parse("PARAM robot_front_laser_max 50 1.0 b21 1.0\n" +
                              Flaser(Ranges(180, 60.0), Rigid2(), 0));
  CHECK(log.no_return_range == Approx(50.0));
  CHECK(log.no_return_readings == 180);
}

TEST_CASE("a range limit under the shortest valid reading keeps the limits ordered") {
  // Every reading is then "no return", and range_max stays above range_min.
  for (const std::string& log_text :
       {"PARAM robot_front_laser_max 0.005 1.0 b21 1.0\n" + Flaser(Ranges(180, 2.0), Rigid2(), 0),
        Flaser(Ranges(180, 0.0), Rigid2(), 0)}) {
    const CarmenLog log = Parse(log_text);
    REQUIRE(log.scans.size() == 1);
    const slam::LaserScan& scan = log.scans[0].scan;
    CHECK(scan.range_max > scan.range_min);
    for (float r : scan.ranges) CHECK_FALSE(slam::IsReturn(scan, r));
  }
  std::ostringstream robot_laser;
  robot_laser << "ROBOTLASER1 0 -2.0 4.0 0.01 0.005 0.01 0 5 1 2 3 4 5 0";
  robot_laser << " 1.0 2.0 0.3 0.9 2.0 0.3 0.1 0.0 0.2 0.1 0.0 12.5 host 12.5\n";
  CHECK(ParseError(robot_laser.str()).find("test.log:1: ROBOTLASER1 maximum range") == 0);
}

TEST_CASE("repeated, zero or wrapping timestamps give times from the scan order") {
  for (const std::vector<double>& stamps :
       {std::vector<double>{1.13486e9, 1.13486e9, 1.13487e9}, std::vector<double>{0, 0, 0},
        std::vector<double>{3599.0, 3600.5, 2.0}}) {
    std::string text;
    for (size_t i = 0; i < stamps.size(); ++i) {
      text += Flaser(Ranges(180, 2.0), Rigid2(0.5 * i, 0, 0), stamps[i]);
    }
    const CarmenLog log = Parse(text);
    CHECK(log.times_from_order);
    REQUIRE(log.scans.size() == 3);
    CHECK(log.scans[0].time == 0.0);
    CHECK(log.scans[1].time > log.scans[0].time);
    CHECK(log.scans[2].time > log.scans[1].time);
  }
  // A positive span is spread evenly: 10 s over two periods.
  const CarmenLog log =
      Parse(Flaser(Ranges(180, 2), Rigid2(), 5) + Flaser(Ranges(180, 2), Rigid2(), 5) +
            Flaser(Ranges(180, 2), Rigid2(), 15));
  CHECK(log.scans[1].time == Approx(5.0));
  CHECK(log.scans[2].time == Approx(10.0));
}

TEST_CASE("odometry fields that move unlike the poses are real odometry") {
  const Rigid2 odometry_a(10.0, 0.0, 0.0), odometry_b(10.2, 0.0, 0.0);
  const CarmenLog log = Parse(Flaser(Ranges(180, 2), Rigid2(0, 0, 0), 1, &odometry_a) +
                              Flaser(Ranges(180, 2), Rigid2(0.5, 0, 0), 2, &odometry_b));
  CHECK(log.has_real_odometry);
  CHECK(log.scans[1].odometry_pose.x() == Approx(10.2));
  // Odometry in another frame, moving as the poses do, is not.
  const Rigid2 shifted_a(10.0, 0.0, 0.0), shifted_b(10.5, 0.0, 0.0);
  CHECK_FALSE(Parse(Flaser(Ranges(180, 2), Rigid2(0, 0, 0), 1, &shifted_a) +
                    Flaser(Ranges(180, 2), Rigid2(0.5, 0, 0), 2, &shifted_b))
                  .has_real_odometry);
}

TEST_CASE("ROBOTLASER1 carries its own geometry and range limit") {
  std::ostringstream line;
  line << "ROBOTLASER1 0 -2.0 4.0 0.01 5.6 0.01 0 5";
  for (double r : {1.0, 2.0, 5.6, 3.0, 4.0}) line << " " << r;
  line << " 2 0.5 0.5";                             // two remissions
  line << " 1.0 2.0 0.3 0.9 2.0 0.3";               // laser pose, robot pose
  line << " 0.1 0.0 0.2 0.1 0.0 12.5 host 12.5\n";  // tv rv safety turn_axis timestamp
  const CarmenLog log = Parse(line.str());
  REQUIRE(log.scans.size() == 1);
  const LogScan& s = log.scans[0];
  CHECK(s.scan.ranges.size() == 5);
  CHECK(s.scan.angle_min == Approx(-2.0));
  CHECK(s.scan.angle_increment == Approx(0.01));
  CHECK(s.scan.range_max == Approx(5.6));
  CHECK(slam::IsNoReturn(s.scan, s.scan.ranges[2]));
  CHECK(slam::IsReturn(s.scan, s.scan.ranges[4]));
  CHECK(s.reference_pose.x() == Approx(1.0));
  CHECK(s.reference_pose.angle() == Approx(0.3));
}

TEST_CASE("a ROBOTLASER1 resolution that does not turn counter-clockwise is an InputError") {
  for (const char* resolution : {"0", "-0.01", "2.0"}) {
    std::ostringstream line;
    line << "ROBOTLASER1 0 -2.0 4.0 " << resolution << " 5.6 0.01 0 5 1 2 3 4 5 0";
    line << " 1.0 2.0 0.3 0.9 2.0 0.3 0.1 0.0 0.2 0.1 0.0 12.5 host 12.5\n";
    CHECK(ParseError(line.str()).find("test.log:1: ROBOTLASER1 angular resolution") == 0);
  }
}

TEST_CASE("SelectStretch keeps the scans between two times") {
  std::string text;
  for (int i = 0; i < 5; ++i) text += Flaser(Ranges(180, 2), Rigid2(i, 0, 0), 10.0 + i);
  const CarmenLog log = Parse(text);
  const std::vector<LogScan> stretch = SelectStretch(log, 1.0, 3.0);
  REQUIRE(stretch.size() == 3);
  CHECK(stretch.front().time == Approx(1.0));
  CHECK(stretch.back().time == Approx(3.0));
  CHECK(SelectStretch(log, 2.0, -1.0).size() == 3);
}

TEST_CASE("gzip and plain files give the same log") {
  std::string text;
  for (int i = 0; i < 3; ++i) text += Flaser(Ranges(180, 1.0 + i), Rigid2(i, 0, 0), i);
  const std::string plain = TempPath("mrslam_carmen_plain.log");
  const std::string gzipped = TempPath("mrslam_carmen.log.gz");
  std::ofstream(plain) << text;
  gzFile file = gzopen(gzipped.c_str(), "wb");
  REQUIRE(file != nullptr);
  gzwrite(file, text.data(), static_cast<unsigned>(text.size()));
  gzclose(file);
  const CarmenLog a = ReadCarmenLog(plain), b = ReadCarmenLog(gzipped);
  REQUIRE(a.scans.size() == 3);
  REQUIRE(b.scans.size() == 3);
  CHECK(b.path == gzipped);
  for (int i = 0; i < 3; ++i) {
    CHECK(a.scans[i].scan.ranges == b.scans[i].scan.ranges);
    CHECK(b.scans[i].scan.ranges[0] == Approx(1.0 + i));
    CHECK(b.scans[i].line == i + 1);
  }
  std::filesystem::remove(plain);
  std::filesystem::remove(gzipped);
  CHECK_THROWS_AS(ReadCarmenLog(TempPath("mrslam_no_such.log")), InputError);
}

TEST_CASE("a truncated line is an InputError naming the file, line and field") {
  std::string line = Flaser(Ranges(180, 2.0), Rigid2(), 1.0);
  line = line.substr(0, line.size() / 2) + "\n";
  const std::string message = ParseError(Flaser(Ranges(180, 2.0), Rigid2(), 0.0) + line);
  CHECK(message.find("test.log:2:") != std::string::npos);
  CHECK(message.find("FLASER") != std::string::npos);
  CHECK(message.find("truncated") != std::string::npos);
}

TEST_CASE("a beam count that does not match the fields is an InputError") {
  std::string line = Flaser(Ranges(180, 2.0), Rigid2(), 1.0);
  line.replace(0, 10, "FLASER 170");  // ten ranges more than the count says
  const std::string message = ParseError(line);
  CHECK(message.find("test.log:1:") != std::string::npos);
  CHECK(message.find("beam count") != std::string::npos);
  CHECK(ParseError("FLASER -3 1 2 3\n").find("beam count") != std::string::npos);
  CHECK(ParseError("FLASER many 1 2 3\n").find("test.log:1: FLASER beam count") == 0);
}

TEST_CASE("NaN, inf and unparsable numbers are InputErrors naming the field") {
  std::string nan_range = Flaser(Ranges(180, 2.0), Rigid2(), 1.0);
  nan_range.replace(nan_range.find(" 2 "), 3, " nan ");
  std::string message = ParseError("# x\n" + nan_range);
  CHECK(message.find("test.log:2: FLASER range 1: not finite") == 0);

  std::string inf_pose = Flaser(Ranges(180, 2.0), Rigid2(0.25, 0, 0), 1.0);
  inf_pose.replace(inf_pose.find(" 0.25 "), 6, " inf ");
  message = ParseError(inf_pose);
  CHECK(message.find("test.log:1: FLASER pose x: not finite") == 0);

  std::string bad_number = Flaser(Ranges(180, 2.0), Rigid2(), 1.0);
  bad_number.replace(bad_number.find(" 2 "), 3, " 2.x ");
  message = ParseError(bad_number);
  CHECK(message.find("test.log:1: FLASER range 1: not a number: '2.x'") == 0);

  std::string bad_stamp = Flaser(Ranges(180, 2.0), Rigid2(), 1.5);
  bad_stamp.replace(bad_stamp.find(" 1.5 "), 5, " 1.5s ");
  CHECK(ParseError(bad_stamp).find("test.log:1: FLASER timestamp: not a number") == 0);
}

TEST_CASE("lengths no float can hold are InputErrors naming the field") {
  std::string message = ParseError("PARAM robot_front_laser_max 2.6e66 1.0 b21 1.0\n" +
                                   Flaser(Ranges(180, 2.0), Rigid2(), 1.0));
  CHECK(message.find("test.log:1: PARAM robot_front_laser_max: beyond +-100000") == 0);

  std::string huge_range = Flaser(Ranges(180, 2.0), Rigid2(), 1.0);
  huge_range.replace(huge_range.find(" 2 "), 3, " 1e40 ");
  message = ParseError(huge_range);
  CHECK(message.find("test.log:1: FLASER range 1: beyond +-100000: '1e40'") == 0);
}

}  // namespace
}  // namespace datasets
}  // namespace mrslam
