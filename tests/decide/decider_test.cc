#include "decide/decider.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "common/errors.h"
#include "decide/app/status_report.h"
#include "tests/nav/test_grids.h"

namespace mrslam::decide {
namespace {

// A 3 m x 2 m room at 5 cm with a 0.6 m door in its top wall, unknown beyond.
OccupancyGrid RoomWithDoor(bool door_open = true) {
  std::vector<std::string> rows(10, std::string(60, '?'));
  std::string top(60, '#');
  if (door_open) top.replace(40, 12, std::string(12, '.'));
  rows.push_back(top);
  for (int i = 0; i < 40; ++i) rows.push_back("#" + std::string(58, '.') + "#");
  rows.push_back(std::string(60, '#'));
  return testing::GridFromAscii(rows, 0.05);
}

// RoomWithDoor split by a wall at x = 1.5 m with a 0.6 m gap (y = 0.5-1.05 m), closed or not.
OccupancyGrid SplitRoomWithDoor(bool gap_open) {
  OccupancyGrid room = RoomWithDoor();
  for (int y = 1; y <= 40; ++y) {
    const bool in_gap = y >= 10 && y <= 21;
    room.at(30, y) = in_gap && gap_open ? kCellFree : kCellOccupied;
  }
  return room;
}

// The door narrowed to 8 cells (0.40 m): wider than the disc, but the planner's lethal band
// (0.177 m plus half a cell from the jambs' centres) closes it.
OccupancyGrid RoomWithNarrowDoor() {
  OccupancyGrid room = RoomWithDoor();
  for (int x = 40; x < 52; ++x) room.at(x, 41) = x >= 42 && x < 50 ? kCellFree : kCellOccupied;
  return room;
}

RobotReport Report(NavState state, double mapkno = 0.5, double dtrav = 0.0) {
  RobotReport r;
  r.state = state;
  r.mapkno = mapkno;
  r.dtrav = dtrav;
  return r;
}

DeciderOptions FastEnd() {
  DeciderOptions o;
  o.end.min_time_s = 0.0;
  o.end.confirm_rounds = 2;
  return o;
}

const TargetCommand* CommandFor(const RoundResult& round, const std::string& robot) {
  for (const auto& c : round.commands) {
    if (c.robot == robot) return &c;
  }
  return nullptr;
}

// Jade stopped at (0.5, 0.5) at t = 0: the order of the first round, which must send her.
TargetCommand FirstOrderOfStoppedJade(Decider* decider, const MapGroup& jade) {
  decider->ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 0.0);
  decider->ReportStatus("Jade", Report(NavState::kStopped), 0.0);
  const RoundResult round = decider->Decide(0.0, {jade});
  const TargetCommand* first = CommandFor(round, "Jade");
  REQUIRE(first);
  REQUIRE_FALSE(first->cancel);
  return *first;
}

TEST_CASE("decider sends a lone robot to the frontier of its own map", "[decide]") {
  Decider decider({"Jade"}, FastEnd());
  decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 0.0);
  decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
  MapGroup jade{"Jade", RoomWithDoor(), {{"Jade", Rigid2::Identity()}}};
  const RoundResult round = decider.Decide(0.0, {jade});
  CHECK(round.num_groups == 1);
  CHECK(round.num_frontiers == 1);
  const TargetCommand* cmd = CommandFor(round, "Jade");
  REQUIRE(cmd);
  CHECK_FALSE(cmd->cancel);
  CHECK(cmd->branch == Branch::kStoppedSelf);
  // The door's cells are x = 40..51 on the row y = 41 (2.05 m): the middle is at 2.3 m.
  CHECK(cmd->point.x() == Approx(2.3).margin(0.06));
  CHECK(cmd->point.y() == Approx(2.075).margin(1e-6));
  CHECK_FALSE(round.finished);
}

