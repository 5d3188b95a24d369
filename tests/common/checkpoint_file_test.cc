#include "common/checkpoint_file.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"

namespace mrslam {
namespace {

using nlohmann::json;

const json kDocument = {{"version", 2},
                        {"pose", PoseJson(Rigid2(1.0, -2.0, 0.5))},
                        {"list", {1, 2, 3}},
                        {"pair", {1, 2}},
                        {"blob", json::binary({1, 2, 250})}};

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("a checkpoint container decodes to the document it was given") {
  const std::string bytes = EncodeCheckpoint("MRSLAMXX", kDocument);
  CHECK(bytes.compare(0, 8, "MRSLAMXX") == 0);
  CHECK(DecodeCheckpoint(bytes, "MRSLAMXX", "test checkpoint", "f.ckpt") == kDocument);
}

TEST_CASE("a checkpoint container of another kind, truncated or flipped is refused") {
  const std::string bytes = EncodeCheckpoint("MRSLAMXX", kDocument);
  CHECK(ErrorOf([&] { DecodeCheckpoint(bytes, "MRSLAMYY", "y checkpoint", "f.ckpt"); }) ==
        "f.ckpt: not a y checkpoint (no MRSLAMYY header)");
  CHECK(ErrorOf([&] {
          DecodeCheckpoint(bytes.substr(0, bytes.size() - 3), "MRSLAMXX", "x", "f.ckpt");
        }).find("f.ckpt: x is corrupt") == 0);
  for (size_t i = 8; i < bytes.size(); ++i) {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x10);
    CHECK(ErrorOf([&] { DecodeCheckpoint(flipped, "MRSLAMXX", "x", "f.ckpt"); }) != "");
  }
}

TEST_CASE("a checkpoint field names its path when it is missing or of the wrong type") {
  const std::string source = "f.ckpt";
  const CheckpointField doc(kDocument, "", source);
  CHECK(doc["pose"].Pose().translation().x() == 1.0);
  CHECK(doc["list"][2].Integer() == 3);
  CHECK(doc["blob"].Binary().size() == 3);
  CHECK(ErrorOf([&] { doc["absent"].Integer(); }) == "f.ckpt: checkpoint field 'absent': missing");
  CHECK(ErrorOf([&] { doc["list"][3].Integer(); }) ==
        "f.ckpt: checkpoint field 'list[3]': missing");
  CHECK(ErrorOf([&] { doc["pose"].String(); }) ==
        "f.ckpt: checkpoint field 'pose': expected a string");
  CHECK(ErrorOf([&] { doc["pair"].Pose(); }) ==
        "f.ckpt: checkpoint field 'pair': expected [x, y, theta]");
  CHECK(ErrorOf([&] { doc.CheckVersion(1); }) ==
        "f.ckpt: checkpoint field 'version': version 2, this build reads version 1");
  doc.CheckVersion(2);
}

TEST_CASE("a checkpoint file is written whole and read back, a missing one is none") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("mrslam_checkpoint_file_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "x.ckpt").string();
  CHECK_FALSE(ReadFileIfExists(path).has_value());
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second");
  CHECK(ReadFileIfExists(path) == std::optional<std::string>("second"));
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  CHECK_THROWS_WITH(WriteFileAtomically((dir / "missing" / "x.ckpt").string(), "x"),
                    Catch::Contains((dir / "missing" / "x.ckpt.tmp").string()));
  std::filesystem::remove_all(dir);
}

TEST_CASE("failed checkpoint writes are counted, and said the first times and every 100th") {
  CheckpointWriteFailures failures("slam_Luna");
  std::ostringstream log;
  for (int i = 0; i < 200; ++i) failures.Note("cannot write x.tmp: No space left on device", log);
  CHECK(failures.count() == 200);
  std::istringstream lines(log.str());
  std::vector<std::string> said;
  for (std::string line; std::getline(lines, line);) said.push_back(line);
  REQUIRE(said.size() == 5);
  CHECK(said[0] ==
        "slam_Luna: checkpoint not written (1 failure so far; a restart would start from the "
        "last one written): cannot write x.tmp: No space left on device");
  CHECK(said[4].find("(200 failures so far;") != std::string::npos);
}

}  // namespace
}  // namespace mrslam
