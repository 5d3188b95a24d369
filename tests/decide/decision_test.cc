#include "decide/decision.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "common/errors.h"

namespace mrslam::decide {
namespace {

// A one-group world where path cost is the straight-line distance.
struct World {
  DecisionInput input;

  int AddRobot(const std::string& name, NavState state, Eigen::Vector2d position,
               double mapkno = 0.5, double dtrav = 10.0) {
    RobotView v;
    v.name = name;
    v.state = state;
    v.group = "G";
    v.position = position;
    v.mapkno = mapkno;
    v.dtrav = dtrav;
    input.robots.push_back(v);
    return static_cast<int>(input.robots.size()) - 1;
  }
  void Heading(int robot, const Eigen::Vector2d& target, double drest) {
    input.robots[robot].has_target = true;
    input.robots[robot].target = target;
    input.robots[robot].drest = drest;
  }
  int AddFrontier(Eigen::Vector2d point, double size_m = 1.0) {
    Candidate c;
    c.group = "G";
    c.point = point;
    c.size_m = size_m;
    c.cells = {point};
    input.candidates.push_back(c);
    return static_cast<int>(input.candidates.size()) - 1;
  }
  const DecisionInput& Done() {
    input.cost.assign(input.robots.size(), std::vector<double>(input.candidates.size()));
    for (size_t r = 0; r < input.robots.size(); ++r) {
      for (size_t c = 0; c < input.candidates.size(); ++c) {
        input.cost[r][c] = (input.robots[r].position - input.candidates[c].point).norm();
      }
    }
    return input;
  }
};

TEST_CASE("decision tree: a robot in failure gets no orders and its target returns to the pool",
          "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kFailure, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kStopped, {3, 0});
  const int f0 = w.AddFrontier({2, 0});
  w.AddFrontier({9, 0});
  w.Heading(jade, {2, 0}, 2.0);
  const auto orders = DecidePaper(w.Done());
  CHECK(orders[jade].kind == OrderKind::kNone);
  CHECK(orders[jade].branch == Branch::kFailureNoOrders);
  CHECK(orders[jade].service_rank == -1);
  // Jade's frontier is free again: Luna, nearest to it, gets it.
  CHECK(orders[luna].kind == OrderKind::kAssign);
  CHECK(orders[luna].candidate == f0);
}

TEST_CASE("decision tree: a paused robot decides for itself and keeps its frontier", "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kPause, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kStopped, {3, 0});
  const int f0 = w.AddFrontier({2, 0});
  const int f1 = w.AddFrontier({9, 0});
  w.Heading(jade, {2.1, 0}, 2.0);
  const auto orders = DecidePaper(w.Done());
  CHECK(orders[jade].kind == OrderKind::kKeep);
  CHECK(orders[jade].branch == Branch::kPausedSelf);
  CHECK(orders[jade].candidate == f0);
  CHECK(orders[luna].candidate == f1);  // not Jade's, although nearer
}

TEST_CASE("decision tree: a stopped robot takes the frontier it would pick alone", "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kOperation, {0, 0.1});
  const int near_small = w.AddFrontier({1, 0}, 0.3);
  const int far_big = w.AddFrontier({-2.5, 0}, 4.0);
  w.AddFrontier({-2.5, 20}, 4.0);
  w.Heading(luna, {50, 50}, 3.0);  // its target is no longer a frontier
  const auto orders = DecidePaper(w.Done());
  CHECK(orders[jade].kind == OrderKind::kAssign);
  CHECK(orders[jade].branch == Branch::kStoppedSelf);
  CHECK(orders[jade].candidate == near_small);  // nearest, although smaller
  // An operating robot in need of a target weighs size too.
  CHECK(orders[luna].kind == OrderKind::kAssign);
  CHECK(orders[luna].branch == Branch::kNewTarget);
  CHECK(orders[luna].candidate == far_big);
}

TEST_CASE("decision tree: a stopped robot takes over a frontier that a far robot holds",
          "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kOperation, {20, 0});
  const int last = w.AddFrontier({1, 0});
  const int other = w.AddFrontier({25, 5});
  w.Heading(luna, {1, 0}, 19.5);
  const auto orders = DecidePaper(w.Done());
  CHECK(orders[jade].kind == OrderKind::kAssign);
  CHECK(orders[jade].candidate == last);
  CHECK(orders[jade].branch == Branch::kTakenOver);
  // The holder is redirected as if it had been separated.
  CHECK(orders[luna].kind == OrderKind::kAssign);
  CHECK(orders[luna].candidate == other);
  CHECK(orders[luna].branch == Branch::kSeparated);

  SECTION("with nowhere else to go, the holder stops") {
    w.input.candidates.pop_back();
    const auto only = DecidePaper(w.Done());
    CHECK(only[jade].candidate == last);
    CHECK(only[luna].kind == OrderKind::kIdle);
    CHECK(only[luna].branch == Branch::kSeparated);
  }
}

TEST_CASE("decision tree: no takeover from a holder about as near, or a paused one", "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kOperation, {3, 0});
  const int f0 = w.AddFrontier({1.5, 0});
  w.AddFrontier({-8, 0});
  w.Heading(luna, {1.5, 0}, 1.5 + DecisionOptions{}.takeover_margin_m - 0.1);
  auto orders = DecidePaper(w.Done());
  CHECK(orders[luna].kind == OrderKind::kKeep);
  CHECK(orders[luna].candidate == f0);
  CHECK(orders[jade].branch == Branch::kStoppedSelf);
  CHECK(orders[jade].candidate != f0);

  w.input.robots[luna].state = NavState::kPause;
  w.Heading(luna, {1.5, 0}, 30.0);
  orders = DecidePaper(w.Done());
  CHECK(orders[luna].kind == OrderKind::kKeep);
  CHECK(orders[jade].candidate != f0);
}

TEST_CASE("decision tree: two robots heading for one frontier are separated", "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kOperation, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kOperation, {5, 0});
  const int f0 = w.AddFrontier({2, 0});
  const int f1 = w.AddFrontier({7, 3});
  w.Heading(jade, {2, 0}, 2.0);
  w.Heading(luna, {2, 0.2}, 3.1);
  const auto orders = DecidePaper(w.Done());
  // Jade is nearer (less drest): it keeps the frontier; Luna is redirected.
  CHECK(orders[jade].kind == OrderKind::kKeep);
  CHECK(orders[jade].candidate == f0);
  CHECK(orders[luna].kind == OrderKind::kAssign);
  CHECK(orders[luna].branch == Branch::kSeparated);
  CHECK(orders[luna].candidate == f1);
}

TEST_CASE("decision tree: a separated robot with nowhere else to go is stopped", "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kOperation, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kOperation, {5, 0});
  w.AddFrontier({2, 0});
  w.Heading(jade, {2, 0}, 2.0);
  w.Heading(luna, {2, 0}, 3.0);
  const auto orders = DecidePaper(w.Done());
  CHECK(orders[jade].kind == OrderKind::kKeep);
  CHECK(orders[luna].kind == OrderKind::kIdle);
  CHECK(orders[luna].branch == Branch::kSeparated);
}

TEST_CASE("decision tree: robots with low mapkno or dtrav are served first", "[decide]") {
  SECTION("low mapkno") {
    World w;
    const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0}, 0.8, 10.0);
    const int luna = w.AddRobot("Luna", NavState::kStopped, {4, 0}, 0.3, 10.0);
    const int f0 = w.AddFrontier({2, 0});  // equally near both
    const int f1 = w.AddFrontier({2, 6});
    const auto orders = DecidePaper(w.Done());
    CHECK(orders[luna].service_rank == 0);
    CHECK(orders[jade].service_rank == 1);
    CHECK(orders[luna].candidate == f0);
    CHECK(orders[jade].candidate == f1);
  }
  SECTION("low dtrav") {
    World w;
    const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0}, 0.5, 5.0);
    w.AddRobot("Luna", NavState::kStopped, {4, 0}, 0.5, 50.0);
    const int f0 = w.AddFrontier({2, 0});
    w.AddFrontier({2, 6});
    const auto orders = DecidePaper(w.Done());
    CHECK(orders[jade].service_rank == 0);
    CHECK(orders[jade].candidate == f0);
  }
  SECTION("ServiceOrder ranks by normalised mapkno + dtrav, then name") {
    World w;
    w.AddRobot("Mars", NavState::kStopped, {0, 0}, 1.0, 0.0);    // 1.0 + 0.0
    w.AddRobot("Luna", NavState::kStopped, {0, 0}, 0.5, 100.0);  // 0.5 + 1.0
    w.AddRobot("Jade", NavState::kStopped, {0, 0}, 0.5, 20.0);   // 0.5 + 0.2
    w.AddRobot("Abel", NavState::kStopped, {0, 0}, 1.0, 0.0);    // 1.0 + 0.0, name first
    const auto order = ServiceOrder(w.Done(), {0, 1, 2, 3});
    CHECK(order == std::vector<int>{2, 3, 0, 1});
  }
}