TEST_CASE("decider sends a robot through a door only relaxed clearance passes", "[decide]") {
  const OccupancyGrid room = RoomWithNarrowDoor();
  struct Case {
    double relaxed, view_range;
  };
  for (const Case c : {Case{0.05, 1.5}, Case{0.0, 1.5}, Case{0.0, 0.0}}) {
    DeciderOptions options = FastEnd();
    options.relaxed_clearance_m = c.relaxed;
    options.narrow_view_range_m = c.view_range;
    Decider decider({"Jade"}, options);
    decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 0.0);
    decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
    const RoundResult round = decider.Decide(0.0, {{"Jade", room, {{"Jade", Rigid2::Identity()}}}});
    INFO("relaxed clearance " << c.relaxed << ", view range " << c.view_range);
    const TargetCommand* cmd = CommandFor(round, "Jade");
    REQUIRE(round.frontiers.size() == 1);
    if (c.relaxed > 0.0) {
      CHECK(round.num_frontiers == 1);
      REQUIRE(cmd);
      CHECK_FALSE(cmd->cancel);
      CHECK(cmd->point.x() == Approx(2.3).margin(0.06));
      CHECK(round.frontiers[0].left.empty());
    } else if (c.view_range > 0.0) {
      // Too narrow to pass, but in sight from the room: the robot is sent to look at it from
      // where its disc fits, below the door.
      CHECK(round.num_frontiers == 1);
      REQUIRE(cmd);
      CHECK_FALSE(cmd->cancel);
      CHECK(cmd->point.x() == Approx(2.3).margin(0.3));
      CHECK(cmd->point.y() < 2.05);
      CHECK(cmd->point.y() > 2.05 - 1.5);
      CHECK(round.frontiers[0].left.empty());
    } else {
      CHECK(round.num_frontiers == 0);
      CHECK((cmd == nullptr || cmd->cancel));
      // The door's frontier is still in the map: it is left, as too narrow for the disc.
      CHECK(round.frontiers[0].frontiers.empty());
      REQUIRE(round.frontiers[0].left.size() == 1);
      CHECK(round.frontiers[0].left[0].reason == LeftReason::kTooNarrow);
      CHECK(round.frontiers[0].left[0].frontier.centroid.x() == Approx(2.3).margin(0.06));
    }
  }
}

TEST_CASE("decider sends a robot through a gap its own map holds open, narrow in the group map",
          "[decide]") {
  // In the group map the gap between the room's halves is 4 cells (0.2 m): a teammate's
  // copy of its jambs, merged a little off, narrows it below even the relaxed disc. Jade's
  // own map has it as she saw it, 0.6 m wide. The door's frontier lies beyond, in the east.
  OccupancyGrid group_map = SplitRoomWithDoor(false);
  for (int y = 14; y <= 17; ++y) group_map.at(30, y) = kCellFree;
  const OccupancyGrid own_map = SplitRoomWithDoor(true);
  const MapGroup group{"Jade", group_map, {{"Jade", Rigid2::Identity(), &own_map}}};
  for (const bool through_own : {true, false}) {
    DeciderOptions options = FastEnd();
    options.narrow_through_own_maps = through_own;
    Decider decider({"Jade"}, options);
    decider.ReportPose("Jade", Rigid2(0.5, 0.75, 0.0), 0.0);
    decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
    const RoundResult round = decider.Decide(0.0, {group});
    INFO("through own maps: " << through_own);
    REQUIRE(round.frontiers.size() == 1);
    const TargetCommand* cmd = CommandFor(round, "Jade");
    if (through_own) {
      REQUIRE(cmd);
      CHECK_FALSE(cmd->cancel);
      CHECK(cmd->point.x() > 1.5);  // beyond the gap, at the door
      CHECK(round.frontiers[0].left.empty());
    } else {
      CHECK((cmd == nullptr || cmd->cancel));
      REQUIRE_FALSE(round.frontiers[0].left.empty());
      CHECK(round.frontiers[0].left[0].reason == LeftReason::kTooNarrow);
    }
  }
}

