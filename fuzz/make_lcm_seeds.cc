// Writes the seed corpus of fuzz_lcm_decode: one file per LCM type with a default message,
// plus filled-in messages for the types whose fields steer decoding (strings, arrays, nested
// types, grid payloads) and a status with an outcome. Each file is the type index byte
// followed by the LCM encoding.
//   make_lcm_seeds OUTPUT_DIR
#include <cstdio>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "common/occupancy_grid.h"
#include "fuzz_lcm_types.h"
#include "lcmio/grid_message.h"

namespace {

constexpr const char* kTypeNames[] = {
#define MRSLAM_FUZZ_NAME(type) #type,
    MRSLAM_FOR_EACH_LCM_TYPE(MRSLAM_FUZZ_NAME)
#undef MRSLAM_FUZZ_NAME
};

template <typename Msg>
int IndexOf() {
  int index = 0;
#define MRSLAM_FUZZ_INDEX(type)                        \
  if (std::is_same_v<Msg, mrslam::type>) return index; \
  ++index;
  MRSLAM_FOR_EACH_LCM_TYPE(MRSLAM_FUZZ_INDEX)
#undef MRSLAM_FUZZ_INDEX
  return -1;
}

template <typename Msg>
bool Write(const std::string& dir, const std::string& name, const Msg& message) {
  std::vector<char> bytes(static_cast<size_t>(message.getEncodedSize()) + 1);
  bytes[0] = static_cast<char>(IndexOf<Msg>());
  if (message.encode(bytes.data() + 1, 0, message.getEncodedSize()) < 0) return false;
  std::ofstream out(dir + "/" + name, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

mrslam::OccupancyGrid SampleGrid() {
  mrslam::GridGeometry geometry;
  geometry.width = 12;
  geometry.height = 7;
  geometry.resolution = 0.05;
  geometry.origin = Eigen::Vector2d(-0.3, 0.2);
  mrslam::OccupancyGrid grid(geometry);
  for (int cy = 0; cy < geometry.height; ++cy) {
    for (int cx = 0; cx < geometry.width; ++cx) {
      grid.at(cx, cy) = cx < 3 ? mrslam::kCellUnknown
                               : (cy == 0 || cx == 11 ? mrslam::kCellOccupied : mrslam::kCellFree);
    }
  }
  return grid;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  bool ok = true;
#define MRSLAM_FUZZ_DEFAULT(type) ok &= Write(dir, std::string(#type) + "_default", mrslam::type{});
  MRSLAM_FOR_EACH_LCM_TYPE(MRSLAM_FUZZ_DEFAULT)
#undef MRSLAM_FUZZ_DEFAULT

  mrslam::laser_scan_t scan{};
  scan.utime = 1234567;
  scan.run_id = 42;
  scan.robot = "Jade";
  scan.angle_min = -2.094f;
  scan.angle_increment = 0.00614f;
  scan.range_min = 0.02f;
  scan.range_max = 5.6f;
  scan.ranges = {1.0f, 1.5f, 6.6f, 0.3f};
  scan.num_ranges = static_cast<int32_t>(scan.ranges.size());
  ok &= Write(dir, "laser_scan_t_four_beams", scan);

  const mrslam::OccupancyGrid grid = SampleGrid();
  ok &= Write(
      dir, "occupancy_grid_t_zstd",
      mrslam::lcmio::GridToMessage(grid, "Luna", "Luna/map", 5000000, mrslam::GridEncoding::kZstd));
  ok &= Write(
      dir, "occupancy_grid_t_raw",
      mrslam::lcmio::GridToMessage(grid, "Mars", "Mars/map", 6000000, mrslam::GridEncoding::kRaw));

  mrslam::clock_tick_t tick{};
  tick.utime = 100000;
  tick.run_id = 7;
  tick.tick = 1;
  tick.period_us = 100000;
  tick.lockstep = true;
  tick.participants = {"slam_Jade", "merge"};
  tick.num_participants = 2;
  ok &= Write(dir, "clock_tick_t_two", tick);

  mrslam::map_transform_set_t transforms{};
  transforms.global_frame = "global";
  for (const char* robot : {"Jade", "Luna"}) {
    mrslam::map_transform_t t{};
    t.robot = robot;
    t.group = "Jade_Luna";
    t.valid = true;
    t.x = 1.5;
    t.theta = 0.3;
    t.inliers = 40;
    transforms.transforms.push_back(t);
  }
  transforms.num_transforms = 2;
  ok &= Write(dir, "map_transform_set_t_two", transforms);

  mrslam::robot_status_t status{};
  status.utime = 2500000;
  status.run_id = 7;
  status.robot = "Mars";
  status.state = mrslam::robot_status_t::STATE_STOPPED;
  status.target_id = 3;
  status.target_x = 2.3;
  status.detail = "gave_up: no path";
  status.outcome = mrslam::robot_status_t::OUTCOME_GAVE_UP_NO_PATH;
  ok &= Write(dir, "robot_status_t_gave_up", status);

  if (!ok) {
    std::fprintf(stderr, "cannot write the seeds into %s\n", dir.c_str());
    return 1;
  }
  std::printf("wrote seeds for %zu types into %s\n", sizeof(kTypeNames) / sizeof(kTypeNames[0]),
              dir.c_str());
  return 0;
}
