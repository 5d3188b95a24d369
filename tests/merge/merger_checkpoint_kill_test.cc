// A merger killed while it writes its checkpoint leaves the old checkpoint or the new one,
// never a broken one; a damaged file is refused and the merger starts empty.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "common/errors.h"
#include "merge/merger_checkpoint.h"
#include "merge/merger_state_file.h"
#include "merge/online_merger.h"

namespace mrslam {
namespace merge {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kRobots = {"Jade", "Luna", "Mars"};

fs::path FreshFolder(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() /
                       ("mrslam_ckpt_kill_" + tag + "_" + std::to_string(::getpid())) / "state";
  fs::remove_all(dir.parent_path());
  fs::create_directories(dir);
  return dir;
}

// Random cells compress poorly, so the file is large and a write takes a while.
OccupancyGrid NoisyMap(int size, uint32_t seed) {
  GridGeometry g;
  g.width = size;
  g.height = size;
  g.resolution = 0.05;
  g.origin = Eigen::Vector2d(-0.5 * size * g.resolution, -0.5 * size * g.resolution);
  OccupancyGrid grid(g);
  std::mt19937 random(seed);
  const int8_t values[] = {kCellUnknown, kCellFree, kCellOccupied};
  for (int8_t& cell : grid.cells) cell = values[random() % 3];
  return grid;
}

MergerCheckpoint LargeCheckpoint(int64_t utime, uint32_t seed, int map_size) {
  MergerCheckpoint c;
  c.utime = utime;
  c.last_step_utime = utime - 1000000;
  c.robots = kRobots;
  for (size_t i = 0; i < kRobots.size(); ++i) {
    c.maps.push_back({kRobots[i], NoisyMap(map_size, seed + static_cast<uint32_t>(i)), i == 0});
  }
  PairCheckpoint pair;
  pair.first = "Jade";
  pair.second = "Luna";
  pair.hysteresis.has_transform = true;
  pair.hysteresis.held = Rigid2(0.001 * static_cast<double>(seed), -0.25, 0.3);
  pair.accepted_utime = utime - 2000000;
  c.pairs.push_back(pair);
  c.robot_accepted_utime = {{"Luna", pair.accepted_utime}};
  return c;
}

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs in the forked child of a single-threaded test process: it only writes the two
// prepared files in turn until it is killed, and never returns into the test framework.
[[noreturn]] void WriteInTurnsUntilKilled(const std::string& path, const std::string& first,
                                          const std::string& second) {
  try {
    for (uint64_t i = 0;; ++i) WriteFileAtomically(path, i % 2 == 0 ? first : second);
  } catch (...) {
  }
  ::_exit(1);
}

// Forks a writer, lets it run for `delay` (counted from its first complete write when
// `after_first_write`), SIGKILLs it, and says whether it died by the kill.
bool KillWriterAfter(std::chrono::microseconds delay, bool after_first_write,
                     const std::string& path, const std::string& first, const std::string& second) {
  const pid_t child = ::fork();
  if (child < 0) FAIL("fork failed");
  if (child == 0) WriteInTurnsUntilKilled(path, first, second);
  int status = 0;
  while (after_first_write && !fs::exists(path)) {
    if (::waitpid(child, &status, WNOHANG) == child) return false;  // it failed to write
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  std::this_thread::sleep_for(delay);
  ::kill(child, SIGKILL);
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

TEST_CASE("a merger killed while writing its checkpoint leaves the old one or the new one") {
  const fs::path dir = FreshFolder("loop");
  const std::string path = (dir / "merge.ckpt").string();
  const MergerCheckpoint old_state = LargeCheckpoint(61000000, 11, 1000);
  const MergerCheckpoint new_state = LargeCheckpoint(62000000, 23, 1000);
  const std::string old_bytes = EncodeMergerCheckpoint(old_state);
  const std::string new_bytes = EncodeMergerCheckpoint(new_state);
  REQUIRE(old_bytes != new_bytes);

  // The first kill comes at once, before the first write can finish; the others, once a
  // checkpoint is there, after delays spread over a few writes' time, so that they land
  // inside a write and between writes.
  constexpr int kRounds = 40;
  bool ever_written = false;
  for (int round = 0; round < kRounds; ++round) {
    const std::chrono::microseconds delay((round * 7919) % 30000);
    INFO("round " << round << ", killed after " << delay.count() << " us");
    REQUIRE(KillWriterAfter(delay, round > 0, path, old_bytes, new_bytes));

    const std::optional<MergerCheckpoint> read = ReadMergerCheckpoint(path);
    if (!read) {
      CHECK_FALSE(ever_written);  // a rename never takes a checkpoint away
      continue;
    }
    ever_written = true;
    // Compared outside the assertion, so that a failure does not print megabytes.
    const std::string bytes = FileBytes(path);
    const bool old_or_new = bytes == old_bytes || bytes == new_bytes;
    CHECK(old_or_new);
    CHECK((read->utime == old_state.utime || read->utime == new_state.utime));
    REQUIRE(read->maps.size() == kRobots.size());
    const MergerCheckpoint& expected = read->utime == old_state.utime ? old_state : new_state;
    for (size_t i = 0; i < kRobots.size(); ++i) {
      const bool same_cells = read->maps[i].grid.cells == expected.maps[i].grid.cells;
      CHECK(same_cells);
    }
  }
  REQUIRE(ever_written);

  // A leftover .tmp is neither read nor in the way of the next write.
  std::ofstream(path + ".tmp", std::ios::binary | std::ios::trunc) << "MRSLAMMC half a file";
  OnlineMerger merger(kRobots, OnlineMergerOptions{});
  std::ostringstream log;
  CHECK(MergerStateFile(dir.string()).RestoreInto(&merger, log) ==
        static_cast<int>(kRobots.size()));
  CHECK(log.str().find("merge: restored 3 maps") == 0);
  WriteFileAtomically(path, new_bytes);
  const bool replaced = FileBytes(path) == new_bytes;
  CHECK(replaced);
  CHECK_FALSE(fs::exists(path + ".tmp"));
  fs::remove_all(dir.parent_path());
}

std::string ReadError(const std::string& path) {
  try {
    ReadMergerCheckpoint(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("a truncated or bit-flipped checkpoint file is refused and the merger starts empty") {
  const fs::path dir = FreshFolder("damaged");
  const std::string path = (dir / "merge.ckpt").string();
  const std::string good = EncodeMergerCheckpoint(LargeCheckpoint(61000000, 5, 64));
  std::string flipped = good;
  flipped[good.size() / 3] ^= 0x01;
  const std::pair<const char*, std::string> damaged[] = {
      {"truncated", good.substr(0, good.size() / 2)},
      {"one flipped byte", flipped},
  };

  // The intact file restores, so an empty merger below comes from the damage alone.
  WriteFileAtomically(path, good);
  {
    OnlineMerger merger(kRobots, OnlineMergerOptions{});
    std::ostringstream log;
    REQUIRE(MergerStateFile(dir.string()).RestoreInto(&merger, log) == 3);
  }
  for (const auto& [what, bytes] : damaged) {
    INFO(what);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    const std::string error = ReadError(path);
    CHECK(error.find(path + ": merger checkpoint") == 0);

    OnlineMerger merger(kRobots, OnlineMergerOptions{});
    std::ostringstream log;
    CHECK(MergerStateFile(dir.string()).RestoreInto(&merger, log) == 0);
    CHECK(log.str() == "merge: " + error + "; starting empty\n");
    CHECK(merger.Checkpoint(0).maps.empty());
    CHECK(merger.Checkpoint(0).pairs.empty());
  }
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
