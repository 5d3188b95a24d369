#include "slam/slam_checkpoint.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "common/checkpoint_file.h"
#include "common/errors.h"
#include "slam/slam_processor.h"
#include "tests/slam/synthetic_world.h"

namespace mrslam {
namespace slam {
namespace {

namespace fs = std::filesystem;
using Input = std::variant<OdometryReading, LaserScan>;

// Two laps of the two rooms at 50 Hz odometry (drifting) and 10 Hz noisy scans, made once so
// that every processor sees exactly the same readings.
std::vector<Input> TwoLapInputs(uint64_t seed) {
  const testing::SegmentWorld world = testing::MakeTwoRooms();
  const std::vector<Eigen::Vector2d> lap = {{5.0, 0.8}, {5.0, 2.5}, {8.5, 2.5}, {8.5, 4.2},
                                            {3.0, 4.2}, {1.0, 3.0}, {1.0, 0.8}};
  std::vector<Eigen::Vector2d> waypoints = lap;
  waypoints.insert(waypoints.end(), lap.begin(), lap.end());
  const std::vector<Rigid2> truth = testing::PlanMotion(Rigid2(1.0, 0.8, 0.0), waypoints, 0.5, 1.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<Input> inputs;
  Rigid2 odometry = truth.front();
  for (size_t i = 0; i < truth.size(); ++i) {
    const double time = 0.02 * static_cast<double>(i);
    if (i > 0) {
      const Rigid2 delta = truth[i - 1].inverse() * truth[i];
      const double slip = 0.05 * delta.translation().norm();
      const double x_noise = unit(rng);
      const double angle_noise = unit(rng);
      odometry =
          odometry * Rigid2(delta.x() * 1.015 + slip * x_noise, delta.y(),
                            delta.angle() * 1.05 + 0.05 * std::abs(delta.angle()) * angle_noise);
    }
    inputs.push_back(OdometryReading{time, odometry});
    if (i % 5 == 0) inputs.push_back(world.Scan(truth[i], time, 0.01, &rng));
  }
  return inputs;
}

SlamOptions ClosingOptions() {
  SlamOptions options;
  options.loop_closure.min_node_gap = 40;
  return options;
}

// Feeds inputs [begin, end); with skip_scans, scans are dropped (a process that was down).
void Feed(const std::vector<Input>& inputs, size_t begin, size_t end, SlamProcessor* slam,
          bool skip_scans = false) {
  for (size_t i = begin; i < end; ++i) {
    if (const auto* odometry = std::get_if<OdometryReading>(&inputs[i])) {
      slam->AddOdometry(*odometry);
    } else if (!skip_scans) {
      slam->AddScan(std::get<LaserScan>(inputs[i]));
    }
  }
}

void CheckSameProcessor(const SlamProcessor& a, const SlamProcessor& b) {
  CHECK(a.counters().scans == b.counters().scans);
  CHECK(a.counters().nodes == b.counters().nodes);
  CHECK(a.counters().loop_closures == b.counters().loop_closures);
  CHECK(a.counters().map_rebuilds == b.counters().map_rebuilds);
  CHECK(a.pose().pose.translation() == b.pose().pose.translation());
  CHECK(a.pose().pose.angle() == b.pose().pose.angle());
  CHECK(a.pose().covariance == b.pose().covariance);
  REQUIRE(a.pose_graph().num_nodes() == b.pose_graph().num_nodes());
  for (int i = 0; i < a.pose_graph().num_nodes(); ++i) {
    CHECK(a.pose_graph().pose(i).translation() == b.pose_graph().pose(i).translation());
  }
  CHECK(a.pose_graph().num_lines() == b.pose_graph().num_lines());
  CHECK(a.odometry_scale() == b.odometry_scale());
  CHECK(a.State().scan_steps == b.State().scan_steps);
  CHECK(a.Map().geometry.origin == b.Map().geometry.origin);
  CHECK(a.Map().cells == b.Map().cells);
}

TEST_CASE("a restored SLAM continues exactly as one that never stopped", "[slam][checkpoint]") {
  const std::vector<Input> inputs = TwoLapInputs(3);
  SlamProcessor whole(ClosingOptions());
  Feed(inputs, 0, inputs.size(), &whole);
  REQUIRE(whole.counters().loop_closures > 0);
  // Stop in the second lap, after closures have moved nodes and the map was rebuilt.
  for (const double fraction : {0.7}) {
    const size_t stop = static_cast<size_t>(fraction * static_cast<double>(inputs.size()));
    SlamProcessor before(ClosingOptions());
    Feed(inputs, 0, stop, &before);
    REQUIRE(before.counters().map_rebuilds > 0);
    SlamProcessor after(ClosingOptions());
    after.Restore(before.State());
    CheckSameProcessor(before, after);
    Feed(inputs, stop, inputs.size(), &after);
    CheckSameProcessor(whole, after);
  }
}

TEST_CASE("a SLAM restored after a gap follows the odometry since, in the same frame",
          "[slam][checkpoint]") {
  const std::vector<Input> inputs = TwoLapInputs(5);
  SlamProcessor whole(ClosingOptions());
  Feed(inputs, 0, inputs.size(), &whole);
  const size_t stop = inputs.size() / 2;
  const size_t back = stop + inputs.size() / 20;  // about 5 s without scans
  SlamProcessor before(ClosingOptions());
  Feed(inputs, 0, stop, &before);
  SlamProcessor after(ClosingOptions());
  after.Restore(before.State());
  Feed(inputs, stop, back, &after, /*skip_scans=*/true);
  Feed(inputs, back, inputs.size(), &after);
  CHECK(after.pose_graph().pose(0).translation() == Eigen::Vector2d::Zero());
  const double distance =
      (after.pose().pose.translation() - whole.pose().pose.translation()).norm();
  INFO("end pose " << distance << " m from the uninterrupted run's");
  CHECK(distance < 0.05);
  CHECK(after.counters().rejected_matches == whole.counters().rejected_matches);
}

TEST_CASE("a SLAM state that does not fit is refused and leaves the processor unchanged",
          "[slam][checkpoint]") {
  const std::vector<Input> inputs = TwoLapInputs(3);
  SlamProcessor source(ClosingOptions());
  Feed(inputs, 0, inputs.size() / 3, &source);
  SlamState state = source.State();
  SlamOptions without_graph = ClosingOptions();
  without_graph.loop_closure.enabled = false;
  SlamProcessor off(without_graph);
  CHECK_THROWS_WITH(off.Restore(state), Catch::Contains("loop_closure is off"));
  SlamState short_of_scans = state;
  short_of_scans.node_scans.pop_back();
  SlamProcessor target(ClosingOptions());
  CHECK_THROWS_AS(target.Restore(short_of_scans), std::invalid_argument);
  SlamState bad_constraint = state;
  bad_constraint.constraints.back().to = 100000;
  CHECK_THROWS_AS(target.Restore(bad_constraint), std::invalid_argument);
  CHECK(target.counters().scans == 0);
  CHECK(target.pose_graph().num_nodes() == 0);
  CHECK(target.map().empty());
  target.Restore(state);
  CHECK_THROWS_WITH(target.Restore(state), Catch::Contains("has seen scans"));
}

struct StateDir {
  StateDir() : path(fs::temp_directory_path() / ("mrslam_slam_ckpt_" + std::to_string(getpid()))) {
    fs::remove_all(path);
  }
  ~StateDir() { fs::remove_all(path); }
  fs::path path;
};

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST_CASE("the SLAM's state files restore the processor, and a cut log tail is ignored",
          "[slam][checkpoint]") {
  const std::vector<Input> inputs = TwoLapInputs(3);
  StateDir dir;
  SlamStateFile file(dir.path.string(), "Mars", 1000000);
  SlamProcessor slam(ClosingOptions());
  const size_t stop = inputs.size() / 2;
  // Written at most once per simulated second, and only after new scans.
  int writes = 0;
  for (size_t i = 0; i < stop; i += 50) {
    Feed(inputs, i, std::min(stop, i + 50), &slam);
    writes += file.MaybeWrite(slam, static_cast<int64_t>(i) * 20000) ? 1 : 0;
  }
  CHECK(writes > 10);
  CHECK_FALSE(file.MaybeWrite(slam, static_cast<int64_t>(stop) * 20000 + 5000000));
  CHECK(file.header_path() == (dir.path / "slam_Mars.ckpt").string());
  // A kill in the middle of appending leaves bytes past what the header covers.
  std::ofstream(file.log_path(), std::ios::binary | std::ios::app) << "half a node";

  SlamStateFile reopened(dir.path.string(), "Mars", 1000000);
  SlamProcessor restored(ClosingOptions());
  std::ostringstream log;
  REQUIRE(reopened.RestoreInto(&restored, log));
  CHECK(log.str().find("restored ") == 0);
  CheckSameProcessor(slam, restored);
  // The next write drops the cut tail before it appends.
  Feed(inputs, stop, stop + 500, &restored);
  REQUIRE(reopened.MaybeWrite(restored, static_cast<int64_t>(stop + 500) * 20000));
  SlamProcessor again(ClosingOptions());
  REQUIRE(SlamStateFile(dir.path.string(), "Mars").RestoreInto(&again, log));
  CheckSameProcessor(restored, again);
}

TEST_CASE("a SLAM checkpoint that cannot be written names the file, and is retried later",
          "[slam][checkpoint]") {
  const std::vector<Input> inputs = TwoLapInputs(3);
  SlamProcessor slam(ClosingOptions());
  Feed(inputs, 0, inputs.size() / 10, &slam);
  StateDir dir;
  SlamStateFile file(dir.path.string(), "Mars", 1000000);
  // A directory where the node log should be: even root cannot open it for writing.
  fs::create_directories(file.log_path());
  CHECK_THROWS_WITH(file.MaybeWrite(slam, 0), Catch::Contains(file.log_path()));
  CHECK_FALSE(file.MaybeWrite(slam, 500000));  // not on every tick
  fs::remove(file.log_path());
  CHECK(file.MaybeWrite(slam, 1000000));
  SlamProcessor restored(ClosingOptions());
  std::ostringstream log;
  CHECK(SlamStateFile(dir.path.string(), "Mars").RestoreInto(&restored, log));
  CheckSameProcessor(slam, restored);
}

TEST_CASE("a damaged SLAM checkpoint is refused naming the file, and the SLAM starts empty",
          "[slam][checkpoint]") {
  const std::vector<Input> inputs = TwoLapInputs(3);
  SlamProcessor slam(ClosingOptions());
  Feed(inputs, 0, inputs.size() / 4, &slam);
  const auto check_refused = [](const fs::path& dir, const std::string& reason) {
    SlamProcessor fresh(ClosingOptions());
    std::ostringstream log;
    CHECK_FALSE(SlamStateFile(dir.string(), "Mars").RestoreInto(&fresh, log));
    INFO(log.str());
    CHECK(log.str().find(reason) != std::string::npos);
    CHECK(log.str().find("starting a new map") != std::string::npos);
    CHECK(fresh.map().empty());
  };
  SECTION("a flipped byte in the node log") {
    StateDir dir;
    SlamStateFile file(dir.path.string(), "Mars");
    REQUIRE(file.MaybeWrite(slam, 1));
    std::string log = ReadBytes(file.log_path());
    log[log.size() / 2] = static_cast<char>(log[log.size() / 2] ^ 1);
    std::ofstream(file.log_path(), std::ios::binary | std::ios::trunc) << log;
    check_refused(dir.path, "slam_Mars.nodes: node log is corrupt");
  }
  SECTION("a node log shorter than its header says") {
    StateDir dir;
    SlamStateFile file(dir.path.string(), "Mars");
    REQUIRE(file.MaybeWrite(slam, 1));
    fs::resize_file(file.log_path(), fs::file_size(file.log_path()) - 1);
    check_refused(dir.path, "slam_Mars.nodes: holds");
  }
  SECTION("a truncated header") {
    StateDir dir;
    SlamStateFile file(dir.path.string(), "Mars");
    REQUIRE(file.MaybeWrite(slam, 1));
    fs::resize_file(file.header_path(), fs::file_size(file.header_path()) / 2);
    check_refused(dir.path, "slam_Mars.ckpt: SLAM checkpoint is corrupt");
  }
  SECTION("a bad header field, or nodes the log does not hold, are named") {
    const std::string bytes = EncodeSlamHeader(slam.State(), 1, 3, 0, 0);
    SlamHeader header = DecodeSlamHeader(bytes, "h.ckpt");
    CHECK(header.state.graph_poses.size() == slam.State().graph_poses.size());
    CHECK_THROWS_WITH(DecodeNodeLog("", header, "n.nodes", &header.state),
                      Catch::Contains("n.nodes: node 0 is cut short"));
    nlohmann::json doc = DecodeCheckpoint(bytes, "MRSLAMSC", "SLAM checkpoint", "h.ckpt");
    doc["graph"]["constraints"][0]["from"] = "first";
    CHECK_THROWS_WITH(DecodeSlamHeader(EncodeCheckpoint("MRSLAMSC", doc), "h.ckpt"),
                      "h.ckpt: checkpoint field 'graph.constraints[0].from': expected an integer");
    doc["version"] = 3;
    CHECK_THROWS_WITH(DecodeSlamHeader(EncodeCheckpoint("MRSLAMSC", doc), "h.ckpt"),
                      Catch::Contains("'version': version 3, this build reads version 2"));
  }
}

}  // namespace
}  // namespace slam
}  // namespace mrslam
