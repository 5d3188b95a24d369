#include "merge/merger_state_file.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_maps.h"

namespace mrslam {
namespace merge {
namespace {

namespace fs = std::filesystem;

fs::path FreshFolder(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() /
                       ("mrslam_state_" + tag + "_" + std::to_string(::getpid())) / "state";
  fs::remove_all(dir.parent_path());
  return dir;
}

TEST_CASE("merger state file: written after a change, at most once a second, then restored") {
  if (testing::TestMapsMissing()) return;
  const testing::ThreeMaps three = testing::MakeThreeMaps();
  const fs::path dir = FreshFolder("write");
  MergerStateFile file(dir.string());
  REQUIRE(fs::is_directory(dir));
  OnlineMerger merger({"R1", "R2", "R3"}, OnlineMergerOptions{});
  for (const NamedGrid& m : three.maps) merger.SetMap(m.name, m.grid);
  CHECK_FALSE(file.MaybeWrite(merger, 0));  // nothing changed yet
  merger.Step(1000000);
  file.MarkChanged();
  CHECK(file.MaybeWrite(merger, 1000000));
  CHECK_FALSE(file.MaybeWrite(merger, 1500000));  // nothing new
  file.MarkChanged();
  CHECK_FALSE(file.MaybeWrite(merger, 1500000));  // too soon
  CHECK(file.MaybeWrite(merger, 2000000));

  OnlineMerger restarted({"R1", "R2", "R3"}, OnlineMergerOptions{});
  std::ostringstream log;
  CHECK(MergerStateFile(dir.string()).RestoreInto(&restarted, log) == 3);
  CHECK(log.str().find("merge: restored 3 maps") == 0);
  CHECK(log.str().find("taken at t=2 s") != std::string::npos);
  fs::remove_all(dir.parent_path());
}

TEST_CASE("merger state file: a corrupt checkpoint is refused and the merger starts empty") {
  const fs::path dir = FreshFolder("corrupt");
  fs::create_directories(dir);
  std::ofstream(dir / "merge.ckpt") << "MRSLAMMC not a checkpoint at all";
  OnlineMerger merger({"R1", "R2"}, OnlineMergerOptions{});
  std::ostringstream log;
  CHECK(MergerStateFile(dir.string()).RestoreInto(&merger, log) == 0);
  CHECK(log.str() == "merge: " + (dir / "merge.ckpt").string() +
                         ": merger checkpoint is corrupt (checksum mismatch); starting empty\n");
  CHECK(merger.Checkpoint(0).maps.empty());
  fs::remove_all(dir.parent_path());
}

TEST_CASE("merger state file: off without a folder, and a folder that cannot be made fails") {
  MergerStateFile off("");
  CHECK_FALSE(off.enabled());
  OnlineMerger merger({"R1"}, OnlineMergerOptions{});
  off.MarkChanged();
  CHECK_FALSE(off.MaybeWrite(merger, 0));

  const fs::path dir = FreshFolder("blocked");
  fs::create_directories(dir.parent_path());
  std::ofstream(dir) << "a file where the folder must go";
  CHECK_THROWS_WITH(MergerStateFile(dir.string()), Catch::Contains(dir.string()));
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
