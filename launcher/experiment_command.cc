#include "launcher/experiment_command.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "common/errors.h"
#include "launcher/plot_axes.h"
#include "sim/scenario/scenario.h"

namespace mrslam::launcher {
namespace {

namespace fs = std::filesystem;

struct Job {
  std::string policy;
  std::vector<std::string> team;
  uint64_t seed = 0;
  std::string scenario_file;
  std::string out_dir;
};

// A copy of the scenario with only the team's robots, the floor plan made absolute. Throws
// std::runtime_error naming the file when it cannot be written.
std::string WriteSubsetScenario(const std::string& source, const std::vector<std::string>& team,
                                const std::string& dir) {
  YAML::Node root = YAML::LoadFile(source);
  YAML::Node subset(YAML::NodeType::Sequence);
  for (const auto& robot : root["robots"]) {
    const std::string name = robot["name"].as<std::string>();
    if (std::find(team.begin(), team.end(), name) != team.end()) subset.push_back(robot);
  }
  root["robots"] = subset;
  const fs::path image = root["floor_plan"]["image"].as<std::string>();
  if (image.is_relative()) {
    root["floor_plan"]["image"] = fs::absolute(fs::path(source).parent_path() / image).string();
  }
  const std::string path = dir + "/scenario.yaml";
  std::ofstream out(path);
  out << root << "\n";
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
  return path;
}

std::string Fixed(double value, int precision) {
  if (value < 0) return "–";
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

std::string SignedFixed(double value, int precision) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

// Bars of the mean exploration time per row, coloured by policy, on a time axis with ticks,
// the value over each bar, the team under it and a legend of the policies.
bool WriteBarPlot(const std::vector<ExperimentRow>& rows, const std::string& path) {
  const int slot = 110, width = 260 + slot * static_cast<int>(rows.size()), height = 440;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  PlotFrame frame;
  frame.area = cv::Rect(80, 50, slot * static_cast<int>(rows.size()) + 20, height - 50 - 90);
  frame.x_max = frame.area.width;
  frame.numeric_x = false;
  for (const auto& r : rows) frame.y_max = std::max(frame.y_max, r.mean_time_s * 1.1);
  DrawAxes(&image, frame, "", "mean exploration time (s)");
  const cv::Scalar colours[] = {{180, 110, 40}, {40, 140, 220}, {60, 170, 60}};
  std::map<std::string, int> policy_index;
  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto [it, added] = policy_index.emplace(r.policy, policy_index.size());
    const cv::Scalar colour = colours[it->second % 3];
    if (added) legend.push_back({"policy " + r.policy, colour, 1, true});
    const int x = 25 + slot * static_cast<int>(i);
    const cv::Point top = frame.ToPixel(x, std::max(0.0, r.mean_time_s));
    cv::rectangle(image, top, frame.ToPixel(x + 60, 0), colour, cv::FILLED);
    PutPlotText(&image, Fixed(r.mean_time_s, 0) + " s", top + cv::Point(0, -6));
    const cv::Point below = frame.ToPixel(x, 0);
    PutPlotText(&image, r.team, below + cv::Point(0, 20), 0.4);
    PutPlotText(&image, std::to_string(r.finished) + "/" + std::to_string(r.runs) + " done",
                below + cv::Point(0, 40), 0.4, cv::Scalar(90, 90, 90));
  }
  PutPlotText(&image, "team (runs finished / runs)",
              cv::Point(frame.area.x, frame.area.y + frame.area.height + 70), 0.5);
  DrawLegend(&image, cv::Point(frame.area.x + frame.area.width + 15, frame.area.y), legend);
  return cv::imwrite(path, image);
}

// A number of the table, null where no run had it (the table's -1).
nlohmann::json OrNull(double value) { return value < 0 ? nlohmann::json() : nlohmann::json(value); }

// `mrslam experiment --json`: the table's rows, field by field as in table.csv.
nlohmann::json ExperimentJson(const std::vector<ExperimentRow>& rows, const std::string& out,
                              size_t runs, int failures) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : rows) {
    list.push_back(
        {{"policy", r.policy},
         {"team", r.team},
         {"robots", r.robots},
         {"runs", r.runs},
         {"finished", r.finished},
         {"mean_time_s", r.mean_time_s},
         {"reduction_pct",
          std::isnan(r.reduction_pct) ? nlohmann::json() : nlohmann::json(r.reduction_pct)},
         {"mean_t90_s", OrNull(r.mean_t90_s)},
         {"mean_error_cm", OrNull(r.mean_error_cm)},
         {"median_merge_ms", OrNull(r.median_merge_ms)},
         {"coverage_min", r.coverage_min},
         {"mean_distance_m", r.mean_distance_m}});
  }
  return {{"out", out},
          {"runs", runs},
          {"failed_runs", failures},
          {"rows", list},
          {"table", out + "/table.md"},
          {"plot", out + "/plot.png"}};
}

