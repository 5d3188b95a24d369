#include "slam/slam_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <utility>

#include "common/checkpoint_file.h"
#include "common/errors.h"

namespace mrslam {
namespace slam {
namespace {

using nlohmann::json;
using Field = CheckpointField;

constexpr char kMagic[] = "MRSLAMSC";
constexpr char kWhat[] = "SLAM checkpoint";
constexpr int kVersion = 2;  // 2: the front end's scan_steps
// A node with more returns than this is not a laser scan but a corrupt count.
constexpr uint32_t kMaxBeamsPerNode = 1 << 16;

const std::pair<const char*, int64_t SlamCounters::*> kCounters[] = {
    {"scans", &SlamCounters::scans},
    {"matched", &SlamCounters::matched},
    {"map_updates", &SlamCounters::map_updates},
    {"degenerate", &SlamCounters::degenerate},
    {"rejected_matches", &SlamCounters::rejected_matches},
    {"without_odometry", &SlamCounters::without_odometry},
    {"foreground_beams", &SlamCounters::foreground_beams},
    {"smoothed_beams", &SlamCounters::smoothed_beams},
    {"nodes", &SlamCounters::nodes},
    {"loop_searches", &SlamCounters::loop_searches},
    {"loop_closures", &SlamCounters::loop_closures},
    {"map_rebuilds", &SlamCounters::map_rebuilds},
    {"local_matches", &SlamCounters::local_matches},
    {"local_constraints", &SlamCounters::local_constraints},
    {"line_observations", &SlamCounters::line_observations},
    {"lines", &SlamCounters::lines},
};

template <typename Matrix>
json MatrixJson(const Matrix& m) {
  json values = json::array();
  for (int i = 0; i < m.size(); ++i) values.push_back(m.data()[i]);
  return values;
}

template <typename Matrix>
Matrix ReadMatrix(const Field& f) {
  Matrix m;
  if (f.ArraySize() != static_cast<size_t>(m.size())) {
    f.Fail("expected " + std::to_string(m.size()) + " numbers");
  }
  for (int i = 0; i < m.size(); ++i) m.data()[i] = f[static_cast<size_t>(i)].Number();
  return m;
}

json PosesJson(const std::vector<Rigid2>& poses) {
  json values = json::array();
  for (const Rigid2& pose : poses) values.push_back(PoseJson(pose));
  return values;
}

std::vector<Rigid2> ReadPoses(const Field& f) {
  std::vector<Rigid2> poses;
  for (size_t i = 0; i < f.ArraySize(); ++i) poses.push_back(f[i].Pose());
  return poses;
}

json EstimateJson(const PoseEstimate& e) {
  return {{"time", e.time}, {"pose", PoseJson(e.pose)}, {"covariance", MatrixJson(e.covariance)}};
}

PoseEstimate ReadEstimate(const Field& f) {
  PoseEstimate e;
  e.time = f["time"].Number();
  e.pose = f["pose"].Pose();
  e.covariance = ReadMatrix<Eigen::Matrix3d>(f["covariance"]);
  return e;
}

json GraphJson(const SlamState& s) {
  json constraints = json::array();
  for (const PoseConstraint& c : s.constraints) {
    constraints.push_back({{"from", c.from},
                           {"to", c.to},
                           {"relative", PoseJson(c.relative)},
                           {"information", MatrixJson(c.information)},
                           {"robust", c.robust}});
  }
  json lines = json::array(), observations = json::array(), extents = json::array();
  for (const GraphLine& line : s.lines) lines.push_back({line.phi, line.c});
  for (const LineObservation& o : s.line_observations) {
    observations.push_back({{"node", o.node},
                            {"line", o.line},
                            {"phi", o.phi},
                            {"c", o.c},
                            {"information", MatrixJson(o.information)}});
  }
  for (const LineExtent& e : s.line_extents) extents.push_back({e.low, e.high});
  return {{"poses", PosesJson(s.graph_poses)},
          {"constraints", constraints},
          {"lines", lines},
          {"line_observations", observations},
          {"line_extents", extents}};
}

void ReadGraph(const Field& f, SlamState* s) {
  s->graph_poses = ReadPoses(f["poses"]);
  const Field constraints = f["constraints"];
  for (size_t i = 0; i < constraints.ArraySize(); ++i) {
    const Field c = constraints[i];
    PoseConstraint constraint;
    constraint.from = static_cast<int>(c["from"].Integer());
    constraint.to = static_cast<int>(c["to"].Integer());
    constraint.relative = c["relative"].Pose();
    constraint.information = ReadMatrix<Eigen::Matrix3d>(c["information"]);
    constraint.robust = c["robust"].Boolean();
    s->constraints.push_back(constraint);
  }
  const Field lines = f["lines"];
  for (size_t i = 0; i < lines.ArraySize(); ++i) {
    const Eigen::Vector2d line = ReadMatrix<Eigen::Vector2d>(lines[i]);
    s->lines.push_back({line.x(), line.y()});
  }
  const Field observations = f["line_observations"];
  for (size_t i = 0; i < observations.ArraySize(); ++i) {
    const Field o = observations[i];
    s->line_observations.push_back(
        {static_cast<int>(o["node"].Integer()), static_cast<int>(o["line"].Integer()),
         o["phi"].Number(), o["c"].Number(), ReadMatrix<Eigen::Matrix2d>(o["information"])});
  }
  const Field extents = f["line_extents"];
  for (size_t i = 0; i < extents.ArraySize(); ++i) {
    const Eigen::Vector2d extent = ReadMatrix<Eigen::Vector2d>(extents[i]);
    s->line_extents.push_back({extent.x(), extent.y()});
  }
}

json FrontEndJson(const SlamState& s) {
  json odometry = json::array();
  for (const OdometryReading& r : s.odometry) {
    odometry.push_back({r.time, r.pose.x(), r.pose.y(), r.pose.angle()});
  }
  json counters = json::object();
  for (const auto& [name, member] : kCounters) counters[name] = s.counters.*member;
  return {{"map_node_poses", PosesJson(s.map_node_poses)},
          {"last_rebuild_node", s.last_rebuild_node},
          {"translation_scale_sums", MatrixJson(s.translation_scale_sums)},
          {"rotation_scale_sums", MatrixJson(s.rotation_scale_sums)},
          {"odometry", odometry},
          {"scan_steps", s.scan_steps},
          {"pose", EstimateJson(s.pose)},
          {"published", EstimateJson(s.published)},
          {"started", s.started},
          {"have_last_odometry", s.have_last_odometry},
          {"last_odometry", PoseJson(s.last_odometry)},
          {"last_update_pose", PoseJson(s.last_update_pose)},
          {"counters", counters}};
}

void ReadFrontEnd(const Field& f, SlamState* s) {
  s->map_node_poses = ReadPoses(f["map_node_poses"]);
  s->last_rebuild_node = static_cast<int>(f["last_rebuild_node"].Integer());
  s->translation_scale_sums = ReadMatrix<Eigen::Vector2d>(f["translation_scale_sums"]);
  s->rotation_scale_sums = ReadMatrix<Eigen::Vector2d>(f["rotation_scale_sums"]);
  const Field odometry = f["odometry"];
  for (size_t i = 0; i < odometry.ArraySize(); ++i) {
    const Eigen::Vector4d r = ReadMatrix<Eigen::Vector4d>(odometry[i]);
    s->odometry.push_back({r[0], Rigid2(r[1], r[2], r[3])});
  }
  const Field steps = f["scan_steps"];
  for (size_t i = 0; i < steps.ArraySize(); ++i) s->scan_steps.push_back(steps[i].Number());
  s->pose = ReadEstimate(f["pose"]);
  s->published = ReadEstimate(f["published"]);
  s->started = f["started"].Boolean();
  s->have_last_odometry = f["have_last_odometry"].Boolean();
  s->last_odometry = f["last_odometry"].Pose();
  s->last_update_pose = f["last_update_pose"].Pose();
  const Field counters = f["counters"];
  for (const auto& [name, member] : kCounters) s->counters.*member = counters[name].Integer();
}

void AppendU32(uint32_t value, std::string* out) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

void AppendPoints(const std::vector<Eigen::Vector2d>& points, std::string* out) {
  for (const Eigen::Vector2d& p : points) {
    out->append(reinterpret_cast<const char*>(p.data()), 2 * sizeof(double));
  }
}

// Reads what a record holds from `log` at `*offset`, advancing it; false when cut short.
bool ReadU32(const std::string& log, size_t end, size_t* offset, uint32_t* value) {
  if (end - *offset < 4) return false;
  *value = 0;
  for (int i = 0; i < 4; ++i) {
    *value |= static_cast<uint32_t>(static_cast<uint8_t>(log[*offset + i])) << (8 * i);
  }
  *offset += 4;
  return true;
}

bool ReadPoints(const std::string& log, size_t end, uint32_t count, size_t* offset,
                std::vector<Eigen::Vector2d>* points) {
  const size_t size = static_cast<size_t>(count) * 2 * sizeof(double);
  if (end - *offset < size) return false;
  points->resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    std::memcpy((*points)[i].data(), log.data() + *offset + i * 2 * sizeof(double),
                2 * sizeof(double));
  }
  *offset += size;
  return true;
}

}  // namespace

std::string EncodeSlamHeader(const SlamState& state, int64_t utime, int64_t log_nodes,
                             int64_t log_bytes, uint32_t log_crc) {
  const json doc = {{"version", kVersion},
                    {"utime", utime},
                    {"log", {{"nodes", log_nodes}, {"bytes", log_bytes}, {"crc", log_crc}}},
                    {"graph", GraphJson(state)},
                    {"front_end", FrontEndJson(state)}};
  return EncodeCheckpoint(kMagic, doc);
}

std::string EncodeNodeRecord(const NodeScan& scan) {
  std::string record;
  record.reserve(8 + 16 * (scan.hits.size() + scan.no_returns.size()));
  AppendU32(static_cast<uint32_t>(scan.hits.size()), &record);
  AppendU32(static_cast<uint32_t>(scan.no_returns.size()), &record);
  AppendPoints(scan.hits, &record);
  AppendPoints(scan.no_returns, &record);
  return record;
}

SlamHeader DecodeSlamHeader(const std::string& bytes, const std::string& source) {
  const json doc = DecodeCheckpoint(bytes, kMagic, kWhat, source);
  const Field root(doc, "", source);
  root.CheckVersion(kVersion);
  SlamHeader header;
  header.utime = root["utime"].Integer();
  header.log_nodes = root["log"]["nodes"].Integer();
  header.log_bytes = root["log"]["bytes"].Integer();
  const int64_t crc = root["log"]["crc"].Integer();
  if (header.log_nodes < 0 || header.log_bytes < 0) root["log"].Fail("negative size");
  if (crc < 0 || crc > 0xffffffffLL) root["log"]["crc"].Fail("not a CRC-32");
  header.log_crc = static_cast<uint32_t>(crc);
  ReadGraph(root["graph"], &header.state);
  ReadFrontEnd(root["front_end"], &header.state);
  return header;
}

void DecodeNodeLog(const std::string& log, const SlamHeader& header, const std::string& source,
                   SlamState* state) {
  if (static_cast<int64_t>(log.size()) < header.log_bytes) {
    throw InputError(source + ": holds " + std::to_string(log.size()) + " bytes, its header " +
                     std::to_string(header.log_bytes));
  }
  const size_t end = static_cast<size_t>(header.log_bytes);
  if (Crc32(log.data(), end) != header.log_crc) {
    throw InputError(source + ": node log is corrupt (checksum mismatch)");
  }
  state->node_scans.clear();
  size_t offset = 0;
  for (int64_t node = 0; node < header.log_nodes; ++node) {
    NodeScan scan;
    uint32_t hits = 0, no_returns = 0;
    const bool whole = ReadU32(log, end, &offset, &hits) &&
                       ReadU32(log, end, &offset, &no_returns) && hits <= kMaxBeamsPerNode &&
                       no_returns <= kMaxBeamsPerNode &&
                       ReadPoints(log, end, hits, &offset, &scan.hits) &&
                       ReadPoints(log, end, no_returns, &offset, &scan.no_returns);
    if (!whole) throw InputError(source + ": node " + std::to_string(node) + " is cut short");
    state->node_scans.push_back(std::move(scan));
  }
  if (offset != end) throw InputError(source + ": bytes after its last node");
}

SlamStateFile::SlamStateFile(const std::string& directory, const std::string& robot,
                             int64_t min_interval_us)
    : min_interval_us_(min_interval_us) {
  if (directory.empty()) return;
  header_path_ = PathInStateFolder(directory, "slam_" + robot + ".ckpt");
  log_path_ = PathInStateFolder(directory, "slam_" + robot + ".nodes");
}

bool SlamStateFile::RestoreInto(SlamProcessor* slam, std::ostream& log) {
  if (!enabled()) return false;
  try {
    const std::optional<std::string> header_bytes = ReadFileIfExists(header_path_);
    if (!header_bytes) return false;
    SlamHeader header = DecodeSlamHeader(*header_bytes, header_path_);
    const std::optional<std::string> nodes = ReadFileIfExists(log_path_);
    DecodeNodeLog(nodes.value_or(""), header, log_path_, &header.state);
    try {
      slam->Restore(header.state);
    } catch (const std::invalid_argument& e) {
      throw InputError(header_path_ + ": does not fit this SLAM: " + e.what());
    }
    log_nodes_ = header.log_nodes;
    log_bytes_ = header.log_bytes;
    log_crc_ = header.log_crc;
    written_scans_ = header.state.counters.scans;
    log << "restored " << header.log_nodes << " nodes from " << header_path_
        << " (taken at t=" << header.utime * 1e-6 << " s)\n";
    return true;
  } catch (const InputError& e) {
    log << e.what() << "; starting a new map\n";
    return false;
  }
}

void SlamStateFile::AppendNodes(const SlamState& state) {
  if (static_cast<int64_t>(state.node_scans.size()) <= log_nodes_) return;
  const int fd = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + log_path_ + ": " + std::strerror(errno));
  // Whatever lies past the last header's bytes is a write that a kill cut short.
  bool ok = ::ftruncate(fd, log_bytes_) == 0 && ::lseek(fd, log_bytes_, SEEK_SET) == log_bytes_;
  std::string records;
  for (size_t i = static_cast<size_t>(log_nodes_); i < state.node_scans.size(); ++i) {
    records += EncodeNodeRecord(state.node_scans[i]);
  }
  size_t written = 0;
  while (ok && written < records.size()) {
    const ssize_t n = ::write(fd, records.data() + written, records.size() - written);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) written += static_cast<size_t>(n);
  }
  ok = ok && ::fsync(fd) == 0;
  const int error = errno;
  ok = (::close(fd) == 0) && ok;
  if (!ok) throw std::runtime_error("cannot write " + log_path_ + ": " + std::strerror(error));
  log_crc_ = Crc32(records.data(), records.size(), log_crc_);
  log_bytes_ += static_cast<int64_t>(records.size());
  log_nodes_ = static_cast<int64_t>(state.node_scans.size());
}

bool SlamStateFile::MaybeWrite(const SlamProcessor& slam, int64_t utime) {
  if (!enabled() || !slam.has_state() || slam.counters().scans == written_scans_) return false;
  if (last_write_utime_ >= 0 && utime - last_write_utime_ < min_interval_us_) return false;
  // A failed write is tried again after the interval, not on every tick.
  last_write_utime_ = utime;
  const SlamState state = slam.State();
  AppendNodes(state);
  WriteFileAtomically(header_path_,
                      EncodeSlamHeader(state, utime, log_nodes_, log_bytes_, log_crc_));
  written_scans_ = state.counters.scans;
  return true;
}

}  // namespace slam
}  // namespace mrslam
