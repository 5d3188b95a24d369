// `mrslam slam`: the command as a user runs it, on logs written to a temp folder.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Outcome Run(const std::string& arguments) {
  const std::string command =
      std::string(MRSLAM_BINARY_DIR) + "/bin/mrslam slam " + arguments + " 2>&1";
  Outcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) outcome.output.append(buffer, n);
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mrslam_slam_command_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Range from (x, y) along angle to the walls of the room [0, 8] x [0, 5] m.
double RoomRange(double x, double y, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  double range = 1e9;
  if (c > 1e-9) range = std::min(range, (8.0 - x) / c);
  if (c < -1e-9) range = std::min(range, -x / c);
  if (s > 1e-9) range = std::min(range, (5.0 - y) / s);
  if (s < -1e-9) range = std::min(range, -y / s);
  return range;
}

// A CARMEN log of a robot driving along the room, 180 beams each, 0.2 m apart.
std::string RoomLog(int scans) {
  std::ostringstream log;
  log.precision(8);
  log << "# a synthetic room\n";
  for (int i = 0; i < scans; ++i) {
    const double x = 1.5 + 0.2 * i, y = 2.5, theta = 0.05 * std::sin(0.3 * i);
    log << "FLASER 180";
    for (int b = 0; b < 180; ++b) log << " " << RoomRange(x, y, theta - M_PI / 2 + b * M_PI / 180);
    log << " " << x << " " << y << " " << theta << " " << x << " " << y << " " << theta << " "
        << 10.0 + i << " pippo " << 10.0 + i << "\n";
  }
  return log.str();
}

TEST_CASE("mrslam slam exits 2 naming the file and line of a malformed log") {
  const fs::path dir = TempDir("malformed");
  const fs::path log = dir / "bad.log";
  std::string text = RoomLog(3);
  text += "FLASER 180 1.0 2.0 3.0\n";  // line 5: truncated
  std::ofstream(log) << text;
  const Outcome outcome = Run(log.string());
  INFO(outcome.output);
  CHECK(outcome.exit_code == 2);
  CHECK(outcome.output.find(log.string() + ":5:") != std::string::npos);
  CHECK(outcome.output.find("truncated") != std::string::npos);
  CHECK(Run((dir / "missing.log").string()).exit_code == 2);
  fs::remove_all(dir);
}

TEST_CASE("mrslam slam writes the map, both trajectories and the image, and prints JSON") {
  const fs::path dir = TempDir("outputs");
  const fs::path log = dir / "room.log";
  const int scans = 25;
  std::ofstream(log) << RoomLog(scans);
  const fs::path out = dir / "out";
  const Outcome outcome = Run(log.string() + " --json --seed 3 --out " + out.string());
  INFO(outcome.output);
  REQUIRE(outcome.exit_code == 0);
  for (const char* file : {"map.pgm", "map.yaml", "trajectory.tum", "reference.tum", "final.png"}) {
    CHECK(fs::file_size(out / file) > 0);
  }
  // One TUM line per scan; the reference is the log's poses.
  std::ifstream reference(out / "reference.tum");
  std::string line;
  int lines = 0;
  double t, x, y, z, qx, qy, qz, qw;
  while (std::getline(reference, line)) {
    std::istringstream(line) >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    if (lines == 0) CHECK(x == Approx(1.5));
    ++lines;
  }
  CHECK(lines == scans);
  CHECK(x == Approx(1.5 + 0.2 * (scans - 1)));
  const nlohmann::json json = nlohmann::json::parse(outcome.output);
  CHECK(json["scans"] == scans);
  for (const char* key : {"ate_rmse_m", "wall_agreement"}) CHECK(json.contains(key));
  CHECK(json["rpe_1m"].contains("translation_m"));
  CHECK(json["rpe_1m"].contains("rotation_rad"));
  CHECK(json["rpe_10m"].contains("translation_percent"));
  CHECK(json["ms_per_scan"].contains("median"));
  CHECK(json["ms_per_scan"].contains("p95"));
  // A bare room is easy: the SLAM stays on the walls.
  CHECK(json["ate_rmse_m"].get<double>() < 0.05);
  CHECK(json["wall_agreement"].get<double>() > 0.9);
  fs::remove_all(dir);
}

TEST_CASE("mrslam slam reads the SLAM's options from a file's slam: section, refusing typos") {
  const fs::path dir = TempDir("options");
  const fs::path log = dir / "room.log";
  std::ofstream(log) << RoomLog(8);
  const fs::path coarse = dir / "coarse.yaml";
  std::ofstream(coarse) << "name: a scenario's other keys are ignored\n"
                        << "slam: {map_period: 2, map: {resolution: 0.1}}\n";
  const Outcome run =
      Run(log.string() + " --slam-options " + coarse.string() + " --out " + (dir / "out").string());
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  std::ifstream map_yaml(dir / "out" / "map.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(map_yaml)),
                         std::istreambuf_iterator<char>());
  CHECK(yaml.find("resolution: 0.1") != std::string::npos);  // not the default 0.05

  const fs::path typo = dir / "typo.yaml";
  std::ofstream(typo) << "slam: {map: {resolutoin: 0.1}}\n";
  const Outcome refused = Run(log.string() + " --slam-options " + typo.string());
  CHECK(refused.exit_code == 2);
  CHECK(refused.output.find(typo.string() + ": key 'slam.map.resolutoin'") != std::string::npos);
  const fs::path none = dir / "none.yaml";
  std::ofstream(none) << "name: no slam section\n";
  const Outcome without = Run(log.string() + " --slam-options " + none.string());
  CHECK(without.exit_code == 2);
  CHECK(without.output.find(none.string() + ": expected a 'slam:' mapping") != std::string::npos);
  const Outcome missing = Run(log.string() + " --slam-options " + (dir / "gone.yaml").string());
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("gone.yaml: cannot read") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("mrslam slam fails, naming the path, when an output cannot be written") {
  const fs::path dir = TempDir("unwritable");
  const fs::path log = dir / "room.log";
  std::ofstream(log) << RoomLog(8);
  const fs::path blocker = dir / "a_file";
  std::ofstream(blocker) << "not a folder";
  const Outcome outcome = Run(log.string() + " --out " + (blocker / "out").string());
  INFO(outcome.output);
  CHECK(outcome.exit_code != 0);
  CHECK(outcome.output.find((blocker / "out").string()) != std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