// A report's number, or nothing when the field is missing or not a number (a report of a
// run that ended early has nulls).
std::optional<double> Number(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

std::vector<std::string> SplitTeam(const std::string& spec) {
  std::vector<std::string> names;
  std::string name;
  std::istringstream in(spec);
  while (std::getline(in, name, '+')) names.push_back(name);
  return names;
}

}  // namespace

std::string TeamLabel(const std::vector<std::string>& team) {
  std::string label;
  for (const auto& name : team) label += (label.empty() ? "" : "+") + name;
  return label;
}

std::vector<std::vector<std::string>> ResolveTeams(const std::vector<std::string>& robot_names,
                                                   const std::vector<int>& counts,
                                                   const std::vector<std::string>& team_specs) {
  const int n = static_cast<int>(robot_names.size());
  std::vector<std::vector<std::string>> teams;
  const auto add = [&teams](std::vector<std::string> team) {
    if (std::find(teams.begin(), teams.end(), team) == teams.end()) teams.push_back(team);
  };
  for (const int count : counts) {
    if (count < 1 || count > n) {
      throw InputError("--robots " + std::to_string(count) + ": the scenario has " +
                       std::to_string(n) + " robots");
    }
    add({robot_names.begin(), robot_names.begin() + count});
  }
  for (const auto& spec : team_specs) {
    if (spec == "all") {
      if (n > 12) throw InputError("--teams all: " + std::to_string(n) + " robots is too many");
      // By size, then in scenario order: singles, pairs, ..., the whole team.
      for (int size = 1; size <= n; ++size) {
        for (unsigned mask = 1; mask < (1u << n); ++mask) {
          if (__builtin_popcount(mask) != size) continue;
          std::vector<std::string> team;
          for (int i = 0; i < n; ++i) {
            if (mask & (1u << i)) team.push_back(robot_names[i]);
          }
          add(team);
        }
      }
      continue;
    }
    const std::vector<std::string> names = SplitTeam(spec);
    if (names.empty() || std::count(names.begin(), names.end(), std::string()) > 0) {
      throw InputError("--teams '" + spec + "': a team is robot names joined by '+'");
    }
    std::vector<std::string> team;
    for (const auto& robot : robot_names) {
      if (std::count(names.begin(), names.end(), robot) > 1) {
        throw InputError("--teams " + spec + ": " + robot + " is named twice");
      }
      if (std::find(names.begin(), names.end(), robot) != names.end()) team.push_back(robot);
    }
    for (const auto& name : names) {
      if (std::find(robot_names.begin(), robot_names.end(), name) == robot_names.end()) {
        throw InputError("--teams " + spec + ": the scenario has no robot '" + name + "'");
      }
    }
    add(team);
  }
  return teams;
}

