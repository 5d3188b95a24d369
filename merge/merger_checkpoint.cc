#include "merge/merger_checkpoint.h"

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
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/errors.h"
#include "common/grid_codec.h"

namespace mrslam {
namespace merge {
namespace {

using nlohmann::json;

constexpr char kMagic[] = "MRSLAMMC";  // 8 bytes, no terminator written
constexpr size_t kMagicSize = 8;
constexpr size_t kCrcSize = 4;
// A map larger than this many cells is not a robot's map but a corrupt size.
constexpr int64_t kMaxCells = int64_t{1} << 28;

uint32_t Crc32(const std::string& bytes, size_t size) {
  return static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(size)));
}

json PoseJson(const Rigid2& pose) { return {pose.x(), pose.y(), pose.angle()}; }

json HysteresisJson(const HysteresisState& h) {
  return {{"has_transform", h.has_transform},
          {"held", PoseJson(h.held)},
          {"held_score", h.held_score},
          {"changes", h.changes},
          {"revocations", h.revocations},
          {"challenger", PoseJson(h.challenger)},
          {"challenger_score", h.challenger_score},
          {"challenger_count", h.challenger_count}};
}

json MapJson(const RobotMapCheckpoint& map) {
  const GridGeometry& g = map.grid.geometry;
  return {{"robot", map.robot},
          {"changed", map.changed},
          {"width", g.width},
          {"height", g.height},
          {"resolution", g.resolution},
          {"origin", {g.origin.x(), g.origin.y()}},
          {"cells", json::binary(EncodeCells(map.grid.cells, GridEncoding::kZstd))}};
}

// Reads one JSON value of a checkpoint, naming the field in every error.
class Field {
 public:
  Field(const json& value, std::string path, const std::string& source)
      : value_(value), path_(std::move(path)), source_(source) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(source_ + ": checkpoint field '" + path_ + "': " + what);
  }
  Field operator[](const std::string& key) const {
    if (!value_.is_object()) Fail("expected an object");
    const auto it = value_.find(key);
    const std::string path = path_.empty() ? key : path_ + "." + key;
    if (it == value_.end()) Field(value_, path, source_).Fail("missing");
    return Field(*it, path, source_);
  }
  Field operator[](size_t index) const {
    return Field(value_.at(index), path_ + "[" + std::to_string(index) + "]", source_);
  }
  size_t ArraySize() const {
    if (!value_.is_array()) Fail("expected an array");
    return value_.size();
  }
  int64_t Integer() const {
    if (!value_.is_number_integer()) Fail("expected an integer");
    return value_.get<int64_t>();
  }
  double Number() const {
    if (!value_.is_number() || !std::isfinite(value_.get<double>())) Fail("expected a number");
    return value_.get<double>();
  }
  bool Boolean() const {
    if (!value_.is_boolean()) Fail("expected true or false");
    return value_.get<bool>();
  }
  std::string String() const {
    if (!value_.is_string()) Fail("expected a string");
    return value_.get<std::string>();
  }
  const std::vector<uint8_t>& Binary() const {
    if (!value_.is_binary()) Fail("expected binary data");
    return value_.get_binary();
  }
  Rigid2 Pose() const {
    if (ArraySize() != 3) Fail("expected [x, y, theta]");
    return Rigid2((*this)[0].Number(), (*this)[1].Number(), (*this)[2].Number());
  }
  const json& value() const { return value_; }
  const std::string& path() const { return path_; }

 private:
  const json& value_;
  std::string path_;
  const std::string& source_;
};

HysteresisState ReadHysteresis(const Field& f) {
  HysteresisState h;
  h.has_transform = f["has_transform"].Boolean();
  h.held = f["held"].Pose();
  h.held_score = f["held_score"].Number();
  h.changes = static_cast<int>(f["changes"].Integer());
  h.revocations = static_cast<int>(f["revocations"].Integer());
  h.challenger = f["challenger"].Pose();
  h.challenger_score = f["challenger_score"].Number();
  h.challenger_count = static_cast<int>(f["challenger_count"].Integer());
  return h;
}

RobotMapCheckpoint ReadMap(const Field& f, const std::string& source) {
  RobotMapCheckpoint map;
  map.robot = f["robot"].String();
  map.changed = f["changed"].Boolean();
  GridGeometry& g = map.grid.geometry;
  const int64_t width = f["width"].Integer();
  const int64_t height = f["height"].Integer();
  if (width < 0 || height < 0 || width * height > kMaxCells) f["width"].Fail("not a map size");
  g.width = static_cast<int>(width);
  g.height = static_cast<int>(height);
  g.resolution = f["resolution"].Number();
  if (!(g.resolution > 0.0)) f["resolution"].Fail("must be > 0");
  const Field origin = f["origin"];
  if (origin.ArraySize() != 2) origin.Fail("expected [x, y]");
  g.origin = Eigen::Vector2d(origin[0].Number(), origin[1].Number());
  map.grid.cells = DecodeCells(f["cells"].Binary(), GridEncoding::kZstd, g.NumCells(),
                               source + ": checkpoint field '" + f.path() + ".cells'");
  return map;
}

