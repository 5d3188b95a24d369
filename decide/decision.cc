#include "decide/decision.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace mrslam::decide {
namespace {

// `bonus`: IsolationBonus's, per candidate.
double Score(const DecisionInput& in, const DecisionOptions& o, const std::vector<double>& bonus,
             int r, int c) {
  return FrontierScore(in.cost[r][c], in.candidates[c].size_m, o) - bonus[c];
}

bool ClearlyBetter(double challenger, double current, const DecisionOptions& o) {
  return challenger < current - std::max(o.replace_margin_m, o.replace_ratio * std::abs(current));
}

// The candidate with the lowest value(c) among those `allowed`, with finite cost for r.
template <typename Value, typename Allowed>
int ArgMin(const DecisionInput& in, int r, Value value, Allowed allowed) {
  int best = -1;
  double best_value = 0.0;
  for (int c = 0; c < static_cast<int>(in.candidates.size()); ++c) {
    if (!std::isfinite(in.cost[r][c]) || !allowed(c)) continue;
    const double v = value(c);
    if (best < 0 || v < best_value) {
      best = c;
      best_value = v;
    }
  }
  return best;
}

std::vector<int> CurrentCandidates(const DecisionInput& in, const DecisionOptions& o) {
  std::vector<int> current(in.robots.size(), -1);
  for (int r = 0; r < static_cast<int>(in.robots.size()); ++r) {
    if (in.robots[r].state != NavState::kFailure) current[r] = MatchTarget(in, r, o.match_radius_m);
  }
  return current;
}

}  // namespace

const char* BranchName(Branch branch) {
  switch (branch) {
    case Branch::kFailureNoOrders:
      return "failure_no_orders";
    case Branch::kPausedSelf:
      return "paused_self";
    case Branch::kStoppedSelf:
      return "stopped_self";
    case Branch::kTakenOver:
      return "taken_over";
    case Branch::kSeparated:
      return "separated";
    case Branch::kNewTarget:
      return "new_target";
    case Branch::kReplacedBetter:
      return "replaced_better";
    case Branch::kKeepCurrent:
      return "keep_current";
    case Branch::kNoFrontier:
      return "no_frontier";
    case Branch::kAdopted:
      return "adopted";
  }
  return "?";
}

int MatchTarget(const DecisionInput& input, int robot, double match_radius_m) {
  const RobotView& view = input.robots[robot];
  if (!view.has_target) return -1;
  int best = -1;
  double best_sq = match_radius_m * match_radius_m;
  for (int c = 0; c < static_cast<int>(input.candidates.size()); ++c) {
    const Candidate& candidate = input.candidates[c];
    if (candidate.group != view.group) continue;
    for (const Eigen::Vector2d& cell : candidate.cells) {
      const double sq = (cell - view.target).squaredNorm();
      if (sq <= best_sq) {
        best_sq = sq;
        best = c;
      }
    }
    const double sq = (candidate.point - view.target).squaredNorm();
    if (sq <= best_sq) {
      best_sq = sq;
      best = c;
    }
  }
  return best;
}

std::vector<int> ServiceOrder(const DecisionInput& input, const std::vector<int>& robots) {
  double max_mapkno = 0.0, max_dtrav = 0.0;
  for (const int r : robots) {
    max_mapkno = std::max(max_mapkno, input.robots[r].mapkno);
    max_dtrav = std::max(max_dtrav, input.robots[r].dtrav);
  }
  const auto key = [&](int r) {
    const RobotView& v = input.robots[r];
    return (max_mapkno > 0.0 ? v.mapkno / max_mapkno : 0.0) +
           (max_dtrav > 0.0 ? v.dtrav / max_dtrav : 0.0);
  };
  std::vector<int> order = robots;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const double ka = key(a), kb = key(b);
    if (ka != kb) return ka < kb;
    return input.robots[a].name < input.robots[b].name;
  });
  return order;
}

