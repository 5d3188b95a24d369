#ifndef MRSLAM_DECIDE_DECISION_H_
#define MRSLAM_DECIDE_DECISION_H_

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "nav/navigator.h"

namespace mrslam::decide {

using nav::NavState;

constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// What the decision-maker knows of one robot, in its group's frame.
struct RobotView {
  std::string name;
  NavState state = NavState::kStopped;  // robsta
  double drest = 0.0;
  double mapkno = 0.0;
  double dtrav = 0.0;
  std::string group;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool has_target = false;  // heading for `target` (the last order, group frame)
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
};

// A frontier offered to the robots of its group.
struct Candidate {
  std::string group;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // where to send a robot (group frame)
  double size_m = 0.0;
  // Frontier cells, to tell whether a robot's current target still lies on this frontier.
  std::vector<Eigen::Vector2d> cells;
};

struct DecisionInput {
  std::vector<RobotView> robots;
  std::vector<Candidate> candidates;
  // cost[r][c]: weighted path length (m) from robot r to candidate c; kUnreachable when there
  // is no path or the candidate lies in another group.
  std::vector<std::vector<double>> cost;
};

// Which branch of the decision tree produced an order (for tests and logs).
enum class Branch {
  kFailureNoOrders,  // robsta = failure: no orders, its target returns to the pool
  kPausedSelf,       // robsta = pause: the robot decides for itself; its target stays its own
  kStoppedSelf,      // robsta = stopped: it takes the frontier it would pick alone
  kTakenOver,        // stopped, its nearest frontier was held by a robot far from it: taken
  kSeparated,        // it shared a frontier with a better-placed robot: redirected
  kNewTarget,        // its target is no longer a frontier (or it had none)
  kReplacedBetter,   // a clearly better frontier replaced the current one
  kKeepCurrent,      // the current target stays: nothing better
  kNoFrontier,       // nothing left for this robot
  // Not a policy's: the Decider keeps a target it adopted from a robot's first status (a
  // restarted decision-maker) for DeciderOptions::adopt_grace_s, the robot counting as paused.
  kAdopted,
};
const char* BranchName(Branch branch);

enum class OrderKind {
  kNone,    // send nothing
  kKeep,    // keep the current target
  kAssign,  // go to `candidate`
  kIdle,    // nothing to do: cancel any target
};

struct Order {
  OrderKind kind = OrderKind::kNone;
  int candidate = -1;  // for kAssign, and for kKeep when the target is still a frontier
  Branch branch = Branch::kNoFrontier;
  int service_rank = -1;  // 0 = served first; -1 when not served (failure, pause)
};

struct DecisionOptions {
  // A robot's target is "on" a candidate when some frontier cell lies this close to it.
  double match_radius_m = 0.6;
  // Candidate score = path cost - size_gain * min(size, size_cap): lower is better.
  double size_gain = 0.5;
  double size_cap_m = 4.0;
  // A new target replaces the current one only when its score is lower than the current's
  // by this fraction and this margin.
  double replace_ratio = 0.25;
  double replace_margin_m = 1.0;
  // A stopped robot whose nearest frontier an operating robot holds takes it over when its
  // own path is shorter than the holder's remaining distance by this margin; the holder is
  // separated (redirected). The paper's separation keeps the robot with the least drest,
  // but only among robots already heading there; without this, a robot that stops next to
  // the last frontier idles while another crosses the building to it (apartment runs lost
  // up to 80 s so).
  double takeover_margin_m = 2.0;
  // Utility policy (Burgard et al. 2005): utility starts at 1 and an assignment at distance d
  // reduces it by max(0, 1 - d / influence_radius); a path metre costs 1 / cost_scale.
  double influence_radius_m = 4.0;
  double cost_scale_m = 10.0;
  double keep_bonus = 0.15;  // hysteresis for the current target
  // Improvement on the paper's score, for the tail: a frontier far from every other frontier of
  // its group scores better by isolation_gain times that distance (m, at most isolation_cap_m).
  // Leaving such a pocket behind costs a trip back to it later; a frontier among others is
  // passed again anyway. Only operating robots score (stopped ones take the nearest, the
  // paper's rule). 0: off, the paper.
  double isolation_gain = 0.0;
  double isolation_cap_m = 8.0;
};

// The paper's decision tree (Fig. 6), one round over every robot. See README.md.
std::vector<Order> DecidePaper(const DecisionInput& input, const DecisionOptions& options = {});
// Baseline: every robot its own nearest frontier, no coordination.
std::vector<Order> DecideNearest(const DecisionInput& input, const DecisionOptions& options = {});
// Coordinated greedy assignment with utility discounting (Burgard et al. 2005).
std::vector<Order> DecideUtility(const DecisionInput& input, const DecisionOptions& options = {});

enum class Policy { kPaper, kNearest, kUtility };
Policy ParsePolicy(const std::string& name);  // throws InputError on an unknown name
const char* PolicyName(Policy policy);
std::vector<Order> Decide(Policy policy, const DecisionInput& input,
                          const DecisionOptions& options = {});

// The paper policy's score of a frontier (lower is better): path cost - size_gain *
// min(size, size_cap). SoloExplorer ranks a lone robot's frontiers by it too.
inline double FrontierScore(double path_cost, double size_m, const DecisionOptions& options) {
  return path_cost - options.size_gain * std::min(size_m, options.size_cap_m);
}

// Per candidate, what DecisionOptions::isolation_gain takes off its score (0 when off).
std::vector<double> IsolationBonus(const DecisionInput& input, const DecisionOptions& options);

// The candidate a robot's target lies on, or -1.
int MatchTarget(const DecisionInput& input, int robot, double match_radius_m);

// Service order of the paper's tree: ascending mapkno / max mapkno + dtrav / max dtrav over
// the given robots (names break ties), so that robots that know little or have travelled
// little are served first.
std::vector<int> ServiceOrder(const DecisionInput& input, const std::vector<int>& robots);

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_DECISION_H_
