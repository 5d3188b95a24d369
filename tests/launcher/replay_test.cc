// Recording a run with `mrslam run --log`, replaying the merger on it with `mrslam replay`,
// and merging two maps straight out of the log (own network namespace).
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <mrslam/map_transform_set_t.hpp>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

std::string Capture(const std::string& command, int* exit_code) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

TEST_CASE("a recorded run replays into the merger with the same transforms") {
  unsetenv("MRSLAM_LCM_URL");  // each command picks a port of its own
  const std::string bin = std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam";
  const fs::path dir = fs::temp_directory_path() / ("mrslam_replay_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "run.lcmlog").string();
  int code = -1;
  const std::string run_output =
      Capture(bin + " run " + MRSLAM_SOURCE_DIR + "/scenarios/small_two.yaml --quiet " +
                  "--without render --log " + log + " --out " + (dir / "live").string() + " 2>&1",
              &code);
  INFO(run_output);
  REQUIRE((code == 0 || code == 1));
  REQUIRE(fs::exists(log));
  REQUIRE(fs::exists(log + ".json"));

  // The live merger's last transforms, as recorded.
  mrslam::map_transform_set_t live;
  bool have_live = false;
  {
    lcm::LogFile file(log, "r");
    REQUIRE(file.good());
    while (const lcm::LogEvent* event = file.readNextEvent()) {
      if (event->channel == "MAP_TRANSFORMS" && live.decode(event->data, 0, event->datalen) >= 0) {
        have_live = true;
      }
    }
  }
  REQUIRE(have_live);
  int live_valid = 0;
  for (const auto& t : live.transforms) live_valid += t.valid ? 1 : 0;
  CHECK(live_valid == 2);  // the two robots of the flat were merged live

  const std::string replay_output = Capture(
      bin + " replay " + log + " --only merge --quiet --out " + (dir / "replay").string() + " 2>&1",
      &code);
  INFO(replay_output);
  CHECK(code == 0);
  std::ifstream in(dir / "replay" / "replay.json");
  REQUIRE(in);
  nlohmann::json replay;
  in >> replay;
  REQUIRE(replay["map_transforms"].is_object());
  const auto& replayed = replay["map_transforms"]["transforms"];
  REQUIRE(replayed.size() == live.transforms.size());
  for (size_t i = 0; i < replayed.size(); ++i) {
    INFO("robot " << live.transforms[i].robot);
    CHECK(replayed[i]["robot"] == live.transforms[i].robot);
    CHECK(replayed[i]["valid"] == live.transforms[i].valid);
    CHECK(replayed[i]["x"].get<double>() == live.transforms[i].x);
    CHECK(replayed[i]["y"].get<double>() == live.transforms[i].y);
    CHECK(replayed[i]["theta"].get<double>() == live.transforms[i].theta);
  }
  CHECK(replay["ticks"].get<int>() > 10);

  // Two maps straight out of the log: each robot's newest, as the live merger last saw them.
  // (Not an earlier time: this small run's maps have few corners, and at 15-30 s a merge
  // rests on 5 inliers or fails, depending on a few cells.)
  const std::string merged =
      Capture(bin + " merge --log " + log + " --robots Jade,Luna --json 2>/dev/null", &code);
  INFO(merged);
  CHECK(code == 0);
  const nlohmann::json result = nlohmann::json::parse(merged);
  CHECK(result["accepted"] == true);
  // A robot that is not in the log is a clear error.
  Capture(bin + " merge --log " + log + " --robots Jade,Nobody 2>/dev/null", &code);
  CHECK(code == 2);
  fs::remove_all(dir);
}

}  // namespace