namespace {

// Keyed by policy, team size and team, so that rows come singles first, then pairs.
using RunGroups =
    std::map<std::tuple<std::string, int, std::string>, std::vector<const nlohmann::json*>>;

RunGroups GroupReports(const std::vector<nlohmann::json>& reports) {
  RunGroups groups;
  for (const auto& r : reports) {
    std::vector<std::string> team;
    for (const auto& robot : r.value("robots", nlohmann::json::array())) {
      team.push_back(robot.is_object() ? robot.value("name", "?") : "?");
    }
    groups[{r.value("policy", "paper"), static_cast<int>(team.size()), TeamLabel(team)}].push_back(
        &r);
  }
  return groups;
}

// One row from the reports of one policy and team; reduction_pct is left to AddReductions.
ExperimentRow SummariseRuns(const RunGroups::key_type& key,
                            const std::vector<const nlohmann::json*>& runs) {
  ExperimentRow row;
  row.policy = std::get<0>(key);
  row.robots = std::get<1>(key);
  row.team = std::get<2>(key);
  row.runs = static_cast<int>(runs.size());
  row.coverage_min = 1.0;
  double time_sum = 0, t90_sum = 0, error_sum = 0, distance_sum = 0;
  int t90_n = 0, error_n = 0;
  std::vector<double> merge_ms;
  for (const nlohmann::json* r : runs) {
    const bool finished = r->value("finished", false);
    row.finished += finished ? 1 : 0;
    time_sum += Number(*r, finished ? "exploration_time_s" : "sim_time_s").value_or(0.0);
    if (const auto t90 = Number(*r, "t90_s")) {
      t90_sum += *t90;
      ++t90_n;
    }
    if (const auto error = Number(*r, "reconstruction_error_m")) {
      error_sum += *error * 100.0;
      ++error_n;
    }
    row.coverage_min = std::min(row.coverage_min, Number(*r, "coverage").value_or(0.0));
    for (const auto& robot : r->value("robots", nlohmann::json::array())) {
      if (robot.is_object()) distance_sum += Number(robot, "distance_m").value_or(0.0);
    }
    const auto merge = r->find("merge");
    if (merge != r->end() && merge->is_object()) {
      if (const auto ms = Number(*merge, "median_ms")) merge_ms.push_back(*ms);
    }
  }
  row.mean_time_s = time_sum / row.runs;
  row.mean_t90_s = t90_n > 0 ? t90_sum / t90_n : -1.0;
  row.mean_error_cm = error_n > 0 ? error_sum / error_n : -1.0;
  row.mean_distance_m = distance_sum / row.runs;
  if (!merge_ms.empty()) {
    std::sort(merge_ms.begin(), merge_ms.end());
    row.median_merge_ms = merge_ms[merge_ms.size() / 2];
  }
  return row;
}

// Each team's time against its members' own single-robot times (same policy).
void AddReductions(const std::map<std::pair<std::string, std::string>, double>& single_robot_time,
                   std::vector<ExperimentRow>* rows) {
  for (auto& row : *rows) {
    row.reduction_pct = std::numeric_limits<double>::quiet_NaN();
    if (row.robots < 2) continue;
    double baseline_sum = 0.0;
    int baseline_n = 0;
    for (const auto& name : SplitTeam(row.team)) {
      const auto it = single_robot_time.find({row.policy, name});
      if (it == single_robot_time.end() || it->second <= 0) continue;
      baseline_sum += it->second;
      ++baseline_n;
    }
    if (baseline_n > 0)
      row.reduction_pct = 100.0 * (1.0 - row.mean_time_s * baseline_n / baseline_sum);
  }
}

}  // namespace

std::vector<ExperimentRow> SummariseExperiment(const std::vector<nlohmann::json>& reports) {
  std::vector<ExperimentRow> rows;
  std::map<std::pair<std::string, std::string>, double> single_robot_time;  // policy, robot
  for (const auto& [key, runs] : GroupReports(reports)) {
    rows.push_back(SummariseRuns(key, runs));
    const ExperimentRow& row = rows.back();
    if (row.robots == 1) single_robot_time[{row.policy, row.team}] = row.mean_time_s;
  }
  AddReductions(single_robot_time, &rows);
  return rows;
}

void AddExperimentOptions(CLI::App* command, ExperimentArgs* args) {
  command->add_option("scenario", args->scenario_path, "Scenario YAML file")->required();
  command
      ->add_option("--robots", args->robot_counts,
                   "Robot counts (the scenario's first N; default 1,2,3 without --teams)")
      ->delimiter(',');
  command
      ->add_option("--teams", args->teams,
                   "Teams by name, e.g. Jade,Luna,Jade+Luna; 'all' = every robot alone, every "
                   "pair, ..., all of them")
      ->delimiter(',');
  command->add_option("--trials", args->trials, "Seeds per combination")
      ->check(CLI::PositiveNumber);
  command->add_option("--policy", args->policies, "Policies: paper, nearest, utility")
      ->delimiter(',')
      ->check(CLI::IsMember({"paper", "nearest", "utility"}));
  command->add_option("--jobs", args->jobs, "Runs at once")->check(CLI::PositiveNumber);
  command->add_option("--out", args->out_dir, "Output folder (default runs/experiment_<name>)");
  command->add_option("--time-limit", args->time_limit, "Override the time limit (sim s)");
  command->add_flag("--json", args->json,
                    "Print the table as one JSON object on stdout (progress goes to stderr)");
}

