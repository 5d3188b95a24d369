#ifndef MRSLAM_LAUNCHER_EXPERIMENT_COMMAND_H_
#define MRSLAM_LAUNCHER_EXPERIMENT_COMMAND_H_

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mrslam::launcher {

struct ExperimentArgs {
  std::string scenario_path;
  // Robot counts: the scenario's first N robots. Empty with no `teams` means 1, 2, 3.
  std::vector<int> robot_counts;
  // Teams by name, "Jade+Luna"; "all" is every non-empty subset of the scenario's robots
  // (the paper's Tables 3 and 4: each robot alone, each pair, all three).
  std::vector<std::string> teams;
  int trials = 3;  // seeds seed, seed+1, ...
  std::vector<std::string> policies = {"paper"};
  int jobs = 1;
  std::string out_dir;
  std::optional<double> time_limit;
  bool json = false;  // the table as one JSON object on stdout; progress to stderr
};

void AddExperimentOptions(CLI::App* command, ExperimentArgs* args);
// `mrslam experiment`: every robot count x policy x trial as its own `mrslam run`, then a
// table like the paper's Tables 3, 4 and 6 (Markdown, CSV and a bar plot).
int RunExperimentCommand(const ExperimentArgs& args, const std::string& bin_dir);

// The teams an experiment runs, each a list of robot names in scenario order, no team twice:
// first the first-N teams of `counts`, then `team_specs` ("Jade+Luna", or "all"). Throws
// InputError naming the bad count, robot or team.
std::vector<std::vector<std::string>> ResolveTeams(const std::vector<std::string>& robot_names,
                                                   const std::vector<int>& counts,
                                                   const std::vector<std::string>& team_specs);
std::string TeamLabel(const std::vector<std::string>& team);  // "Jade+Luna"

// One row of the table: the runs of one team and policy.
struct ExperimentRow {
  std::string policy;
  std::string team;  // TeamLabel of the report's robots
  int robots = 0;
  int runs = 0;
  int finished = 0;
  double mean_time_s = 0.0;  // exploration time, or the time limit for unfinished runs
  // Against the mean of the team members' own single-robot means (same policy); members
  // without a single-robot row are left out. NaN when no member ran alone, and for teams
  // of one.
  double reduction_pct = 0.0;
  double mean_t90_s = -1.0;
  double mean_error_cm = -1.0;
  double median_merge_ms = -1.0;
  double coverage_min = 0.0;
  double mean_distance_m = 0.0;
};
// Builds the rows from the runs' reports (each with "policy" and the robots list).
std::vector<ExperimentRow> SummariseExperiment(const std::vector<nlohmann::json>& reports);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_EXPERIMENT_COMMAND_H_
