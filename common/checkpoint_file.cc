#include "common/checkpoint_file.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <stdexcept>
#include <system_error>

#include "common/errors.h"

namespace mrslam {
namespace {

using nlohmann::json;

constexpr size_t kMagicSize = 8;
constexpr size_t kCrcSize = 4;

}  // namespace

uint32_t Crc32(const void* data, size_t size, uint32_t previous) {
  return static_cast<uint32_t>(
      crc32_z(previous, reinterpret_cast<const Bytef*>(data), static_cast<z_size_t>(size)));
}

std::string EncodeCheckpoint(const std::string& magic, const json& document) {
  if (magic.size() != kMagicSize) throw std::invalid_argument("checkpoint magic: 8 characters");
  const std::vector<uint8_t> cbor = json::to_cbor(document);
  std::string bytes = magic;
  bytes.append(cbor.begin(), cbor.end());
  const uint32_t crc = Crc32(bytes.data(), bytes.size());
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((crc >> (8 * i)) & 0xff));
  return bytes;
}

json DecodeCheckpoint(const std::string& bytes, const std::string& magic, const std::string& what,
                      const std::string& source) {
  if (bytes.size() < kMagicSize + kCrcSize || bytes.compare(0, kMagicSize, magic) != 0) {
    throw InputError(source + ": not a " + what + " (no " + magic + " header)");
  }
  const size_t body_end = bytes.size() - kCrcSize;
  uint32_t stored = 0;
  for (int i = 0; i < 4; ++i) {
    stored |= static_cast<uint32_t>(static_cast<uint8_t>(bytes[body_end + i])) << (8 * i);
  }
  if (stored != Crc32(bytes.data(), body_end)) {
    throw InputError(source + ": " + what + " is corrupt (checksum mismatch)");
  }
  try {
    return json::from_cbor(bytes.begin() + kMagicSize, bytes.begin() + body_end);
  } catch (const json::exception& e) {
    throw InputError(source + ": " + what + " is not valid CBOR: " + e.what());
  }
}

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + temporary + ": " + std::strerror(errno));
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      ::close(fd);
      throw std::runtime_error("cannot write " + temporary + ": " + std::strerror(error));
    }
    written += static_cast<size_t>(n);
  }
  // Without the flush, a crash after the rename could leave an empty file under the new name.
  const bool synced = ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (!synced || !closed || std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  }
}

std::string PathInStateFolder(const std::string& directory, const std::string& name) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw std::runtime_error("cannot create the state folder " + directory + ": " +
                             error.message());
  }
  return (std::filesystem::path(directory) / name).string();
}

std::optional<std::string> ReadFileIfExists(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void CheckpointWriteFailures::Note(const std::string& what, std::ostream& log) {
  ++count_;
  if (count_ > 3 && count_ % 100 != 0) return;
  log << process_ << ": checkpoint not written (" << count_
      << (count_ == 1 ? " failure" : " failures")
      << " so far; a restart would start from the last one written): " << what << "\n";
}

void CheckpointField::Fail(const std::string& what) const {
  throw InputError(source_ + ": checkpoint field '" + path_ + "': " + what);
}

CheckpointField CheckpointField::operator[](const std::string& key) const {
  if (!value_.is_object()) Fail("expected an object");
  const auto it = value_.find(key);
  const std::string path = path_.empty() ? key : path_ + "." + key;
  if (it == value_.end()) CheckpointField(value_, path, source_).Fail("missing");
  return CheckpointField(*it, path, source_);
}

CheckpointField CheckpointField::operator[](size_t index) const {
  const std::string path = path_ + "[" + std::to_string(index) + "]";
  if (!value_.is_array() || index >= value_.size()) {
    CheckpointField(value_, path, source_).Fail("missing");
  }
  return CheckpointField(value_[index], path, source_);
}

size_t CheckpointField::ArraySize() const {
  if (!value_.is_array()) Fail("expected an array");
  return value_.size();
}

int64_t CheckpointField::Integer() const {
  if (!value_.is_number_integer()) Fail("expected an integer");
  return value_.get<int64_t>();
}

double CheckpointField::Number() const {
  if (!value_.is_number() || !std::isfinite(value_.get<double>())) Fail("expected a number");
  return value_.get<double>();
}

bool CheckpointField::Boolean() const {
  if (!value_.is_boolean()) Fail("expected true or false");
  return value_.get<bool>();
}

std::string CheckpointField::String() const {
  if (!value_.is_string()) Fail("expected a string");
  return value_.get<std::string>();
}

const std::vector<uint8_t>& CheckpointField::Binary() const {
  if (!value_.is_binary()) Fail("expected binary data");
  return value_.get_binary();
}

Rigid2 CheckpointField::Pose() const {
  if (ArraySize() != 3) Fail("expected [x, y, theta]");
  return Rigid2((*this)[0].Number(), (*this)[1].Number(), (*this)[2].Number());
}

void CheckpointField::CheckVersion(int expected) const {
  const int64_t version = (*this)["version"].Integer();
  if (version != expected) {
    (*this)["version"].Fail("version " + std::to_string(version) + ", this build reads version " +
                            std::to_string(expected));
  }
}

}  // namespace mrslam