namespace {

// Who holds, and who may take, each candidate while the paper policy hands them out.
struct Claims {
  Claims(int robots, int candidates)
      : owner(candidates, -1), separated(robots, false), reserved(candidates, -1) {}
  std::vector<int> owner;       // which robot holds each candidate
  std::vector<bool> separated;  // per robot: sent away from the target it was heading for
  std::vector<int> reserved;    // per candidate: the stopped robot it is kept for
};

// Failure: no orders; whatever it was heading for stays unclaimed (back in the pool).
// Pause: the robot sorts itself out; it keeps its target, which nobody else gets.
void OrderFailedAndPaused(const DecisionInput& in, const std::vector<int>& current,
                          std::vector<Order>* orders, Claims* claims) {
  for (int r = 0; r < static_cast<int>(in.robots.size()); ++r) {
    if (in.robots[r].state == NavState::kFailure) {
      (*orders)[r] = {OrderKind::kNone, -1, Branch::kFailureNoOrders, -1};
    } else if (in.robots[r].state == NavState::kPause) {
      (*orders)[r] = {OrderKind::kKeep, current[r], Branch::kPausedSelf, -1};
      if (current[r] >= 0) claims->owner[current[r]] = r;
    }
  }
}

// Separation: of the operating robots heading for one frontier, the one with the least
// remaining distance keeps it (a paused holder always does); the others are redirected.
void SeparateSharedTargets(const DecisionInput& in, const std::vector<int>& current,
                           Claims* claims) {
  const int n = static_cast<int>(in.robots.size());
  for (int c = 0; c < static_cast<int>(in.candidates.size()); ++c) {
    std::vector<int> heading;
    for (int r = 0; r < n; ++r) {
      if (in.robots[r].state == NavState::kOperation && current[r] == c) heading.push_back(r);
    }
    if (heading.empty()) continue;
    std::sort(heading.begin(), heading.end(), [&](int a, int b) {
      if (in.robots[a].drest != in.robots[b].drest) return in.robots[a].drest < in.robots[b].drest;
      if (in.cost[a][c] != in.cost[b][c]) return in.cost[a][c] < in.cost[b][c];
      return in.robots[a].name < in.robots[b].name;
    });
    size_t first_separated = 0;
    if (claims->owner[c] < 0) {
      claims->owner[c] = heading.front();
      first_separated = 1;
    }
    for (size_t i = first_separated; i < heading.size(); ++i) claims->separated[heading[i]] = true;
  }
}

// Takeover: a stopped robot's nearest frontier, held by an operating robot that is further
// from it by the margin, is reserved for the stopped robot; the holder is separated.
void ReserveForStopped(const DecisionInput& in, const DecisionOptions& o,
                       const std::vector<int>& stopped, Claims* claims) {
  for (const int r : ServiceOrder(in, stopped)) {
    const int nearest = ArgMin(
        in, r, [&](int c) { return in.cost[r][c]; },
        [&](int c) { return claims->reserved[c] < 0; });
    if (nearest < 0) continue;
    const int holder = claims->owner[nearest];
    if (holder < 0 || in.robots[holder].state != NavState::kOperation) continue;
    if (in.cost[r][nearest] + o.takeover_margin_m >= in.robots[holder].drest) continue;
    claims->owner[nearest] = -1;
    claims->separated[holder] = true;
    claims->reserved[nearest] = r;
  }
}

// A stopped robot decides for itself: the nearest free frontier, as if it were alone.
Order OrderStopped(const DecisionInput& in, int r, int rank, Claims* claims) {
  const auto unclaimed = [&](int c) {
    return claims->owner[c] < 0 && (claims->reserved[c] < 0 || claims->reserved[c] == r);
  };
  Order out;
  out.service_rank = rank;
  const int best = ArgMin(
      in, r, [&](int c) { return in.cost[r][c]; }, unclaimed);
  if (best < 0) {
    out.kind = OrderKind::kIdle;
    out.branch = Branch::kNoFrontier;
  } else {
    out = {OrderKind::kAssign, best,
           claims->reserved[best] == r ? Branch::kTakenOver : Branch::kStoppedSelf, rank};
    claims->owner[best] = r;
  }
  return out;
}

// An operating robot gets the best-scoring free frontier unless it still holds its target;
// then it keeps that one unless another is clearly better.
Order OrderOperating(const DecisionInput& in, const DecisionOptions& o,
                     const std::vector<double>& bonus, int r, int rank, int current,
                     Claims* claims) {
  const auto unclaimed = [&](int c) {
    return claims->owner[c] < 0 && (claims->reserved[c] < 0 || claims->reserved[c] == r);
  };
  const int best = ArgMin(
      in, r, [&](int c) { return Score(in, o, bonus, r, c); }, unclaimed);
  const bool holds_current = current >= 0 && claims->owner[current] == r;
  if (!holds_current) {
    const bool separated = claims->separated[r];
    if (best < 0) {
      return {OrderKind::kIdle, -1, separated ? Branch::kSeparated : Branch::kNoFrontier, rank};
    }
    claims->owner[best] = r;
    return {OrderKind::kAssign, best, separated ? Branch::kSeparated : Branch::kNewTarget, rank};
  }
  const double current_score =
      std::isfinite(in.cost[r][current]) ? Score(in, o, bonus, r, current) : kUnreachable;
  if (best >= 0 && ClearlyBetter(Score(in, o, bonus, r, best), current_score, o)) {
    claims->owner[current] = -1;  // back in the pool for the robots served after it
    claims->owner[best] = r;
    return {OrderKind::kAssign, best, Branch::kReplacedBetter, rank};
  }
  return {OrderKind::kKeep, current, Branch::kKeepCurrent, rank};
}

}  // namespace

