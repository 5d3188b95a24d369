#include "merge/merger_checkpoint.h"

#include <zlib.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/errors.h"

namespace mrslam {
namespace merge {
namespace {

namespace fs = std::filesystem;

OccupancyGrid SmallMap(int width, int height, double origin_x) {
  GridGeometry g;
  g.width = width;
  g.height = height;
  g.resolution = 0.05;
  g.origin = Eigen::Vector2d(origin_x, -1.25);
  OccupancyGrid grid(g);
  for (int x = 0; x < width; ++x) grid.at(x, height / 2) = kCellOccupied;
  for (int x = 0; x < width / 2; ++x) grid.at(x, 0) = kCellFree;
  return grid;
}

MergerCheckpoint SampleCheckpoint() {
  MergerCheckpoint c;
  c.utime = 61'000'000;
  c.last_step_utime = 60'000'000;
  c.robots = {"Jade", "Luna", "Mars"};
  c.maps.push_back({"Jade", SmallMap(40, 30, 0.5), false});
  c.maps.push_back({"Luna", SmallMap(25, 60, -3.0), true});
  PairCheckpoint pair;
  pair.first = "Jade";
  pair.second = "Luna";
  pair.hysteresis.has_transform = true;
  pair.hysteresis.held = Rigid2(1.5, -0.25, 0.3);
  pair.hysteresis.held_score = 0.97;
  pair.hysteresis.changes = 1;
  pair.hysteresis.challenger = Rigid2(0.1, 0.2, -0.1);
  pair.hysteresis.challenger_count = 2;
  pair.failed_checks = 1;
  pair.accepted_utime = 10'000'000;
  c.pairs.push_back(pair);
  c.robot_accepted_utime = {{"Luna", 10'000'000}};
  return c;
}

void CheckSamePose(const Rigid2& a, const Rigid2& b) {
  CHECK(a.x() == b.x());
  CHECK(a.y() == b.y());
  CHECK(a.angle() == b.angle());
}

// A checkpoint file holding `doc`, with a valid magic and checksum.
std::string WithValidFrame(const nlohmann::json& doc) {
  const std::vector<uint8_t> cbor = nlohmann::json::to_cbor(doc);
  std::string bytes = "MRSLAMMC";
  bytes.append(cbor.begin(), cbor.end());
  const uint32_t crc = static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((crc >> (8 * i)) & 0xff));
  return bytes;
}

std::string DecodeError(const std::string& bytes) {
  try {
    DecodeMergerCheckpoint(bytes, "state/merge.ckpt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("a merger checkpoint decodes to what was encoded") {
  const MergerCheckpoint in = SampleCheckpoint();
  const MergerCheckpoint out = DecodeMergerCheckpoint(EncodeMergerCheckpoint(in), "test");
  CHECK(out.utime == in.utime);
  CHECK(out.last_step_utime == in.last_step_utime);
  CHECK(out.robots == in.robots);
  REQUIRE(out.maps.size() == 2);
  for (size_t i = 0; i < in.maps.size(); ++i) {
    CHECK(out.maps[i].robot == in.maps[i].robot);
    CHECK(out.maps[i].changed == in.maps[i].changed);
    CHECK(out.maps[i].grid.width() == in.maps[i].grid.width());
    CHECK(out.maps[i].grid.height() == in.maps[i].grid.height());
    CHECK(out.maps[i].grid.geometry.origin == in.maps[i].grid.geometry.origin);
    CHECK(out.maps[i].grid.cells == in.maps[i].grid.cells);
  }
  REQUIRE(out.pairs.size() == 1);
  const PairCheckpoint& p = out.pairs[0];
  CHECK(p.first == "Jade");
  CHECK(p.second == "Luna");
  CHECK(p.hysteresis.has_transform);
  CheckSamePose(p.hysteresis.held, in.pairs[0].hysteresis.held);
  CheckSamePose(p.hysteresis.challenger, in.pairs[0].hysteresis.challenger);
  CHECK(p.hysteresis.held_score == 0.97);
  CHECK(p.hysteresis.changes == 1);
  CHECK(p.hysteresis.challenger_count == 2);
  CHECK(p.failed_checks == 1);
  CHECK(p.accepted_utime == 10'000'000);
  CHECK(out.robot_accepted_utime == in.robot_accepted_utime);
}

TEST_CASE("a damaged merger checkpoint is refused, naming the file") {
  const std::string good = EncodeMergerCheckpoint(SampleCheckpoint());
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  CHECK(DecodeError(flipped) ==
        "state/merge.ckpt: merger checkpoint is corrupt (checksum mismatch)");
  CHECK(DecodeError(good.substr(0, good.size() - 7)).find("state/merge.ckpt: merger checkpoint") ==
        0);
  CHECK(DecodeError("") == "state/merge.ckpt: not a merger checkpoint (no MRSLAMMC header)");
  CHECK(DecodeError("MRSLAMMC") ==
        "state/merge.ckpt: not a merger checkpoint (no MRSLAMMC header)");
}

TEST_CASE("a merger checkpoint of another version or with a bad field names the field") {
  const std::string good = EncodeMergerCheckpoint(SampleCheckpoint());
  const nlohmann::json sample = nlohmann::json::from_cbor(good.begin() + 8, good.end() - 4);

  nlohmann::json newer = sample;
  newer["version"] = 2;
  CHECK(DecodeError(WithValidFrame(newer)) ==
        "state/merge.ckpt: checkpoint field 'version': version 2, this build reads version 1");

  nlohmann::json no_width = sample;
  no_width["maps"][1].erase("width");
  CHECK(DecodeError(WithValidFrame(no_width)) ==
        "state/merge.ckpt: checkpoint field 'maps[1].width': missing");

  nlohmann::json bad_pose = sample;
  bad_pose["pairs"][0]["hysteresis"]["held"] = {1.0, "x", 0.0};
  CHECK(DecodeError(WithValidFrame(bad_pose)) ==
        "state/merge.ckpt: checkpoint field 'pairs[0].hysteresis.held[1]': expected a number");

  nlohmann::json short_cells = sample;
  short_cells["maps"][0]["height"] = 31;
  CHECK(DecodeError(WithValidFrame(short_cells)).find("checkpoint field 'maps[0].cells'") !=
        std::string::npos);
}

TEST_CASE("a checkpoint file is replaced whole, and a missing one is no checkpoint") {
  const fs::path dir = fs::temp_directory_path() / ("mrslam_ckpt_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "merge.ckpt").string();
  CHECK_FALSE(ReadMergerCheckpoint(path).has_value());

  MergerCheckpoint first = SampleCheckpoint();
  WriteFileAtomically(path, EncodeMergerCheckpoint(first));
  MergerCheckpoint second = SampleCheckpoint();
  second.utime = 62'000'000;
  WriteFileAtomically(path, EncodeMergerCheckpoint(second));
  const std::optional<MergerCheckpoint> read = ReadMergerCheckpoint(path);
  REQUIRE(read.has_value());
  CHECK(read->utime == 62'000'000);
  CHECK_FALSE(fs::exists(path + ".tmp"));

  std::ofstream(path, std::ios::binary | std::ios::trunc) << "MRSLAMMC garbage";
  CHECK_THROWS_AS(ReadMergerCheckpoint(path), InputError);

  // A directory where the file must go cannot be written, even by root.
  fs::create_directories(dir / "blocked.ckpt.tmp");
  CHECK_THROWS_WITH(WriteFileAtomically((dir / "blocked.ckpt").string(), "x"),
                    Catch::Contains((dir / "blocked.ckpt.tmp").string()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
