#include "render/app/render_options.h"

namespace mrslam::render {

RenderProcessOptions ReadRenderOptions(Section& section) {
  RenderProcessOptions options;
  section.OptionalPositive("every", &options.every_s, "s");
  section.OptionalCount("width", &options.width_px, 64, 8192);
  section.OptionalSwitch("video", &options.video);
  section.OptionalPositive("video_period", &options.video_period_s, "s");
  section.OptionalPositive("video_fps", &options.video_fps, "frames per s");
  section.RejectUnknownKeys();
  return options;
}

}  // namespace mrslam::render
