// Reliability: whole runs on the small flat in which decide, or one robot's nav, is killed
// while the robots drive to their targets and is started again. The plan must survive: the
// restarted decide adopts the targets the robots follow, and a restarted nav gets the target
// decide holds for it. What the processes did is read from their logs (logs/decide.log,
// logs/nav_<ROBOT>.log), whose lines are documented in decide/README.md and nav/README.md.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "tests/e2e/run_scenario.h"

namespace {

using nlohmann::json;

// "nav: t=21.1 Jade operation: following (target 8)"
struct NavLine {
  double t = 0.0;
  std::string state;
  std::string detail;
  int64_t target = -1;
};

// "decide: t=19 Jade -> target 8 (4.825, 0.775) [new_target]"
struct TargetLine {
  double t = 0.0;
  std::string robot;
  int64_t target = -1;
  std::string branch;
  int process = 0;  // 0: the first decide, 1: the one started again
};

std::vector<NavLine> ReadNavLog(const std::string& out_dir, const std::string& robot) {
  std::ifstream in(out_dir + "/logs/nav_" + robot + ".log");
  const std::regex line_re("^nav: t=([-0-9.e+]+) " + robot +
                           " (\\w+): (.*) \\(target (-?\\d+)\\)$");
  std::vector<NavLine> lines;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (!std::regex_match(line, m, line_re)) continue;
    lines.push_back({std::stod(m[1]), m[2], m[3], std::stoll(m[4])});
  }
  return lines;
}

std::vector<TargetLine> ReadDecideLog(const std::string& out_dir) {
  std::ifstream in(out_dir + "/logs/decide.log");
  const std::regex line_re(
      "^decide: t=([-0-9.e+]+) (\\w+) -> target (-?\\d+) \\(.*\\) \\[(\\w+)\\]$");
  std::vector<TargetLine> lines;
  std::string line;
  std::smatch m;
  int starts = 0;
  while (std::getline(in, line)) {
    if (line.rfind("mrslam-decide: policy", 0) == 0) ++starts;
    if (!std::regex_match(line, m, line_re)) continue;
    lines.push_back({std::stod(m[1]), m[2], std::stoll(m[3]), m[4], starts - 1});
  }
  return lines;
}

// The target a robot's navigator was following at time t (its last status line before t), or
// -1 when it had none.
int64_t FollowedAt(const std::vector<NavLine>& nav, double t) {
  const NavLine* last = nullptr;
  for (const NavLine& l : nav) {
    if (l.t < t) last = &l;
  }
  if (last == nullptr || last->state == "stopped" || last->state == "failure") return -1;
  return last->target;
}

mrslam::e2e::ScenarioRun RunFinished(const std::string& scenario) {
  const mrslam::e2e::ScenarioRun run = mrslam::e2e::RunScenarioFile(scenario, "mrslam_restart_");
  INFO("log: " << run.log_path);
  CHECK(run.exit_code == 0);  // 0: the run finished by itself
  REQUIRE(run.report.is_object());
  CHECK(run.report["finished"] == true);
  REQUIRE(run.report["coverage"].is_number());
  CHECK(run.report["coverage"].get<double>() >= 0.95);
  return run;
}

TEST_CASE("decide restarted while the robots drive: no robot under way gets a new target") {
  const mrslam::e2e::ScenarioRun run = RunFinished("fault_decide_restart_busy.yaml");
  INFO("output: " << run.out_dir);
  std::vector<TargetLine> restarted;
  for (const TargetLine& l : ReadDecideLog(run.out_dir)) {
    if (l.process == 1) restarted.push_back(l);
  }
  REQUIRE_FALSE(restarted.empty());
  // The new decide's first round with orders; its statuses are those of the tick before.
  const double first_round = restarted.front().t;
  int under_way = 0;
  for (const std::string robot : {"Jade", "Luna"}) {
    INFO(robot << ", first round of the restarted decide at t=" << first_round);
    const std::vector<NavLine> nav = ReadNavLog(run.out_dir, robot);
    const int64_t followed = FollowedAt(nav, first_round - 0.05);
    if (followed < 0) continue;  // idle: a new target is what it needs
    ++under_way;
    for (const TargetLine& l : restarted) {
      if (l.robot != robot || l.t > first_round + 1e-6) continue;
      CHECK(l.target == followed);
      CHECK(l.branch == "adopted");
    }
    // Nor was it cancelled or sent elsewhere in that round: its navigator stays on the target.
    for (const NavLine& l : nav) {
      if (l.t < first_round - 0.05 || l.t > first_round + 0.25) continue;
      CHECK(l.target == followed);
      CHECK(l.detail != "cancelled");
    }
  }
  // The kill comes while both drive to their targets: at least one must still be under way
  // when the new decide takes over, or this run tested nothing.
  CHECK(under_way >= 1);
}

TEST_CASE("a robot's nav restarted mid-target gets the target decide holds for it again") {
  const mrslam::e2e::ScenarioRun run = RunFinished("fault_nav_restart.yaml");
  INFO("output: " << run.out_dir);
  for (const auto& f : run.report["faults"]) {
    CHECK_FALSE((f["kind"] == "robot_failed" && f["subject"] == "Jade"));
  }
  const std::vector<NavLine> nav = ReadNavLog(run.out_dir, "Jade");
  // The restarted navigator's first line: the first without a target after one with.
  size_t restart = 0;
  bool had_target = false;
  for (size_t i = 0; i < nav.size() && restart == 0; ++i) {
    if (had_target && nav[i].target < 0) restart = i;
    had_target = had_target || nav[i].target >= 0;
  }
  REQUIRE(restart > 0);
  size_t first_target = restart;
  while (first_target < nav.size() && nav[first_target].target < 0) ++first_target;
  REQUIRE(first_target < nav.size());
  // What decide held for Jade when the new navigator first reported.
  int64_t held = -1;
  for (const TargetLine& l : ReadDecideLog(run.out_dir)) {
    if (l.robot == "Jade" && l.t <= nav[restart].t + 1e-6) held = l.target;
  }
  INFO("restarted nav at t=" << nav[restart].t << ", first target at t=" << nav[first_target].t);
  REQUIRE(held >= 0);
  CHECK(nav[first_target].target == held);
}

}  // namespace