namespace {

// The scenario and the teams to run; a non-zero exit code when either is bad input.
int LoadExperiment(const ExperimentArgs& args, sim::Scenario* scenario,
                   std::vector<std::vector<std::string>>* teams) {
  try {
    *scenario = sim::LoadScenario(args.scenario_path);
  } catch (const InputError& e) {
    std::cerr << "mrslam experiment: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<std::string> robot_names;
  for (const auto& robot : scenario->robots) robot_names.push_back(robot.name);
  try {
    const bool default_counts = args.robot_counts.empty() && args.teams.empty();
    *teams = ResolveTeams(
        robot_names, default_counts ? std::vector<int>{1, 2, 3} : args.robot_counts, args.teams);
  } catch (const InputError& e) {
    std::cerr << "mrslam experiment: " << args.scenario_path << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}

// Every policy x team x trial, each team with its own copy of the scenario in its folder.
// Throws when a folder or a copy cannot be written.
std::vector<Job> ListJobs(const ExperimentArgs& args, const sim::Scenario& scenario,
                          const std::vector<std::vector<std::string>>& teams,
                          const std::string& out) {
  std::vector<Job> jobs;
  for (const auto& policy : args.policies) {
    for (const auto& team : teams) {
      const std::string dir = out + "/" + policy + "_" + TeamLabel(team);
      fs::create_directories(dir);
      const std::string file = WriteSubsetScenario(args.scenario_path, team, dir);
      for (int t = 0; t < args.trials; ++t) {
        const uint64_t seed = scenario.seed + t;
        jobs.push_back({policy, team, seed, file, dir + "/seed" + std::to_string(seed)});
      }
    }
  }
  return jobs;
}

// Starts `mrslam run` of a job, its stdout into OUT_DIR.log.
pid_t StartJob(const Job& job, const ExperimentArgs& args, const std::string& bin_dir) {
  std::vector<std::string> argv = {
      bin_dir + "/mrslam", "run",      job.scenario_file, "--quiet",
      "--without",         "render",   "--seed",          std::to_string(job.seed),
      "--policy",          job.policy, "--out",           job.out_dir};
  if (args.time_limit) {
    argv.push_back("--time-limit");
    argv.push_back(std::to_string(*args.time_limit));
  }
  // Everything the child needs is made before the fork: after it, only async-signal-safe
  // calls (the allocator's locks may be held by a thread of the parent's libraries).
  std::vector<char*> c_argv;
  for (auto& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  fs::create_directories(job.out_dir);
  const std::string log = job.out_dir + ".log";
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot write " + log + ": " + std::strerror(errno));
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(log_fd, STDOUT_FILENO);
    execv(c_argv[0], c_argv.data());
    _exit(127);
  }
  const int fork_error = errno;
  ::close(log_fd);
  if (pid < 0) throw std::runtime_error("fork: " + std::string(std::strerror(fork_error)));
  return pid;
}

// Runs the jobs, --jobs at a time, each its own `mrslam run` (its own port and run id), so
// that runs never meet. Returns how many failed (an exit code other than 0 or 1).
int RunJobs(const std::vector<Job>& jobs, const ExperimentArgs& args, const std::string& bin_dir,
            std::ostream& progress) {
  std::map<pid_t, const Job*> running;
  size_t next = 0;
  int failures = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < args.jobs) {
      const Job& job = jobs[next++];
      running[StartJob(job, args, bin_dir)] = &job;
    }
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    const Job* job = running[done];
    running.erase(done);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0 && code != 1) ++failures;
    progress << "  " << job->policy << ", " << TeamLabel(job->team) << ", seed " << job->seed
             << ": exit " << code << "\n"
             << std::flush;
  }
  return failures;
}

// The reports of the runs that wrote one.
std::vector<nlohmann::json> ReadReports(const std::vector<Job>& jobs) {
  std::vector<nlohmann::json> reports;
  for (const auto& job : jobs) {
    std::ifstream in(job.out_dir + "/report.json");
    if (!in) continue;
    nlohmann::json report;
    try {
      in >> report;
      reports.push_back(report);
    } catch (const nlohmann::json::exception& e) {
      std::cerr << "mrslam experiment: " << job.out_dir << "/report.json: " << e.what()
                << "; the run is left out of the table\n";
    }
  }
  return reports;
}

