#include "merge/merger_state_file.h"

#include <ostream>
#include <stdexcept>

#include "common/checkpoint_file.h"
#include "common/errors.h"

namespace mrslam {
namespace merge {

MergerStateFile::MergerStateFile(const std::string& directory, int64_t min_interval_us)
    : min_interval_us_(min_interval_us) {
  if (directory.empty()) return;
  path_ = PathInStateFolder(directory, "merge.ckpt");
}

int MergerStateFile::RestoreInto(OnlineMerger* merger, std::ostream& log) const {
  if (!enabled()) return 0;
  try {
    const std::optional<MergerCheckpoint> checkpoint = ReadMergerCheckpoint(path_);
    if (!checkpoint) return 0;
    const int maps = merger->Restore(*checkpoint);
    log << "merge: restored " << maps << " maps and " << checkpoint->pairs.size() << " pairs from "
        << path_ << " (taken at t=" << checkpoint->utime * 1e-6 << " s)\n";
    return maps;
  } catch (const InputError& e) {
    log << "merge: " << e.what() << "; starting empty\n";
    return 0;
  }
}

bool MergerStateFile::MaybeWrite(const OnlineMerger& merger, int64_t utime) {
  if (!enabled() || !pending_) return false;
  if (last_write_utime_ >= 0 && utime - last_write_utime_ < min_interval_us_) return false;
  // A failed write is tried again after the interval, not on every tick.
  last_write_utime_ = utime;
  WriteFileAtomically(path_, EncodeMergerCheckpoint(merger.Checkpoint(utime)));
  pending_ = false;
  return true;
}

}  // namespace merge
}  // namespace mrslam
