#ifndef MRSLAM_DATASETS_OFFLINE_FIGURES_JSON_H_
#define MRSLAM_DATASETS_OFFLINE_FIGURES_JSON_H_

#include <nlohmann/json.hpp>

#include "datasets/carmen_log.h"
#include "datasets/offline_slam.h"

namespace mrslam {
namespace datasets {

// One offline run's figures as the JSON that `mrslam slam --json` prints and
// `mrslam-bench-slam --logs` lists, so that the two always agree on names and units.
nlohmann::json OfflineFiguresJson(const CarmenLog& log, const OfflineSlamFigures& figures);

}  // namespace datasets
}  // namespace mrslam

#endif  // MRSLAM_DATASETS_OFFLINE_FIGURES_JSON_H_