// Writes OUT/table.csv and returns the Markdown table (written to OUT/table.md). Throws
// std::runtime_error naming the file that cannot be written.
std::string WriteTables(const std::vector<ExperimentRow>& rows, const std::string& scenario_name,
                        const std::string& out) {
  std::ofstream csv(out + "/table.csv");
  csv << "policy,team,robots,runs,finished,mean_time_s,reduction_pct,t90_s,error_cm,merge_ms,"
         "coverage_min,distance_m\n";
  std::ostringstream md;
  md << "# Experiment: " << scenario_name << "\n\n"
     << "| policy | team | robots | runs | finished | mean time (s) | reduction | T90 (s) | "
        "reconstruction error (cm) | merge time (ms) | min coverage | distance (m) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    csv << r.policy << "," << r.team << "," << r.robots << "," << r.runs << "," << r.finished << ","
        << r.mean_time_s << ","
        << (std::isnan(r.reduction_pct) ? std::string() : std::to_string(r.reduction_pct)) << ","
        << r.mean_t90_s << "," << r.mean_error_cm << "," << r.median_merge_ms << ","
        << r.coverage_min << "," << r.mean_distance_m << "\n";
    md << "| " << r.policy << " | " << r.team << " | " << r.robots << " | " << r.runs << " | "
       << r.finished << " | " << Fixed(r.mean_time_s, 1) << " | "
       << (std::isnan(r.reduction_pct) ? std::string("–") : SignedFixed(r.reduction_pct, 1) + " %")
       << " | " << Fixed(r.mean_t90_s, 1) << " | " << Fixed(r.mean_error_cm, 1) << " | "
       << Fixed(r.median_merge_ms, 1) << " | " << Fixed(r.coverage_min * 100.0, 1) << " % | "
       << Fixed(r.mean_distance_m, 1) << " |\n";
  }
  md << "\n![mean exploration time](plot.png)\n";
  if (!csv.flush()) throw std::runtime_error("cannot write " + out + "/table.csv");
  std::ofstream md_file(out + "/table.md");
  md_file << md.str();
  if (!md_file.flush()) throw std::runtime_error("cannot write " + out + "/table.md");
  return md.str();
}

}  // namespace

int RunExperimentCommand(const ExperimentArgs& args, const std::string& bin_dir) {
  sim::Scenario scenario;
  std::vector<std::vector<std::string>> teams;
  if (const int code = LoadExperiment(args, &scenario, &teams); code != 0) return code;
  const std::string out = args.out_dir.empty() ? "runs/experiment_" + scenario.name : args.out_dir;
  std::vector<Job> jobs;
  try {
    jobs = ListJobs(args, scenario, teams, out);
  } catch (const std::exception& e) {
    std::cerr << "mrslam experiment: " << e.what() << "\n";
    return 1;
  }
  std::ostream& progress = args.json ? std::cerr : std::cout;
  progress << "mrslam experiment: " << jobs.size() << " runs, " << args.jobs << " at a time, in "
           << out << "\n";
  int failures = 0;
  try {
    failures = RunJobs(jobs, args, bin_dir, progress);
  } catch (const std::exception& e) {
    // A job's folder or log that cannot be made: no run of it can be recorded.
    std::cerr << "mrslam experiment: " << e.what() << "\n";
    return 4;
  }
  const std::vector<ExperimentRow> rows = SummariseExperiment(ReadReports(jobs));
  std::string md;
  try {
    md = WriteTables(rows, scenario.name, out);
  } catch (const std::exception& e) {
    std::cerr << "mrslam experiment: " << e.what() << "\n";
    return 1;
  }
  if (!WriteBarPlot(rows, out + "/plot.png")) {
    std::cerr << "mrslam experiment: cannot write " << out << "/plot.png\n";
    return 1;
  }
  if (args.json) {
    std::cout << ExperimentJson(rows, out, jobs.size(), failures).dump() << "\n";
    return failures == 0 ? 0 : 1;
  }
  std::cout << "\n"
            << md << "\nmrslam experiment: table in " << out << "/table.md, " << out
            << "/table.csv and " << out << "/plot.png\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace mrslam::launcher