TEST_CASE("decider clears a robot's trail, so walls misplaced on it do not shut it in",
          "[decide]") {
  // Jade came into the room's west half through the gap; in the group's map a teammate's
  // wall cells (maps merged a little off) close it, and the door's frontier lies east.
  const MapGroup group{"Jade", SplitRoomWithDoor(false), {{"Jade", Rigid2::Identity()}}};
  for (const double trail : {0.0, 0.5, 5.0}) {
    DeciderOptions options = FastEnd();
    options.clear_robot_trail_m = trail;
    Decider decider({"Jade"}, options);
    for (double x = 2.5; x >= 0.5 - 1e-9; x -= 0.02) {
      decider.ReportPose("Jade", Rigid2(x, 0.75, M_PI), 0.0);
    }
    decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
    const RoundResult round = decider.Decide(0.0, {group});
    const TargetCommand* cmd = CommandFor(round, "Jade");
    INFO("trail " << trail << " m");
    if (trail >= 5.0) {
      REQUIRE(cmd);
      CHECK_FALSE(cmd->cancel);
      CHECK(cmd->point.x() == Approx(2.3).margin(0.06));
    } else {
      // Without a trail, or with one too short to reach back to the gap, Jade is shut in.
      CHECK(round.num_frontiers == 0);
      CHECK((cmd == nullptr || cmd->cancel));
    }
  }
  // Where Jade's own map has the wall too, her trail ran beside it, and it stays.
  const OccupancyGrid own = SplitRoomWithDoor(false);
  DeciderOptions options = FastEnd();
  options.clear_robot_trail_m = 5.0;
  Decider checked({"Jade"}, options);
  for (double x = 2.5; x >= 0.5 - 1e-9; x -= 0.02) {
    checked.ReportPose("Jade", Rigid2(x, 0.75, M_PI), 0.0);
  }
  checked.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
  const RoundResult round =
      checked.Decide(0.0, {{"Jade", own, {{"Jade", Rigid2::Identity(), &own}}}});
  CHECK(round.num_frontiers == 0);
  // The gap open, the same order comes without any trail.
  Decider open({"Jade"}, FastEnd());
  const TargetCommand first = FirstOrderOfStoppedJade(
      &open, {"Jade", SplitRoomWithDoor(true), {{"Jade", Rigid2::Identity()}}});
  CHECK(first.point.x() == Approx(2.3).margin(0.06));
}

TEST_CASE("decider drops a narrow frontier that its viewpoint did not reveal", "[decide]") {
  const OccupancyGrid room = RoomWithNarrowDoor();
  DeciderOptions options = FastEnd();
  options.relaxed_clearance_m = 0.0;
  options.narrow_view_range_m = 1.5;
  Decider decider({"Jade"}, options);
  const MapGroup jade{"Jade", room, {{"Jade", Rigid2::Identity()}}};
  const TargetCommand view = FirstOrderOfStoppedJade(&decider, jade);

  // Jade gets there and looks, but the map (this test's) shows nothing new: past the revisit
  // grace the frontier is left as unobservable, and the end follows.
  RobotReport reached = Report(NavState::kStopped);
  reached.target_id = view.target_id;
  reached.target = view.point;
  reached.outcome = nav::TargetOutcome::kReached;
  decider.ReportPose("Jade", Rigid2(view.point, 0.0), 5.0);
  decider.ReportStatus("Jade", reached, 5.0);
  const double later = 5.0 + decider.options().revisit_grace_s + 1.0;
  decider.ReportStatus("Jade", Report(NavState::kStopped), later);
  RoundResult round = decider.Decide(later, {jade});
  CHECK(round.num_frontiers == 0);
  CHECK(CommandFor(round, "Jade")->cancel);
  REQUIRE(round.frontiers.size() == 1);
  REQUIRE(round.frontiers[0].left.size() == 1);
  CHECK(round.frontiers[0].left[0].reason == LeftReason::kUnobservable);
  round = decider.Decide(later + 1.0, {jade});
  CHECK(round.finished);
}

