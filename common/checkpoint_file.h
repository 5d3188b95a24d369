#ifndef MRSLAM_COMMON_CHECKPOINT_FILE_H_
#define MRSLAM_COMMON_CHECKPOINT_FILE_H_

// The container of every process checkpoint (the merger's, each SLAM's): an 8-byte magic that
// says what it holds, a CBOR document with a "version" field, and a CRC-32 of both, written
// atomically. The readers of each document name the field in every error.
#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/rigid2.h"

namespace mrslam {

// The CRC-32 (zlib's) of `size` bytes, continuing `previous` (0 to start).
uint32_t Crc32(const void* data, size_t size, uint32_t previous = 0);

// The file's bytes: `magic` (exactly 8 characters), the document as CBOR, its CRC-32.
std::string EncodeCheckpoint(const std::string& magic, const nlohmann::json& document);

// The document; throws InputError naming `source` when the magic, checksum or CBOR is wrong.
// `what` names the kind of checkpoint in those errors ("merger checkpoint").
nlohmann::json DecodeCheckpoint(const std::string& bytes, const std::string& magic,
                                const std::string& what, const std::string& source);

// Writes to `path`.tmp, flushes it to disk, then renames it over `path`, so that a reader
// finds the old checkpoint or the new one, never half of one. Throws std::runtime_error
// naming the path when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

// DIR/name, after creating DIR when it is missing; throws std::runtime_error naming DIR when
// it cannot be created.
std::string PathInStateFolder(const std::string& directory, const std::string& name);

// The bytes of the file at `path`; nullopt when there is none. Throws InputError when it
// exists but cannot be read.
std::optional<std::string> ReadFileIfExists(const std::string& path);

// A process's checkpoint writes that failed. The process keeps running, since a checkpoint
// matters only to a restart; it says so the first times and every 100th, with the count.
class CheckpointWriteFailures {
 public:
  explicit CheckpointWriteFailures(std::string process) : process_(std::move(process)) {}
  void Note(const std::string& what, std::ostream& log);
  int64_t count() const { return count_; }

 private:
  std::string process_;
  int64_t count_ = 0;
};

// One value of a decoded checkpoint, naming its field in every error (InputError).
class CheckpointField {
 public:
  CheckpointField(const nlohmann::json& value, std::string path, const std::string& source)
      : value_(value), path_(std::move(path)), source_(source) {}

  [[noreturn]] void Fail(const std::string& what) const;
  CheckpointField operator[](const std::string& key) const;
  CheckpointField operator[](size_t index) const;
  size_t ArraySize() const;
  int64_t Integer() const;
  double Number() const;  // finite
  bool Boolean() const;
  std::string String() const;
  const std::vector<uint8_t>& Binary() const;
  Rigid2 Pose() const;  // [x, y, theta]
  // The document's "version", refused unless it is `expected`.
  void CheckVersion(int expected) const;

  const nlohmann::json& value() const { return value_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }

 private:
  const nlohmann::json& value_;
  std::string path_;
  const std::string& source_;
};

inline nlohmann::json PoseJson(const Rigid2& pose) { return {pose.x(), pose.y(), pose.angle()}; }

}  // namespace mrslam

#endif  // MRSLAM_COMMON_CHECKPOINT_FILE_H_
