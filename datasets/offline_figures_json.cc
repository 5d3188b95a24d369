#include "datasets/offline_figures_json.h"

namespace mrslam {
namespace datasets {

nlohmann::json OfflineFiguresJson(const CarmenLog& log, const OfflineSlamFigures& f) {
  return {{"log", log.path},
          {"scans", f.scans},
          {"times_from_order", log.times_from_order},
          {"has_real_odometry", log.has_real_odometry},
          {"no_return_range_m", log.no_return_range},
          {"ate_rmse_m", f.ate.rmse},
          {"ate_max_m", f.ate.max},
          {"online_ate_rmse_m", f.online_ate.rmse},
          {"rpe_1m",
           {{"translation_m", f.rpe_1m.translation},
            {"rotation_rad", f.rpe_1m.rotation},
            {"pairs", f.rpe_1m.pairs}}},
          {"rpe_10m",
           {{"translation_m", f.rpe_10m.translation},
            {"translation_percent", f.rpe_10m_percent},
            {"rotation_rad", f.rpe_10m.rotation},
            {"pairs", f.rpe_10m.pairs}}},
          {"ms_per_scan", {{"median", f.ms_median}, {"p95", f.ms_p95}}},
          {"wall_agreement", f.wall_agreement},
          {"wall_agreement_aligned", f.wall_agreement_aligned},
          {"best_fit",
           {{"x_m", f.best_fit.x()}, {"y_m", f.best_fit.y()}, {"theta_rad", f.best_fit.angle()}}},
          {"loop_closures", f.loop_closures},
          {"map_updates", f.map_updates},
          {"rejected_matches", f.rejected}};
}

}  // namespace datasets
}  // namespace mrslam