TEST_CASE("decider converts a merged group's target into the robot's own map frame", "[decide]") {
  Decider decider({"Jade", "Luna"}, FastEnd());
  // Luna's map frame sits rotated by 90 degrees at (3, 0) in the group frame; Luna stands at
  // the group point (0.5, 0.5), i.e. at (0.5, 2.5) in its own frame.
  const Rigid2 luna_to_group(3.0, 0.0, M_PI / 2);
  const Eigen::Vector2d luna_in_own = luna_to_group.inverse() * Eigen::Vector2d(0.5, 0.5);
  decider.ReportPose("Luna", Rigid2(luna_in_own, -M_PI / 2), 0.0);
  decider.ReportStatus("Luna", Report(NavState::kStopped), 0.0);
  decider.ReportPose("Jade", Rigid2(2.5, 0.5, 0.0), 0.0);
  decider.ReportStatus("Jade", Report(NavState::kFailure), 0.0);
  MapGroup group{
      "Jade_Luna", RoomWithDoor(), {{"Jade", Rigid2::Identity()}, {"Luna", luna_to_group}}};
  const RoundResult round = decider.Decide(0.0, {group});
  CHECK(CommandFor(round, "Jade") == nullptr);  // in failure: no orders
  const TargetCommand* cmd = CommandFor(round, "Luna");
  REQUIRE(cmd);
  const Eigen::Vector2d in_group = luna_to_group * cmd->point;
  CHECK(in_group.x() == Approx(2.3).margin(0.06));
  CHECK(in_group.y() == Approx(2.075).margin(1e-6));
  // Concretely: group (2.3, 2.075) is (2.075, 0.7) in Luna's frame.
  CHECK(cmd->point.x() == Approx(2.075).margin(1e-6));
  CHECK(cmd->point.y() == Approx(0.7).margin(0.06));
}

TEST_CASE("decider keeps and re-sends a followed target, a target given up twice is dropped",
          "[decide]") {
  Decider decider({"Jade"}, FastEnd());
  MapGroup jade{"Jade", RoomWithDoor(), {{"Jade", Rigid2::Identity()}}};
  decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 0.0);
  decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
  RoundResult round = decider.Decide(0.0, {jade});
  const TargetCommand first = *CommandFor(round, "Jade");

  // The robot follows it.
  RobotReport following = Report(NavState::kOperation);
  following.has_target = true;
  following.target_id = first.target_id;
  following.target = first.point;
  following.drest = 2.0;
  decider.ReportStatus("Jade", following, 1.0);
  round = decider.Decide(1.0, {jade});
  const TargetCommand* again = CommandFor(round, "Jade");
  REQUIRE(again);
  CHECK(again->target_id == first.target_id);
  CHECK(again->branch == Branch::kKeepCurrent);

  // It gives up: the door is held back for a while (another robot may have been in the way),
  // so the robot idles, but the exploration is not over.
  RobotReport gave_up = Report(NavState::kStopped);
  gave_up.target_id = first.target_id;
  gave_up.outcome = nav::TargetOutcome::kGaveUpNoProgress;
  decider.ReportStatus("Jade", gave_up, 2.0);
  round = decider.Decide(2.0, {jade});
  const TargetCommand* idle = CommandFor(round, "Jade");
  REQUIRE(idle);
  CHECK(idle->cancel);
  CHECK(idle->branch == Branch::kNoFrontier);
  round = decider.Decide(3.0, {jade});
  CHECK(round.num_frontiers == 1);
  CHECK_FALSE(round.finished);

  // After the hold-back time it is offered again; a second give-up drops it for good.
  const double later = 2.0 + decider.options().blacklist_ttl_s + 1.0;
  decider.ReportStatus("Jade", Report(NavState::kStopped), later);
  round = decider.Decide(later, {jade});
  const TargetCommand* retry = CommandFor(round, "Jade");
  REQUIRE(retry);
  REQUIRE_FALSE(retry->cancel);
  gave_up.target_id = retry->target_id;
  gave_up.outcome = nav::TargetOutcome::kGaveUpNoPath;
  decider.ReportStatus("Jade", gave_up, later + 1.0);
  round = decider.Decide(later + 1.0, {jade});
  CHECK(round.num_frontiers == 0);
  CHECK(CommandFor(round, "Jade")->cancel);
  // It is left, with the latest give-up's reason, and found once (the search through every
  // free cell finds it again).
  REQUIRE(round.frontiers.size() == 1);
  REQUIRE(round.frontiers[0].left.size() == 1);
  CHECK(round.frontiers[0].left[0].reason == LeftReason::kGaveUpNoPath);
  CHECK(std::string(LeftReasonName(round.frontiers[0].left[0].reason)) == "gave_up_no_path");
  decider.ReportStatus("Jade", Report(NavState::kStopped), later + 2.0);
  round = decider.Decide(later + 2.0, {jade});
  CHECK(round.finished);
}