std::vector<double> IsolationBonus(const DecisionInput& input, const DecisionOptions& options) {
  const int n = static_cast<int>(input.candidates.size());
  std::vector<double> bonus(n, 0.0);
  if (options.isolation_gain <= 0.0) return bonus;
  for (int c = 0; c < n; ++c) {
    const Candidate& candidate = input.candidates[c];
    double nearest = options.isolation_cap_m;
    for (int k = 0; k < n; ++k) {
      if (k == c || input.candidates[k].group != candidate.group) continue;
      nearest = std::min(nearest, (input.candidates[k].point - candidate.point).norm());
    }
    bonus[c] = options.isolation_gain * nearest;
  }
  return bonus;
}

std::vector<Order> DecidePaper(const DecisionInput& in, const DecisionOptions& o) {
  const int n = static_cast<int>(in.robots.size());
  std::vector<Order> orders(n);
  const std::vector<int> current = CurrentCandidates(in, o);
  Claims claims(n, static_cast<int>(in.candidates.size()));
  OrderFailedAndPaused(in, current, &orders, &claims);
  SeparateSharedTargets(in, current, &claims);
  std::vector<int> pending, stopped;
  for (int r = 0; r < n; ++r) {
    const NavState s = in.robots[r].state;
    if (s == NavState::kOperation || s == NavState::kStopped) pending.push_back(r);
    if (s == NavState::kStopped) stopped.push_back(r);
  }
  ReserveForStopped(in, o, stopped, &claims);
  const std::vector<double> bonus = IsolationBonus(in, o);
  const std::vector<int> order = ServiceOrder(in, pending);
  for (int rank = 0; rank < static_cast<int>(order.size()); ++rank) {
    const int r = order[rank];
    orders[r] = in.robots[r].state == NavState::kStopped
                    ? OrderStopped(in, r, rank, &claims)
                    : OrderOperating(in, o, bonus, r, rank, current[r], &claims);
  }
  return orders;
}

std::vector<Order> DecideNearest(const DecisionInput& in, const DecisionOptions& o) {
  const int n = static_cast<int>(in.robots.size());
  std::vector<Order> orders(n);
  const std::vector<int> current = CurrentCandidates(in, o);
  const auto any = [](int) { return true; };
  int rank = 0;
  for (int r = 0; r < n; ++r) {
    const NavState s = in.robots[r].state;
    if (s == NavState::kFailure) {
      orders[r] = {OrderKind::kNone, -1, Branch::kFailureNoOrders, -1};
      continue;
    }
    if (s == NavState::kPause) {
      orders[r] = {OrderKind::kKeep, current[r], Branch::kPausedSelf, -1};
      continue;
    }
    const int nearest = ArgMin(
        in, r, [&](int c) { return in.cost[r][c]; }, any);
    Order& out = orders[r];
    out.service_rank = rank++;
    if (nearest < 0) {
      out.kind = OrderKind::kIdle;
      out.branch = Branch::kNoFrontier;
    } else if (current[r] >= 0 && std::isfinite(in.cost[r][current[r]]) &&
               !ClearlyBetter(in.cost[r][nearest], in.cost[r][current[r]], o)) {
      out.kind = OrderKind::kKeep;
      out.candidate = current[r];
      out.branch = Branch::kKeepCurrent;
    } else {
      out.kind = OrderKind::kAssign;
      out.candidate = nearest;
      out.branch = current[r] >= 0 ? Branch::kReplacedBetter : Branch::kNewTarget;
    }
  }
  return orders;
}

