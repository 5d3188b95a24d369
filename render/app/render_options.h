#ifndef MRSLAM_RENDER_APP_RENDER_OPTIONS_H_
#define MRSLAM_RENDER_APP_RENDER_OPTIONS_H_

#include <string>

#include "common/options_section.h"

namespace mrslam::render {

struct RenderProcessOptions {
  std::string out_dir;          // --out only: snapshots/, final.png and the video go here
  double every_s = 10.0;        // sim s between snapshots (key `every`)
  bool video = false;           // also record a video of the run (key `video`)
  double video_period_s = 1.0;  // sim s between video frames (key `video_period`)
  double video_fps = 10.0;      // the video's playback rate (key `video_fps`)
  int width_px = 1024;          // image width in pixels, 64 to 8192 (key `width`)
};

// The scenario's `render:` section over the defaults: every, width, video, video_period,
// video_fps. Throws InputError naming the file and key on a bad value or an unknown key.
RenderProcessOptions ReadRenderOptions(Section& section);

}  // namespace mrslam::render

#endif  // MRSLAM_RENDER_APP_RENDER_OPTIONS_H_
