#include "slam/slam_options_reader.h"

#include <string>

namespace mrslam {
namespace slam {
namespace {

constexpr double kHuge = 1e12;

void ReadLogOdds(Section s, LogOddsOptions* o) {
  s.OptionalNumberIn("hit_probability", &o->hit_probability, 0.5 + 1e-9, 1.0 - 1e-9, "");
  s.OptionalNumberIn("miss_probability", &o->miss_probability, 1e-9, 0.5 - 1e-9, "");
  s.OptionalNumberIn("min_log_odds", &o->min_log_odds, -kHuge, -1e-9, "");
  s.OptionalNumberIn("max_log_odds", &o->max_log_odds, 1e-9, kHuge, "");
  s.OptionalSwitch("match_on_log_odds", &o->match_on_log_odds);
  s.OptionalSwitch("match_blur", &o->match_blur);
  s.OptionalNumberIn("occupied_log_odds", &o->occupied_log_odds, -kHuge, kHuge, "");
  s.RejectUnknownKeys();
}

void ReadMap(Section s, MultiResolutionMapOptions* o) {
  s.OptionalPositive("resolution", &o->resolution, "m");
  s.OptionalCount("num_levels", &o->num_levels, 3, 8);
  ReadLogOdds(s.Nested("log_odds"), &o->log_odds);
  s.OptionalNonNegative("growth_margin_m", &o->growth_margin_m, "m");
  s.RejectUnknownKeys();
}

void ReadScanMatcher(Section s, ScanMatcherOptions* o) {
  s.OptionalCount("coarse_iterations", &o->coarse_iterations, 0);
  s.OptionalCount("finest_iterations", &o->finest_iterations, 1);
  s.OptionalNonNegative("translation_prior_weight", &o->translation_prior_weight, "per m^2");
  s.OptionalNonNegative("rotation_prior_weight", &o->rotation_prior_weight, "per rad^2");
  s.OptionalNonNegative("range_weight_scale", &o->range_weight_scale, "per m");
  s.OptionalNonNegative("min_translation_step", &o->min_translation_step, "m");
  s.OptionalNonNegative("min_angle_step", &o->min_angle_step, "rad");
  s.OptionalNonNegative("min_translation_stddev", &o->min_translation_stddev, "m");
  s.OptionalNonNegative("min_angle_stddev", &o->min_angle_stddev, "rad");
  s.RejectUnknownKeys();
}

void ReadLineSmoother(Section s, ScanLineSmootherOptions* o) {
  s.OptionalSwitch("enabled", &o->enabled);
  s.OptionalNonNegative("range_noise_constant", &o->range_noise_constant, "m");
  s.OptionalNonNegative("range_noise_fraction", &o->range_noise_fraction, "");
  s.OptionalPositive("max_point_gap", &o->max_point_gap, "m");
  s.OptionalPositive("split_max_z", &o->split_max_z, "standard deviations");
  s.OptionalPositive("split_max_chi2", &o->split_max_chi2, "");
  s.OptionalPositive("split_max_window", &o->split_max_window, "");
  s.OptionalCount("end_guard", &o->end_guard, 0);
  s.OptionalCount("min_points", &o->min_points, 2);
  s.OptionalNonNegative("min_length", &o->min_length, "m");
  s.OptionalNumberIn("min_incidence_cos", &o->min_incidence_cos, 0.0, 1.0, "");
  s.OptionalCount("fit_iterations", &o->fit_iterations, 1);
  s.RejectUnknownKeys();
}

// Correlative search and acceptance limits: the counts and steps LoopCloser refuses at 0.
void ReadLoopClosureMap(Section s, LoopClosureOptions* o) {
  s.OptionalSwitch("enabled", &o->enabled);
  s.OptionalCount("every_n_nodes", &o->every_n_nodes, 1);
  s.OptionalCount("min_node_gap", &o->min_node_gap, 1);
  s.OptionalNonNegative("search_radius", &o->search_radius, "m");
  s.OptionalCount("submap_half_width", &o->submap_half_width, 0);
  s.OptionalNonNegative("linear_window", &o->linear_window, "m");
  s.OptionalNonNegative("angular_window", &o->angular_window, "rad");
  s.OptionalNonNegative("linear_growth_per_metre", &o->linear_growth_per_metre, "m per m");
  s.OptionalNonNegative("angular_growth_per_metre", &o->angular_growth_per_metre, "rad per m");
  s.OptionalNonNegative("max_linear_window", &o->max_linear_window, "m");
  s.OptionalNonNegative("max_angular_window", &o->max_angular_window, "rad");
  s.OptionalPositive("angular_step", &o->angular_step, "rad");
  s.OptionalCount("search_level", &o->search_level, 0, 7);
  s.OptionalCount("max_search_points", &o->max_search_points, 1);
  s.OptionalNumberIn("min_score", &o->min_score, 0.0, 1.0, "");
  s.OptionalNumberIn("min_inside_fraction", &o->min_inside_fraction, 0.0, 1.0, "");
  s.OptionalPositive("max_translation_stddev", &o->max_translation_stddev, "m");
  s.OptionalPositive("max_angle_stddev", &o->max_angle_stddev, "rad");
  s.OptionalNonNegative("ambiguity_distance", &o->ambiguity_distance, "m");
  s.OptionalPositive("min_ambiguity_ratio", &o->min_ambiguity_ratio, "");
  s.OptionalPositive("information_scale", &o->information_scale, "");
  s.RejectUnknownKeys();
}

// `loop_closure:` is a mapping of LoopClosureOptions, or true / false for its `enabled`.
void ReadLoopClosure(Section* parent, LoopClosureOptions* o) {
  const YAML::Node node = parent->Raw("loop_closure");
  if (node && node.IsScalar()) {
    parent->Optional("loop_closure", &o->enabled, "true or false, or a mapping");
    return;
  }
  if (node && !node.IsMap()) {
    parent->Fail(parent->Key("loop_closure"), "true or false, or a mapping");
  }
  ReadLoopClosureMap(parent->Nested("loop_closure"), o);
}

void ReadScanToScanMatcher(Section s, ScanToScanMatcherOptions* o) {
  s.OptionalPositive("normal_radius", &o->normal_radius, "m");
  s.OptionalPositive("normal_max_step", &o->normal_max_step, "m");
  s.OptionalCount("normal_max_beams", &o->normal_max_beams, 1);
  s.OptionalCount("min_normal_points", &o->min_normal_points, 2);
  s.OptionalNonNegative("min_line_length", &o->min_line_length, "m");
  s.OptionalNonNegative("line_thickness_constant", &o->line_thickness_constant, "m");
  s.OptionalNonNegative("line_thickness_noise", &o->line_thickness_noise, "");
  s.OptionalPositive("initial_correspondence_distance", &o->initial_correspondence_distance, "m");
  s.OptionalPositive("final_correspondence_distance", &o->final_correspondence_distance, "m");
  s.OptionalNumberIn("max_normal_angle", &o->max_normal_angle, 0.0, 3.1416, "rad");
  s.OptionalCount("max_iterations", &o->max_iterations, 1);
  s.OptionalNonNegative("min_translation_step", &o->min_translation_step, "m");
  s.OptionalNonNegative("min_angle_step", &o->min_angle_step, "rad");
  s.OptionalSwitch("fit_returns_to_lines", &o->fit_returns_to_lines);
  s.OptionalNonNegative("range_noise_constant", &o->range_noise_constant, "m");
  s.OptionalNonNegative("range_noise_fraction", &o->range_noise_fraction, "");
  s.OptionalPositive("huber_scale", &o->huber_scale, "");
  s.OptionalNumberIn("min_overlap", &o->min_overlap, 0.0, 1.0, "");
  s.OptionalCount("min_correspondences", &o->min_correspondences, 1);
  s.OptionalNonNegative("max_correction_distance", &o->max_correction_distance, "m");
  s.OptionalNonNegative("max_correction_angle", &o->max_correction_angle, "rad");
  s.RejectUnknownKeys();
}

void ReadLocalConstraints(Section s, LocalConstraintOptions* o) {
  s.OptionalSwitch("enabled", &o->enabled);
  s.OptionalNonNegative("search_radius", &o->search_radius, "m");
  s.OptionalCount("min_node_gap", &o->min_node_gap, 1);
  s.OptionalCount("max_per_node", &o->max_per_node, 0);
  s.OptionalPositive("information_scale", &o->information_scale, "");
  ReadScanToScanMatcher(s.Nested("matcher"), &o->matcher);
  s.RejectUnknownKeys();
}

void ReadLineLandmarks(Section s, LineLandmarkOptions* o) {
  s.OptionalSwitch("enabled", &o->enabled);
  s.OptionalNonNegative("min_length", &o->min_length, "m");
  s.OptionalCount("min_points", &o->min_points, 2);
  s.OptionalNonNegative("max_angle", &o->max_angle, "rad");
  s.OptionalNonNegative("max_offset", &o->max_offset, "m");
  s.OptionalNonNegative("max_gap", &o->max_gap, "m");
  s.OptionalPositive("information_scale", &o->information_scale, "");
  s.OptionalNonNegative("min_angle_stddev", &o->min_angle_stddev, "rad");
  s.OptionalNonNegative("min_offset_stddev", &o->min_offset_stddev, "m");
  s.RejectUnknownKeys();
}

void ReadPoseGraph(Section s, PoseGraphOptions* o) {
  s.OptionalCount("max_iterations", &o->max_iterations, 1);
  s.OptionalNonNegative("min_translation_step", &o->min_translation_step, "m");
  s.OptionalNonNegative("min_angle_step", &o->min_angle_step, "rad");
  s.OptionalPositive("robust_scale", &o->robust_scale, "");
  s.OptionalSwitch("line_weights_per_iteration", &o->line_weights_per_iteration);
  s.RejectUnknownKeys();
}

// The front end: what a scan must show to be matched and inserted, and the motion prior.
void ReadFrontEnd(Section* s, SlamOptions* o) {
  s->OptionalPositive("map_update_distance", &o->map_update_distance, "m");
  s->OptionalPositive("map_update_angle", &o->map_update_angle, "rad");
  s->OptionalNonNegative("no_return_clear_distance", &o->no_return_clear_distance, "m");
  s->OptionalNonNegative("miss_margin_constant", &o->miss_margin_constant, "m");
  s->OptionalNonNegative("miss_margin_fraction", &o->miss_margin_fraction, "");
  s->OptionalPositive("max_insert_range", &o->max_insert_range, "m");
  s->OptionalNonNegative("max_foreground_cluster_width", &o->max_foreground_cluster_width, "m");
  s->OptionalNonNegative("foreground_cluster_jump", &o->foreground_cluster_jump, "m");
  s->OptionalCount("min_valid_returns", &o->min_valid_returns, 1);
  s->OptionalPositive("max_correction_distance", &o->max_correction_distance, "m");
  s->OptionalPositive("max_correction_angle", &o->max_correction_angle, "rad");
  s->OptionalNonNegative("odometry_translation_fraction", &o->odometry_translation_fraction, "");
  s->OptionalNonNegative("odometry_rotation_fraction", &o->odometry_rotation_fraction, "");
  s->OptionalPositive("odometry_min_translation_stddev", &o->odometry_min_translation_stddev, "m");
  s->OptionalPositive("odometry_min_rotation_stddev", &o->odometry_min_rotation_stddev, "rad");
  s->OptionalPositive("scan_residual_variance", &o->scan_residual_variance, "");
  s->OptionalSwitch("calibrate_odometry", &o->calibrate_odometry);
  s->OptionalPositive("calibration_prior_m", &o->calibration_prior_m, "m");
  s->OptionalPositive("calibration_prior_rad", &o->calibration_prior_rad, "rad");
  s->OptionalNumberIn("calibration_max_scale", &o->calibration_max_scale, 1.0, kHuge, "");
  s->OptionalPositive("odometry_buffer_seconds", &o->odometry_buffer_seconds, "s");
}

// The pose graph's sequential constraints and when the map is rebuilt from it.
void ReadBackEnd(Section* s, SlamOptions* o) {
  s->OptionalPositive("node_translation_stddev", &o->node_translation_stddev, "m");
  s->OptionalNonNegative("node_translation_fraction", &o->node_translation_fraction, "");
  s->OptionalPositive("node_rotation_stddev", &o->node_rotation_stddev, "rad");
  s->OptionalNonNegative("node_rotation_fraction", &o->node_rotation_fraction, "");
  s->OptionalNonNegative("node_rotation_per_metre", &o->node_rotation_per_metre, "rad per m");
  s->OptionalNonNegative("rebuild_min_translation", &o->rebuild_min_translation, "m");
  s->OptionalNonNegative("rebuild_min_angle", &o->rebuild_min_angle, "rad");
  s->OptionalCount("rebuild_min_node_interval", &o->rebuild_min_node_interval, 0);
  s->OptionalNonNegative("rebuild_urgent_translation", &o->rebuild_urgent_translation, "m");
  s->OptionalNonNegative("rebuild_urgent_angle", &o->rebuild_urgent_angle, "rad");
  s->OptionalCount("optimization_window_nodes", &o->optimization_window_nodes, 0);
  s->OptionalCount("full_optimization_interval", &o->full_optimization_interval, 1);
  s->OptionalSwitch("adapt_to_scan_spacing", &o->adapt_to_scan_spacing);
}

// A shorthand and the full key it stands for set the same option: one of them only.
void CheckNotBoth(Section* s, const std::string& shorthand, const std::string& nested,
                  const std::string& field) {
  const YAML::Node parent = s->Raw(nested);
  if (s->Has(shorthand) && parent && parent.IsMap() && parent[field]) {
    s->Fail(s->Key(shorthand),
            "either '" + shorthand + "' or '" + nested + "." + field + "', not both");
  }
}

void ReadShorthands(Section* s, SlamOptions* o) {
  CheckNotBoth(s, "resolution", "map", "resolution");
  CheckNotBoth(s, "line_smoothing", "line_smoother", "enabled");
  CheckNotBoth(s, "wall_landmarks", "line_landmarks", "enabled");
  if (s->Has("update_distance") && s->Has("map_update_distance")) {
    s->Fail(s->Key("update_distance"), "either 'update_distance' or 'map_update_distance'");
  }
  if (s->Has("update_angle") && s->Has("map_update_angle")) {
    s->Fail(s->Key("update_angle"), "either 'update_angle' or 'map_update_angle'");
  }
  s->OptionalPositive("resolution", &o->map.resolution, "m");
  s->OptionalPositive("update_distance", &o->map_update_distance, "m");
  s->OptionalPositive("update_angle", &o->map_update_angle, "rad");
  s->OptionalSwitch("line_smoothing", &o->line_smoother.enabled);
  s->OptionalSwitch("wall_landmarks", &o->line_landmarks.enabled);
}

}  // namespace

SlamOptions ReadSlamOptions(Section& section) {
  SlamOptions options;
  ReadMap(section.Nested("map"), &options.map);
  ReadScanMatcher(section.Nested("matcher"), &options.matcher);
  ReadFrontEnd(&section, &options);
  ReadLineSmoother(section.Nested("line_smoother"), &options.line_smoother);
  ReadLoopClosure(&section, &options.loop_closure);
  ReadLocalConstraints(section.Nested("local_constraints"), &options.local_constraints);
  ReadLineLandmarks(section.Nested("line_landmarks"), &options.line_landmarks);
  ReadPoseGraph(section.Nested("pose_graph"), &options.pose_graph);
  ReadBackEnd(&section, &options);
  ReadShorthands(&section, &options);
  section.RejectUnknownKeys();
  return options;
}

}  // namespace slam
}  // namespace mrslam