TEST_CASE("decider reacts to each outcome the navigator reports for its order", "[decide]") {
  using nav::TargetOutcome;
  const TargetOutcome outcome = GENERATE(
      TargetOutcome::kNone, TargetOutcome::kActive, TargetOutcome::kReached,
      TargetOutcome::kGaveUpNoPath, TargetOutcome::kGaveUpNoProgress, TargetOutcome::kCancelled);
  INFO("outcome " << TargetOutcomeDetail(outcome));
  const bool over = outcome != TargetOutcome::kNone && outcome != TargetOutcome::kActive;
  const bool gave_up = nav::GaveUp(outcome);
  Decider decider({"Jade"}, FastEnd());
  MapGroup jade{"Jade", RoomWithDoor(), {{"Jade", Rigid2::Identity()}}};
  const TargetCommand first = FirstOrderOfStoppedJade(&decider, jade);

  // The navigator no longer has the target. Paused, the robot keeps its order, which the
  // decider re-sends while it holds the order for followed: only an outcome that ends it
  // drops it.
  RobotReport done = Report(NavState::kPause);
  done.target_id = first.target_id;
  done.outcome = outcome;
  decider.ReportStatus("Jade", done, 1.0);
  RoundResult round = decider.Decide(1.0, {jade});
  const TargetCommand* kept = CommandFor(round, "Jade");
  CHECK((kept != nullptr) == !over);
  if (kept != nullptr) CHECK(kept->target_id == first.target_id);

  // Stopped: a robot that gave up is held back from the door (which still holds up the end);
  // otherwise it gets the door again.
  done.state = NavState::kStopped;
  decider.ReportStatus("Jade", done, 2.0);
  round = decider.Decide(2.0, {jade});
  CHECK(CommandFor(round, "Jade")->cancel == gave_up);
  CHECK(round.num_frontiers == 1);

  // Past the revisit grace, a door that was reached yet is still a frontier is dropped for
  // good; one given up on is still held back; any other stays on offer.
  const double later = 1.0 + decider.options().revisit_grace_s + 1.0;
  REQUIRE(later < 1.0 + decider.options().blacklist_ttl_s);
  decider.ReportStatus("Jade", Report(NavState::kStopped), later);
  round = decider.Decide(later, {jade});
  CHECK(round.num_frontiers == (outcome == TargetOutcome::kReached ? 0 : 1));
  CHECK(CommandFor(round, "Jade")->cancel == (gave_up || outcome == TargetOutcome::kReached));
}

TEST_CASE("decider reads the outcome off robot_status_t, never the detail", "[decide]") {
  using nav::TargetOutcome;
  // The constants are copied (Wire) so that the pairs do not bind lcm-gen's static members,
  // which have no definition to link against.
  using Wire = int8_t;
  const auto [wire, outcome] = GENERATE(
      std::pair{Wire{mrslam::robot_status_t::OUTCOME_NONE}, TargetOutcome::kNone},
      std::pair{Wire{mrslam::robot_status_t::OUTCOME_ACTIVE}, TargetOutcome::kActive},
      std::pair{Wire{mrslam::robot_status_t::OUTCOME_REACHED}, TargetOutcome::kReached},
      std::pair{Wire{mrslam::robot_status_t::OUTCOME_GAVE_UP_NO_PATH},
                TargetOutcome::kGaveUpNoPath},
      std::pair{Wire{mrslam::robot_status_t::OUTCOME_GAVE_UP_NO_PROGRESS},
                TargetOutcome::kGaveUpNoProgress},
      std::pair{Wire{mrslam::robot_status_t::OUTCOME_CANCELLED}, TargetOutcome::kCancelled});
  mrslam::robot_status_t message{};
  message.state = mrslam::robot_status_t::STATE_STOPPED;
  message.target_id = 4;
  message.outcome = wire;
  message.detail = "reached";  // what a person reads; it must not matter
  const RobotReport report = ReportFromWire(message, "JADE_STATUS");
  CHECK(report.outcome == outcome);
  CHECK(report.state == NavState::kStopped);
  CHECK(report.target_id == 4);
}

