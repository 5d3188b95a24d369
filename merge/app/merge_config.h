#ifndef MRSLAM_MERGE_APP_MERGE_CONFIG_H_
#define MRSLAM_MERGE_APP_MERGE_CONFIG_H_

#include "common/options_section.h"
#include "merge/online_merger.h"

namespace mrslam::merge {

struct MergeProcessOptions {
  OnlineMergerOptions merger;
  // Sim seconds between two MAP_TRANSFORMS when nothing changed (key `transforms_period`).
  double transforms_period_s = 1.0;
};

// The scenario's `merge:` section over the defaults (OnlineMergerOptions, merge/online_merger.h):
//   method                paper, paper-first, paper-exact, akaze or orb
//   period                sim s between two runs of Algorithm 1 (OnlineMergerOptions::period_s)
//   transforms_period     sim s between two MAP_TRANSFORMS at the least
//   min_changed_cells, min_known_area_m2, revoke_after_failures, largest_overlap_first
//   hysteresis            {same_distance, same_angle_deg, confirmations_to_replace,
//                          improvement, confirmations_to_accept}
//   verification          {accept_similarity, consistency: {min_wall_agreement,
//                          drift_per_cell, max_wall_tolerance}}
//   fusion                {occupied_log_odds, free_log_odds}
// Throws InputError naming the file and key on a bad value or an unknown key (a typo).
MergeProcessOptions ReadMergeOptions(Section& section);

}  // namespace mrslam::merge

#endif  // MRSLAM_MERGE_APP_MERGE_CONFIG_H_