TEST_CASE("decision tree: a new target replaces the current one only when clearly better",
          "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kOperation, {0, 0});
  const int current = w.AddFrontier({5, 0});
  const int slightly_better = w.AddFrontier({0, 4.5});
  w.Heading(jade, {5, 0}, 5.0);
  auto orders = DecidePaper(w.Done());
  CHECK(orders[jade].kind == OrderKind::kKeep);
  CHECK(orders[jade].branch == Branch::kKeepCurrent);
  CHECK(orders[jade].candidate == current);
  CHECK(slightly_better != current);

  const int much_better = w.AddFrontier({-1, 0});
  orders = DecidePaper(w.Done());
  CHECK(orders[jade].kind == OrderKind::kAssign);
  CHECK(orders[jade].branch == Branch::kReplacedBetter);
  CHECK(orders[jade].candidate == much_better);
}

TEST_CASE("decision tree: a robot whose frontier is gone gets a new one, none left, idle",
          "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kOperation, {0, 0});
  w.Heading(jade, {5, 0}, 5.0);
  const int f = w.AddFrontier({0, 3});
  auto orders = DecidePaper(w.Done());
  CHECK(orders[jade].branch == Branch::kNewTarget);
  CHECK(orders[jade].candidate == f);

  World empty;
  const int mars = empty.AddRobot("Mars", NavState::kStopped, {0, 0});
  orders = DecidePaper(empty.Done());
  CHECK(orders[mars].kind == OrderKind::kIdle);
  CHECK(orders[mars].branch == Branch::kNoFrontier);
}