TEST_CASE("decider refuses a status with an unknown outcome or state, naming the field",
          "[decide]") {
  mrslam::robot_status_t message{};
  message.outcome = 17;
  CHECK_THROWS_WITH(ReportFromWire(message, "JADE_STATUS"),
                    Catch::Contains("JADE_STATUS") && Catch::Contains("'outcome'"));
  message.outcome = mrslam::robot_status_t::OUTCOME_NONE;
  message.state = -3;
  CHECK_THROWS_AS(ReportFromWire(message, "JADE_STATUS"), InputError);
  CHECK_THROWS_WITH(ReportFromWire(message, "JADE_STATUS"), Catch::Contains("'state'"));
}

TEST_CASE("decider hands a target one robot gave up on to another robot at once", "[decide]") {
  Decider decider({"Jade", "Luna"}, FastEnd());
  MapGroup group{
      "Jade_Luna", RoomWithDoor(), {{"Jade", Rigid2::Identity()}, {"Luna", Rigid2::Identity()}}};
  decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 0.0);
  decider.ReportPose("Luna", Rigid2(2.5, 0.5, 0.0), 0.0);
  decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
  decider.ReportStatus("Luna", Report(NavState::kStopped), 0.0);
  RoundResult round = decider.Decide(0.0, {group});
  // One door, served first to Jade (the names break the tie); Luna has nothing left.
  const TargetCommand jade_first = *CommandFor(round, "Jade");
  REQUIRE_FALSE(jade_first.cancel);
  CHECK(CommandFor(round, "Luna")->cancel);

  RobotReport gave_up = Report(NavState::kStopped);
  gave_up.target_id = jade_first.target_id;
  gave_up.outcome = nav::TargetOutcome::kGaveUpNoProgress;
  decider.ReportStatus("Jade", gave_up, 1.0);
  decider.ReportStatus("Luna", Report(NavState::kStopped), 1.0);
  round = decider.Decide(1.0, {group});
  // Jade is held back from the door; Luna, who has not tried it, gets it without waiting.
  CHECK(CommandFor(round, "Jade")->cancel);
  const TargetCommand luna = *CommandFor(round, "Luna");
  REQUIRE_FALSE(luna.cancel);
  CHECK((luna.point - jade_first.point).norm() < 0.1);
  CHECK(round.num_frontiers == 1);

  // Luna gives up too: two give-ups drop the door for everyone, and the exploration ends.
  gave_up.target_id = luna.target_id;
  decider.ReportStatus("Luna", gave_up, 2.0);
  decider.ReportStatus("Jade", Report(NavState::kStopped), 2.0);
  round = decider.Decide(2.0, {group});
  CHECK(round.num_frontiers == 0);
  CHECK(CommandFor(round, "Luna")->cancel);
  decider.ReportStatus("Luna", Report(NavState::kStopped), 3.0);
  decider.ReportStatus("Jade", Report(NavState::kStopped), 3.0);
  round = decider.Decide(3.0, {group});
  CHECK(round.finished);
}