namespace {

// The pending robot and candidate of the highest utility minus scaled cost (plus the bonus
// for keeping a robot's current target); false when no pending robot reaches any candidate.
bool BestUtilityPair(const DecisionInput& in, const DecisionOptions& o,
                     const std::vector<int>& pending, const std::vector<double>& utility,
                     const std::vector<int>& current, int* best_r, int* best_c) {
  const int m = static_cast<int>(in.candidates.size());
  *best_r = -1;
  *best_c = -1;
  double best_value = 0.0;
  for (const int r : pending) {
    for (int c = 0; c < m; ++c) {
      if (!std::isfinite(in.cost[r][c])) continue;
      const double value =
          utility[c] - in.cost[r][c] / o.cost_scale_m + (c == current[r] ? o.keep_bonus : 0.0);
      if (*best_r < 0 || value > best_value) {
        *best_r = r;
        *best_c = c;
        best_value = value;
      }
    }
  }
  return *best_r >= 0;
}

Order UtilityOrder(const DecisionInput& in, int r, int c, int current, int rank) {
  Order out;
  out.service_rank = rank;
  out.candidate = c;
  if (c == current) {
    out.kind = OrderKind::kKeep;
    out.branch = Branch::kKeepCurrent;
  } else {
    out.kind = OrderKind::kAssign;
    out.branch = current >= 0                               ? Branch::kReplacedBetter
                 : in.robots[r].state == NavState::kStopped ? Branch::kStoppedSelf
                                                            : Branch::kNewTarget;
  }
  return out;
}

}  // namespace

std::vector<Order> DecideUtility(const DecisionInput& in, const DecisionOptions& o) {
  const int n = static_cast<int>(in.robots.size());
  const int m = static_cast<int>(in.candidates.size());
  std::vector<Order> orders(n);
  const std::vector<int> current = CurrentCandidates(in, o);
  std::vector<double> utility(m, 1.0);
  const auto discount_around = [&](int assigned) {
    for (int c = 0; c < m; ++c) {
      if (in.candidates[c].group != in.candidates[assigned].group) continue;
      const double d = (in.candidates[c].point - in.candidates[assigned].point).norm();
      utility[c] *= 1.0 - std::max(0.0, 1.0 - d / o.influence_radius_m);
    }
  };
  std::vector<int> pending;
  for (int r = 0; r < n; ++r) {
    const NavState s = in.robots[r].state;
    if (s == NavState::kFailure) {
      orders[r] = {OrderKind::kNone, -1, Branch::kFailureNoOrders, -1};
    } else if (s == NavState::kPause) {
      orders[r] = {OrderKind::kKeep, current[r], Branch::kPausedSelf, -1};
      if (current[r] >= 0) discount_around(current[r]);
    } else {
      pending.push_back(r);
    }
  }
  int rank = 0;
  while (!pending.empty()) {
    int best_r = -1, best_c = -1;
    if (!BestUtilityPair(in, o, pending, utility, current, &best_r, &best_c)) {
      for (const int r : pending) orders[r] = {OrderKind::kIdle, -1, Branch::kNoFrontier, rank++};
      break;
    }
    orders[best_r] = UtilityOrder(in, best_r, best_c, current[best_r], rank++);
    discount_around(best_c);
    pending.erase(std::find(pending.begin(), pending.end(), best_r));
  }
  return orders;
}

Policy ParsePolicy(const std::string& name) {
  if (name == "paper") return Policy::kPaper;
  if (name == "nearest") return Policy::kNearest;
  if (name == "utility") return Policy::kUtility;
  throw InputError("--policy: unknown policy '" + name + "' (expected paper, nearest or utility)");
}

const char* PolicyName(Policy policy) {
  switch (policy) {
    case Policy::kPaper:
      return "paper";
    case Policy::kNearest:
      return "nearest";
    case Policy::kUtility:
      return "utility";
  }
  return "?";
}

std::vector<Order> Decide(Policy policy, const DecisionInput& input,
                          const DecisionOptions& options) {
  switch (policy) {
    case Policy::kPaper:
      return DecidePaper(input, options);
    case Policy::kNearest:
      return DecideNearest(input, options);
    case Policy::kUtility:
      return DecideUtility(input, options);
  }
  return {};
}

}  // namespace mrslam::decide
