#ifndef MRSLAM_MERGE_MERGER_CHECKPOINT_H_
#define MRSLAM_MERGE_MERGER_CHECKPOINT_H_

// What the online merger needs to continue after a restart: every robot's latest map (dead
// robots' too, which will never be sent again), each pair's held transform and hysteresis,
// and the schedule. Versioned and checksummed, written atomically (merge/README.md,
// "Checkpoint").
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/checkpoint_file.h"
#include "common/occupancy_grid.h"
#include "common/rigid2.h"
#include "merge/transform_hysteresis.h"

namespace mrslam {
namespace merge {

struct PairCheckpoint {
  std::string first;  // the pair's (virtual) robots, in the merger's order
  std::string second;
  HysteresisState hysteresis;
  int failed_checks = 0;
  int64_t accepted_utime = -1;
};

struct RobotMapCheckpoint {
  std::string robot;
  OccupancyGrid grid;
  bool changed = false;  // not yet seen by a merge step
};

struct MergerCheckpoint {
  static constexpr int kVersion = 1;
  int64_t utime = 0;  // the simulation time it was taken at
  int64_t last_step_utime = -1;
  std::vector<std::string> robots;
  std::vector<RobotMapCheckpoint> maps;
  std::vector<PairCheckpoint> pairs;
  std::map<std::string, int64_t> robot_accepted_utime;
};

// The file's bytes: a magic, CBOR with zstd-compressed cells, and a CRC-32 of both.
std::string EncodeMergerCheckpoint(const MergerCheckpoint& checkpoint);

// Throws InputError naming `source` and the field when the bytes are not a checkpoint of
// this version: wrong magic or checksum, truncated, a missing or ill-typed field.
MergerCheckpoint DecodeMergerCheckpoint(const std::string& bytes, const std::string& source);

// Write-then-rename (common/checkpoint_file.h), as the merger's state file writes it.
using ::mrslam::WriteFileAtomically;

// The checkpoint at `path`; nullopt when there is none. Throws InputError for a corrupt one.
std::optional<MergerCheckpoint> ReadMergerCheckpoint(const std::string& path);

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_MERGER_CHECKPOINT_H_
