#ifndef MRSLAM_MERGE_MERGER_STATE_FILE_H_
#define MRSLAM_MERGE_MERGER_STATE_FILE_H_

#include <cstdint>
#include <iosfwd>
#include <string>

#include "merge/online_merger.h"

namespace mrslam {
namespace merge {

// The online merger's checkpoint file in a state folder (DIR/merge.ckpt): restored on start,
// rewritten after a merge step changed something, at most once per simulated second.
class MergerStateFile {
 public:
  // An empty directory turns checkpoints off. The folder is created when missing.
  explicit MergerStateFile(const std::string& directory, int64_t min_interval_us = 1000000);

  // Restores the merger from the file, when there is one, and says so on `log`. A corrupt or
  // unreadable file is refused with its reason on `log`, and the merger starts empty. Returns
  // the number of maps restored.
  int RestoreInto(OnlineMerger* merger, std::ostream& log) const;

  // Something a checkpoint holds has changed (a merge step ran).
  void MarkChanged() { pending_ = true; }
  // Writes the checkpoint when something changed and the interval has passed; throws
  // std::runtime_error naming the file when it cannot be written. True when it wrote.
  bool MaybeWrite(const OnlineMerger& merger, int64_t utime);

  bool enabled() const { return !path_.empty(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int64_t min_interval_us_;
  bool pending_ = false;
  int64_t last_write_utime_ = -1;
};

}  // namespace merge
}  // namespace mrslam

#endif  // MRSLAM_MERGE_MERGER_STATE_FILE_H_
