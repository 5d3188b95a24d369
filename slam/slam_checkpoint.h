#ifndef MRSLAM_SLAM_SLAM_CHECKPOINT_H_
#define MRSLAM_SLAM_SLAM_CHECKPOINT_H_

// A SLAM process's checkpoint in a state folder (slam/README.md, "Checkpoint"): a small
// header, rewritten whole and atomically, and an append-only log of the nodes' scans, which
// never change once taken. The header says how many bytes of the log it covers, with their
// CRC, so a log that a kill cut short, or that grew past the header, still restores.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "slam/slam_processor.h"
#include "slam/slam_state.h"

namespace mrslam {
namespace slam {

// The header's document and the log's records, apart from the files (for tests and tools).
std::string EncodeSlamHeader(const SlamState& state, int64_t utime, int64_t log_nodes,
                             int64_t log_bytes, uint32_t log_crc);
std::string EncodeNodeRecord(const NodeScan& scan);

struct SlamHeader {
  int64_t utime = 0;
  int64_t log_nodes = 0;
  int64_t log_bytes = 0;
  uint32_t log_crc = 0;
  SlamState state;  // without node_scans
};
// Throws InputError naming `source` and the field.
SlamHeader DecodeSlamHeader(const std::string& bytes, const std::string& source);
// Reads `header.log_nodes` records from the first `header.log_bytes` of `log` into
// `state->node_scans`; throws InputError naming `source` when they are not there whole.
void DecodeNodeLog(const std::string& log, const SlamHeader& header, const std::string& source,
                   SlamState* state);

class SlamStateFile {
 public:
  // An empty directory turns checkpoints off. The folder is created when missing; the files
  // are DIR/slam_<robot>.ckpt and DIR/slam_<robot>.nodes.
  SlamStateFile(const std::string& directory, const std::string& robot,
                int64_t min_interval_us = 1000000);

  // Restores `slam` (which has seen no scan) from the files, when there are any, and says so
  // on `log`. A corrupt checkpoint, or one that does not fit the options, is refused with its
  // reason on `log`, and the processor starts empty. Returns true when it restored.
  bool RestoreInto(SlamProcessor* slam, std::ostream& log);

  // Writes when the processor took scans since the last write and the interval has passed;
  // throws std::runtime_error naming the file when it cannot. True when it wrote.
  bool MaybeWrite(const SlamProcessor& slam, int64_t utime);

  bool enabled() const { return !header_path_.empty(); }
  const std::string& header_path() const { return header_path_; }
  const std::string& log_path() const { return log_path_; }

 private:
  void AppendNodes(const SlamState& state);

  std::string header_path_, log_path_;
  int64_t min_interval_us_;
  int64_t last_write_utime_ = -1;
  int64_t written_scans_ = 0;  // the processor's scan count at the last write
  // How much of the node log the last header covers.
  int64_t log_nodes_ = 0;
  int64_t log_bytes_ = 0;
  uint32_t log_crc_ = 0;
};

}  // namespace slam
}  // namespace mrslam

#endif  // MRSLAM_SLAM_SLAM_CHECKPOINT_H_