TEST_CASE("decider treats a silent robot as failed and ends when nothing is left", "[decide]") {
  DeciderOptions options = FastEnd();
  options.status_timeout_s = 3.0;
  Decider decider({"Jade", "Luna"}, options);
  MapGroup jade{"Jade", RoomWithDoor(), {{"Jade", Rigid2::Identity()}}};
  MapGroup luna{"Luna", RoomWithDoor(false), {{"Luna", Rigid2::Identity()}}};
  decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 0.0);
  decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
  decider.ReportPose("Luna", Rigid2(0.5, 0.5, 0.0), 0.0);
  decider.ReportStatus("Luna", Report(NavState::kStopped), 0.0);
  // Luna's room is closed, Jade's has a door: not finished while Jade is alive.
  RoundResult round = decider.Decide(0.0, {jade, luna});
  CHECK(round.num_frontiers == 1);
  CHECK(CommandFor(round, "Luna")->cancel);
  round = decider.Decide(1.0, {jade, luna});
  CHECK_FALSE(round.finished);
  // Jade goes silent: after the timeout it counts as failed, its frontier is nobody's, and
  // for Luna nothing reachable is left.
  decider.ReportStatus("Luna", Report(NavState::kStopped), 5.0);
  round = decider.Decide(5.0, {jade, luna});
  CHECK(CommandFor(round, "Jade") == nullptr);
  CHECK(round.num_frontiers == 0);
  CHECK_FALSE(round.finished);  // needs two rounds in a row
  decider.ReportStatus("Luna", Report(NavState::kStopped), 6.0);
  round = decider.Decide(6.0, {jade, luna});
  CHECK(round.finished);
  CHECK(round.reason == "no reachable frontier left");
}

// A 6 m x 2 m room at 5 cm with two 0.6 m doors in its top wall, near its west and east ends,
// unknown beyond.
OccupancyGrid RoomWithTwoDoors() {
  std::vector<std::string> rows(10, std::string(120, '?'));
  std::string top(120, '#');
  top.replace(4, 12, std::string(12, '.'));
  top.replace(104, 12, std::string(12, '.'));
  rows.push_back(top);
  for (int i = 0; i < 40; ++i) rows.push_back("#" + std::string(118, '.') + "#");
  rows.push_back(std::string(120, '#'));
  return testing::GridFromAscii(rows, 0.05);
}

RobotReport Following(int64_t target_id, const Eigen::Vector2d& target, double drest) {
  RobotReport r = Report(NavState::kOperation);
  r.has_target = true;
  r.target_id = target_id;
  r.target = target;
  r.drest = drest;
  r.outcome = nav::TargetOutcome::kActive;
  return r;
}

TEST_CASE("a restarted decider adopts the targets robots follow and sends them no new one",
          "[decide]") {
  // Jade, at the west end, is on her way to the east door, which her predecessor gave her;
  // the west door is far better for her now. Luna, at the east end, has reached her target.
  const MapGroup group{"Jade_Luna",
                       RoomWithTwoDoors(),
                       {{"Jade", Rigid2::Identity()}, {"Luna", Rigid2::Identity()}}};
  const Eigen::Vector2d east_door(5.5, 2.075), west_door(0.5, 2.075);
  constexpr int64_t kHeldId = 7;
  const double start = 20.0;
  Decider decider({"Jade", "Luna"}, FastEnd());
  decider.StartTargetIdsAt(20001);
  decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), start);
  decider.ReportPose("Luna", Rigid2(5.5, 0.5, 0.0), start);
  decider.ReportStatus("Jade", Following(kHeldId, east_door, 5.5), start);
  RobotReport reached = Report(NavState::kStopped);
  reached.target_id = 8;
  reached.target = {5.5, 0.6};
  reached.outcome = nav::TargetOutcome::kReached;
  decider.ReportStatus("Luna", reached, start);

  // Every round of the grace period: Jade's held target is sent again as it stands, and the
  // idle Luna gets the frontier Jade does not hold.
  for (double t = start; t < start + decider.options().adopt_grace_s; t += 1.0) {
    INFO("t = " << t);
    decider.ReportStatus("Jade", Following(kHeldId, east_door, 5.5), t);
    const RoundResult round = decider.Decide(t, {group});
    const TargetCommand* jade = CommandFor(round, "Jade");
    REQUIRE(jade);
    CHECK_FALSE(jade->cancel);
    CHECK(jade->target_id == kHeldId);
    CHECK(jade->branch == Branch::kAdopted);
    CHECK((jade->point - east_door).norm() < 1e-9);
    if (t == start) {
      const TargetCommand* luna = CommandFor(round, "Luna");
      REQUIRE(luna);
      REQUIRE_FALSE(luna->cancel);
      CHECK(luna->target_id >= 20001);
      CHECK((luna->point - west_door).norm() < 0.1);
      decider.ReportStatus("Luna", Following(luna->target_id, luna->point, 5.0), t + 0.5);
    }
  }

  // Without the grace, the same first round would send Jade elsewhere at once (Luna, next to
  // the east door, takes it over).
  DeciderOptions no_grace = FastEnd();
  no_grace.adopt_grace_s = 0.0;
  Decider hasty({"Jade", "Luna"}, no_grace);
  hasty.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), start);
  hasty.ReportPose("Luna", Rigid2(5.5, 0.5, 0.0), start);
  hasty.ReportStatus("Jade", Following(kHeldId, east_door, 5.5), start);
  hasty.ReportStatus("Luna", reached, start);
  const RoundResult round = hasty.Decide(start, {group});
  const TargetCommand* jade = CommandFor(round, "Jade");
  REQUIRE(jade);
  CHECK_FALSE(jade->cancel);
  CHECK(jade->target_id != kHeldId);
}

