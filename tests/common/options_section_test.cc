#include "common/options_section.h"

#include <catch2/catch.hpp>
#include <functional>
#include <string>

namespace mrslam {
namespace {

std::string ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("options section: nested mappings are read under their dotted key") {
  Section s("s.yaml", "slam", YAML::Load("{map: {resolution: 0.1, levels: 4}}"));
  Section map = s.Nested("map");
  double resolution = 0.05;
  int levels = 3;
  map.OptionalPositive("resolution", &resolution, "m");
  map.OptionalCount("levels", &levels, 3, 8);
  map.RejectUnknownKeys();
  s.RejectUnknownKeys();
  CHECK(resolution == 0.1);
  CHECK(levels == 4);
}

TEST_CASE("options section: a missing nested mapping reads as empty") {
  Section s("s.yaml", "slam", YAML::Load("{}"));
  Section inner = s.Nested("map").Nested("log_odds");
  double hit = 0.9;
  inner.OptionalNumberIn("hit", &hit, 0.5, 1.0, "");
  inner.RejectUnknownKeys();
  CHECK(hit == 0.9);
}

TEST_CASE("options section: a typo or a bad value names the file and the dotted key") {
  const std::string typo = ErrorOf([] {
    Section s("s.yaml", "merge", YAML::Load("{hysteresis: {same_distanse: 1}}"));
    Section h = s.Nested("hysteresis");
    double same_distance = 0.25;
    h.OptionalNonNegative("same_distance", &same_distance, "m");
    h.RejectUnknownKeys();
  });
  CHECK(typo.find("s.yaml: key 'merge.hysteresis.same_distanse'") != std::string::npos);
  CHECK(typo.find("typo") != std::string::npos);
  const std::string range = ErrorOf([] {
    Section s("s.yaml", "nav", YAML::Load("{margin: -1}"));
    double margin = 0.1;
    s.OptionalPositive("margin", &margin, "m");
  });
  CHECK(range.find("s.yaml: key 'nav.margin': expected a number > 0") != std::string::npos);
  const std::string count = ErrorOf([] {
    Section s("s.yaml", "render", YAML::Load("{width: 10}"));
    int width = 1024;
    s.OptionalCount("width", &width, 64, 8192);
  });
  CHECK(count.find("'render.width': expected an integer in [64, 8192]") != std::string::npos);
  const std::string not_map =
      ErrorOf([] { Section("s.yaml", "slam", YAML::Load("[1, 2]")).Nested("map"); });
  CHECK(not_map.find("key 'slam': expected a mapping") != std::string::npos);
}

}  // namespace
}  // namespace mrslam
