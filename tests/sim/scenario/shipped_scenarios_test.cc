// Every scenario shipped in scenarios/ loads and validates: a broken file there would only
// show when someone runs it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "tests/data_dir.h"

namespace mrslam::sim {
namespace {

namespace fs = std::filesystem;

// The shipped scenarios whose robots play recorded logs (log_robots) or are simulated.
std::vector<fs::path> ShippedScenarios(bool log_robots) {
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(fs::path(MRSLAM_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if ((text.find("log: data:") != std::string::npos) == log_robots) paths.push_back(entry.path());
  }
  return paths;
}

void CheckLoads(const fs::path& path) {
  INFO(path.string());
  const Scenario scenario = LoadScenario(path.string());
  CHECK_FALSE(scenario.name.empty());
  CHECK_FALSE(scenario.robots.empty());
}

TEST_CASE("scenario: every shipped simulated scenario loads") {
  const std::vector<fs::path> paths = ShippedScenarios(false);
  for (const fs::path& path : paths) CheckLoads(path);
  CHECK_FALSE(paths.empty());
}

// A log scenario reads its logs from the data directory, which is not in the repository.
TEST_CASE("scenario: every shipped log scenario loads its logs") {
  if (testing::SkipWithoutData("logs")) return;
  const std::vector<fs::path> paths = ShippedScenarios(true);
  for (const fs::path& path : paths) CheckLoads(path);
  CHECK_FALSE(paths.empty());
}

// scenarios/real_plans: floor plans made from the data directory's real maps.
TEST_CASE("scenario: every floor plan made from a real map loads, its robots far apart") {
  if (testing::SkipWithoutData("maps")) return;
  int scenarios = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(MRSLAM_SOURCE_DIR) / "scenarios" / "real_plans")) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const Scenario scenario = LoadScenario(entry.path().string());
    ++scenarios;
    REQUIRE(scenario.robots.size() >= 3);
    for (size_t i = 0; i < scenario.robots.size(); ++i) {
      CHECK(scenario.robots[i].far_apart_start);
      for (size_t j = 0; j < i; ++j) {
        const double apart =
            (scenario.robots[i].start.translation() - scenario.robots[j].start.translation())
                .norm();
        CHECK(apart > 3.0);
      }
    }
  }
  CHECK(scenarios == 18);  // 9 maps, each speckled and despeckled
}

}  // namespace
}  // namespace mrslam::sim