TEST_CASE("a restarted decider holds back a target a robot's first status gave up on", "[decide]") {
  const MapGroup jade{"Jade", RoomWithDoor(), {{"Jade", Rigid2::Identity()}}};
  Decider decider({"Jade"}, FastEnd());
  decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 10.0);
  RobotReport gave_up = Report(NavState::kStopped);
  gave_up.target_id = 5;
  gave_up.target = {2.3, 2.075};  // the door
  gave_up.outcome = nav::TargetOutcome::kGaveUpNoProgress;
  decider.ReportStatus("Jade", gave_up, 10.0);
  const RoundResult round = decider.Decide(10.0, {jade});
  REQUIRE(CommandFor(round, "Jade"));
  CHECK(CommandFor(round, "Jade")->cancel);  // held back from her, as by her predecessor
  CHECK(round.num_frontiers == 1);
}

TEST_CASE("a robot whose navigator restarted gets its held target back", "[decide]") {
  const MapGroup jade{"Jade", RoomWithDoor(), {{"Jade", Rigid2::Identity()}}};
  Decider decider({"Jade"}, FastEnd());
  decider.ReportPose("Jade", Rigid2(0.5, 0.5, 0.0), 0.0);
  decider.ReportStatus("Jade", Report(NavState::kStopped), 0.0);
  const TargetCommand held = *CommandFor(decider.Decide(0.0, {jade}), "Jade");
  REQUIRE_FALSE(held.cancel);
  decider.ReportStatus("Jade", Following(held.target_id, held.point, 2.0), 1.0);
  decider.Decide(1.0, {jade});

  // The new navigator knows of no target: it waits for its inputs, then stands idle.
  const NavState state = GENERATE(NavState::kPause, NavState::kStopped);
  INFO("state " << NavStateName(state));
  decider.ReportStatus("Jade", Report(state), 5.0);
  const RoundResult round = decider.Decide(5.0, {jade});
  const TargetCommand* again = CommandFor(round, "Jade");
  REQUIRE(again);
  CHECK_FALSE(again->cancel);
  CHECK(again->target_id == held.target_id);
  CHECK((again->point - held.point).norm() < 1e-9);
}

TEST_CASE("solo explorer picks a reachable frontier of the robot's own map", "[decide]") {
  const OccupancyGrid map = RoomWithDoor();
  const nav::CostMap cost_map = nav::BuildCostMap(map, nav::CostMapOptions{});
  SoloExplorer explorer;
  const auto target = explorer.Choose(map, cost_map, {0.5, 0.5});
  REQUIRE(target);
  CHECK(target->y() == Approx(2.075).margin(1e-6));
  explorer.Blacklist(*target);
  CHECK_FALSE(explorer.Choose(map, cost_map, {0.5, 0.5}));
  const OccupancyGrid closed = RoomWithDoor(false);
  CHECK_FALSE(SoloExplorer().Choose(closed, nav::BuildCostMap(closed, {}), {0.5, 0.5}));
}

}  // namespace
}  // namespace mrslam::decide
