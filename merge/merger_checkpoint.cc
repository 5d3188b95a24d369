#include "merge/merger_checkpoint.h"

#include <nlohmann/json.hpp>

#include "common/checkpoint_file.h"
#include "common/errors.h"
#include "common/grid_codec.h"

namespace mrslam {
namespace merge {
namespace {

using nlohmann::json;
using Field = CheckpointField;

constexpr char kMagic[] = "MRSLAMMC";
constexpr char kWhat[] = "merger checkpoint";
// A map larger than this many cells is not a robot's map but a corrupt size.
constexpr int64_t kMaxCells = int64_t{1} << 28;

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
  doc.CheckVersion(MergerCheckpoint::kVersion);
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
  return EncodeCheckpoint(kMagic, doc);
}

MergerCheckpoint DecodeMergerCheckpoint(const std::string& bytes, const std::string& source) {
  const json doc = DecodeCheckpoint(bytes, kMagic, kWhat, source);
  return ReadDocument(Field(doc, "", source), source);
}

std::optional<MergerCheckpoint> ReadMergerCheckpoint(const std::string& path) {
  const std::optional<std::string> bytes = ReadFileIfExists(path);
  if (!bytes) return std::nullopt;
  return DecodeMergerCheckpoint(*bytes, path);
}

}  // namespace merge
}  // namespace mrslam
