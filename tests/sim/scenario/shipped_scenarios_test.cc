// Every scenario shipped in scenarios/ loads and validates: a broken file there would only
// show when someone runs it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "common/errors.h"
#include "sim/scenario/scenario.h"

namespace mrslam::sim {
namespace {

TEST_CASE("scenario: every shipped scenario loads") {
  const std::filesystem::path dir = std::filesystem::path(MRSLAM_SOURCE_DIR) / "scenarios";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    Scenario scenario;
    try {
      scenario = LoadScenario(entry.path().string());
    } catch (const InputError& e) {
      // A log scenario (real_*.yaml) needs the data directory, which is not in the repository.
      const std::string message = e.what();
      const bool needs_data = message.find(".log'") != std::string::npos &&
                              !std::filesystem::exists(DataDirectory() + "/logs");
      if (needs_data) {
        ++loaded;
        continue;
      }
      FAIL(message);
    }
    CHECK_FALSE(scenario.name.empty());
    CHECK_FALSE(scenario.robots.empty());
    ++loaded;
  }
  CHECK(loaded >= 11);
}

}  // namespace
}  // namespace mrslam::sim