TEST_CASE("decision tree: with isolation_gain a pocket far from the rest is taken first",
          "[decide]") {
  // Three frontiers close together 3 m east, one pocket alone 4 m west: the paper's score
  // sends Jade east, leaving the pocket for a trip back later.
  World w;
  const int jade = w.AddRobot("Jade", NavState::kOperation, {0, 0});
  w.Heading(jade, {0, 9}, 9.0);  // no longer a frontier
  const int east = w.AddFrontier({3, 0});
  w.AddFrontier({3.5, 0.5});
  w.AddFrontier({3.5, -0.5});
  const int pocket = w.AddFrontier({-4, 0});
  const DecisionInput& input = w.Done();
  CHECK(DecidePaper(input)[jade].candidate == east);

  DecisionOptions options;
  options.isolation_gain = 0.5;
  const std::vector<double> bonus = IsolationBonus(input, options);
  REQUIRE(bonus.size() == 4);
  CHECK(bonus[east] == Approx(0.5 * std::sqrt(0.5)));
  CHECK(bonus[pocket] == Approx(0.5 * 7.0));
  const Order order = DecidePaper(input, options)[jade];
  CHECK(order.branch == Branch::kNewTarget);
  CHECK(order.candidate == pocket);

  // The distance counts up to the cap only, so a far pocket does not draw robots across the
  // building; a robot that is stopped takes the nearest, as the paper's tree says.
  options.isolation_cap_m = 1.0;
  CHECK(IsolationBonus(input, options)[pocket] == Approx(0.5));
  CHECK(DecidePaper(input, options)[jade].candidate == east);
  World stopped = w;
  stopped.input.robots[jade].state = NavState::kStopped;
  options.isolation_cap_m = 8.0;
  CHECK(DecidePaper(stopped.Done(), options)[jade].candidate == east);
}

