#include "slam/app/slam_config.h"

#include "slam/slam_options_reader.h"

namespace mrslam {
namespace slam {

SlamProcessOptions ReadSlamProcessOptions(Section& section) {
  SlamProcessOptions options;
  section.OptionalPositive("map_period", &options.map_period_s, "s");
  options.slam = ReadSlamOptions(section);
  return options;
}

}  // namespace slam
}  // namespace mrslam
