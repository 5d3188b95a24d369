#include "render/app/render_options.h"

#include <catch2/catch.hpp>
#include <string>

#include "tests/section_reader_test_util.h"

namespace mrslam::render {
namespace {

RenderProcessOptions Read(const std::string& yaml) {
  return testing::ReadSectionText("render", yaml, ReadRenderOptions);
}

std::string ErrorOf(const std::string& yaml) {
  return testing::SectionErrorText("render", yaml, ReadRenderOptions);
}

TEST_CASE("render options: an empty section gives the defaults") {
  const RenderProcessOptions read = Read("{}");
  const RenderProcessOptions defaults;
  CHECK(read.every_s == defaults.every_s);
  CHECK(read.video == defaults.video);
  CHECK(read.width_px == defaults.width_px);
}

TEST_CASE("render options: keys reach their fields") {
  const RenderProcessOptions o =
      Read("{every: 5, width: 640, video: true, video_period: 0.5, video_fps: 25}");
  CHECK(o.every_s == 5.0);
  CHECK(o.width_px == 640);
  CHECK(o.video);
  CHECK(o.video_period_s == 0.5);
  CHECK(o.video_fps == 25.0);
}

TEST_CASE("render options: a typo or a bad value names the file and key") {
  CHECK(ErrorOf("{evry: 5}").find("s.yaml: key 'render.evry'") != std::string::npos);
  CHECK(ErrorOf("{width: 20000}").find("s.yaml: key 'render.width'") != std::string::npos);
  CHECK(ErrorOf("{video: maybe}").find("s.yaml: key 'render.video'") != std::string::npos);
}

}  // namespace
}  // namespace mrslam::render
