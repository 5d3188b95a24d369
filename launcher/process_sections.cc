#include "launcher/process_sections.h"

#include "common/options_section.h"
#include "decide/app/decide_config.h"
#include "merge/app/merge_config.h"
#include "nav/app/nav_config.h"
#include "slam/app/slam_config.h"
#ifdef MRSLAM_HAVE_RENDER_OPTIONS
#include "render/app/render_options.h"
#endif

namespace mrslam::launcher {

void CheckProcessSections(const sim::Scenario& scenario) {
  Section slam(scenario.path, "slam", scenario.slam);
  slam::ReadSlamProcessOptions(slam);
  Section merge(scenario.path, "merge", scenario.merge);
  merge::ReadMergeOptions(merge);
  Section nav(scenario.path, "nav", scenario.nav);
  nav::ReadNavOptions(nav);
  Section decide(scenario.path, "decide", scenario.decide);
  decide::ReadDecideOptions(decide);
#ifdef MRSLAM_HAVE_RENDER_OPTIONS
  Section render(scenario.path, "render", scenario.render);
  render::ReadRenderOptions(render);
#endif
}

}  // namespace mrslam::launcher