PairCheckpoint ReadPair(const Field& f) {
  PairCheckpoint pair;
  pair.first = f["first"].String();
  pair.second = f["second"].String();
  pair.hysteresis = ReadHysteresis(f["hysteresis"]);
  pair.failed_checks = static_cast<int>(f["failed_checks"].Integer());
  pair.accepted_utime = f["accepted_utime"].Integer();
  return pair;
}

MergerCheckpoint ReadDocument(const Field& doc, const std::string& source) {
  if (doc["version"].Integer() != MergerCheckpoint::kVersion) {
    doc["version"].Fail("version " + std::to_string(doc["version"].Integer()) +
                        ", this build reads version " + std::to_string(MergerCheckpoint::kVersion));
  }
  MergerCheckpoint c;
  c.utime = doc["utime"].Integer();
  c.last_step_utime = doc["last_step_utime"].Integer();
  const Field robots = doc["robots"];
  for (size_t i = 0; i < robots.ArraySize(); ++i) c.robots.push_back(robots[i].String());
  const Field maps = doc["maps"];
  for (size_t i = 0; i < maps.ArraySize(); ++i) c.maps.push_back(ReadMap(maps[i], source));
  const Field pairs = doc["pairs"];
  for (size_t i = 0; i < pairs.ArraySize(); ++i) c.pairs.push_back(ReadPair(pairs[i]));
  const Field accepted = doc["robot_accepted_utime"];
  if (!accepted.value().is_object()) accepted.Fail("expected an object");
  for (const auto& [robot, value] : accepted.value().items()) {
    c.robot_accepted_utime[robot] = accepted[robot].Integer();
  }
  return c;
}

}  // namespace

std::string EncodeMergerCheckpoint(const MergerCheckpoint& c) {
  json doc = {{"version", MergerCheckpoint::kVersion},
              {"utime", c.utime},
              {"last_step_utime", c.last_step_utime},
              {"robots", c.robots},
              {"maps", json::array()},
              {"pairs", json::array()},
              {"robot_accepted_utime", json::object()}};
  for (const RobotMapCheckpoint& map : c.maps) doc["maps"].push_back(MapJson(map));
  for (const PairCheckpoint& p : c.pairs) {
    doc["pairs"].push_back({{"first", p.first},
                            {"second", p.second},
                            {"hysteresis", HysteresisJson(p.hysteresis)},
                            {"failed_checks", p.failed_checks},
                            {"accepted_utime", p.accepted_utime}});
  }
  for (const auto& [robot, utime] : c.robot_accepted_utime) {
    doc["robot_accepted_utime"][robot] = utime;
  }
  const std::vector<uint8_t> cbor = json::to_cbor(doc);
  std::string bytes(kMagic, kMagicSize);
  bytes.append(cbor.begin(), cbor.end());
  const uint32_t crc = Crc32(bytes, bytes.size());
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((crc >> (8 * i)) & 0xff));
  return bytes;
}

MergerCheckpoint DecodeMergerCheckpoint(const std::string& bytes, const std::string& source) {
  if (bytes.size() < kMagicSize + kCrcSize || bytes.compare(0, kMagicSize, kMagic) != 0) {
    throw InputError(source + ": not a merger checkpoint (no MRSLAMMC header)");
  }
  const size_t body_end = bytes.size() - kCrcSize;
  uint32_t stored = 0;
  for (int i = 0; i < 4; ++i) {
    stored |= static_cast<uint32_t>(static_cast<uint8_t>(bytes[body_end + i])) << (8 * i);
  }
  if (stored != Crc32(bytes, body_end)) {
    throw InputError(source + ": merger checkpoint is corrupt (checksum mismatch)");
  }
  json doc;
  try {
    doc = json::from_cbor(bytes.begin() + kMagicSize, bytes.begin() + body_end);
  } catch (const json::exception& e) {
    throw InputError(source + ": merger checkpoint is not valid CBOR: " + e.what());
  }
  return ReadDocument(Field(doc, "", source), source);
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

std::optional<MergerCheckpoint> ReadMergerCheckpoint(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the merger checkpoint");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return DecodeMergerCheckpoint(bytes, path);
}

}  // namespace merge
}  // namespace mrslam