TEST_CASE("decision tree: unreachable frontiers and other groups' frontiers are never given",
          "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0});
  w.AddFrontier({1, 0});
  const int reachable = w.AddFrontier({8, 0});
  DecisionInput input = w.Done();
  input.cost[jade][0] = kUnreachable;
  auto orders = DecidePaper(input);
  CHECK(orders[jade].candidate == reachable);
  // A target on another group's frontier does not count as being on it.
  input.robots[jade].has_target = true;
  input.robots[jade].target = {1, 0};
  input.candidates[0].group = "H";
  CHECK(MatchTarget(input, jade, 0.6) == -1);
  input.candidates[0].group = "G";
  CHECK(MatchTarget(input, jade, 0.6) == 0);
}

TEST_CASE("nearest policy sends every robot to its nearest frontier, uncoordinated", "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kOperation, {0.5, 0});
  const int mars = w.AddRobot("Mars", NavState::kFailure, {0.5, 0});
  const int f0 = w.AddFrontier({2, 0});
  w.AddFrontier({-4, 0});
  const auto orders = DecideNearest(w.Done());
  CHECK(orders[jade].candidate == f0);
  CHECK(orders[luna].candidate == f0);
  CHECK(orders[mars].kind == OrderKind::kNone);
}

TEST_CASE("utility policy spreads robots by discounting frontiers near assigned ones", "[decide]") {
  World w;
  const int jade = w.AddRobot("Jade", NavState::kStopped, {0, 0});
  const int luna = w.AddRobot("Luna", NavState::kStopped, {0.5, 0});
  const int f0 = w.AddFrontier({2, 0});
  const int f1 = w.AddFrontier({2, 1});  // 1 m from f0: seen from there too
  const int f2 = w.AddFrontier({-3, 0});
  const DecisionInput& input = w.Done();
  const auto utility = DecideUtility(input);
  CHECK(utility[luna].candidate == f0);  // the best pair goes first
  CHECK(utility[jade].candidate == f2);  // f1 lost most of its utility
  // The paper's tree sends both the same way.
  const auto paper = DecidePaper(input);
  CHECK(paper[jade].candidate == f0);
  CHECK(paper[luna].candidate == f1);
  // A paused robot's target discounts its neighbourhood too.
  World p;
  const int a = p.AddRobot("A", NavState::kPause, {0, 0});
  const int b = p.AddRobot("B", NavState::kStopped, {0.5, 0});
  p.Heading(a, {2, 0}, 2.0);
  p.AddFrontier({2, 0});
  p.AddFrontier({2, 1});
  const int far = p.AddFrontier({-3, 0});
  const auto orders = DecideUtility(p.Done());
  CHECK(orders[a].branch == Branch::kPausedSelf);
  CHECK(orders[b].candidate == far);
}

TEST_CASE("policy names parse, and a bad one is an input error", "[decide]") {
  CHECK(ParsePolicy("paper") == Policy::kPaper);
  CHECK(ParsePolicy("nearest") == Policy::kNearest);
  CHECK(ParsePolicy("utility") == Policy::kUtility);
  CHECK(std::string(PolicyName(Policy::kUtility)) == "utility");
  CHECK_THROWS_AS(ParsePolicy("greedy"), InputError);
}

}  // namespace
}  // namespace mrslam::decide
