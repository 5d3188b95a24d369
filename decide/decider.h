#ifndef MRSLAM_DECIDE_DECIDER_H_
#define MRSLAM_DECIDE_DECIDER_H_

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/rigid2.h"
#include "decide/decision.h"
#include "decide/exploration_monitor.h"
#include "decide/frontier_finder.h"
#include "decide/frontier_viewpoint.h"
#include "decide/map_group.h"
#include "nav/cost_map.h"
#include "nav/grid_planner.h"

namespace mrslam::decide {

struct DeciderOptions {
  Policy policy = Policy::kPaper;
  nav::CostMapOptions cost_map;
  nav::GridPlannerOptions planner;
  FrontierOptions frontiers;
  DecisionOptions decision;
  ExplorationMonitorOptions end;
  double status_timeout_s = 5.0;  // a robot silent this long is treated as in failure
  double order_settle_s = 2.0;    // a fresh order counts as followed until the status shows it
  // Frontiers this close to a target a robot gave up on are skipped: after the first give-up
  // by that robot only, for blacklist_ttl_s (it may have been another robot in the way; the
  // others, coming from elsewhere, may take it at once), for everyone and for good after the
  // second give-up (by any robot). Frontiers skipped for now still hold up the end.
  double blacklist_radius_m = 0.6;
  double blacklist_ttl_s = 45.0;
  // A target that was reached but is still a frontier this long after is unobservable from
  // there and is skipped too.
  double revisit_grace_s = 6.0;
  // Occupied cells within this distance of a live robot are treated as free for frontiers
  // and path costs: robots map each other as obstacles, and in a merged map (where a wall
  // wins) two robots side by side in a dead end would otherwise wall each other in. Just
  // over the Kobuki's radius (0.177 m), so that walls the robot is not touching stay.
  double clear_robot_footprint_m = 0.23;
  // The same along the last this many metres of each live robot's own path, where its own
  // map has the cells free (ClearTrail): its disc went there, so a teammate's wall cells on
  // it are misplaced (maps merged a few centimetres off, or the robot itself seen as an
  // obstacle), and must not shut the robot in where it came in. 0: only around where the
  // robots are.
  double clear_robot_trail_m = 0.0;
  // A decision-maker that starts while the robots are under way (a restart) adopts the
  // target each robot's first status says it is following, and keeps it this long: its
  // picture of the maps and groups is still incomplete, and the team should not all be sent
  // elsewhere at once.
  double adopt_grace_s = 3.0;
  // A robot that can reach none of its group's frontiers is costed again with its disc this
  // much smaller, as its navigator plans when no path fits (NavigatorOptions); 0: never.
  double relaxed_clearance_m = 0.05;
  // With narrow_view_range_m > 0, a frontier the disc cannot reach (too narrow) is offered
  // at the nearest place the disc reaches from which a laser sees it within that range
  // (FindViewpoint), once the group has no other frontier; one that such a visit did not
  // reveal is left as unobservable. Off by default: the pockets it reveals are small and far
  // apart, so it lengthens runs much more than it adds coverage (docs/decisions.md).
  double narrow_view_range_m = 0.0;
  // A frontier too narrow in the group's map is offered to a robot whose own map reaches it
  // through known space, at that map's path cost: the navigator plans on the robot's own map,
  // where a door is as wide as the robot saw it, while the group map lays its members' walls
  // over each other, and a few centimetres of drift between two copies of a door frame can
  // narrow it below the disc. Off by default: on ut_gdc3_despeckled (tuning) the run went on
  // past its old end with a robot switching between two such targets (docs/decisions.md).
  bool narrow_through_own_maps = false;
};

// The navigator's report of a robot (robot_status_t), in its own map frame.
struct RobotReport {
  NavState state = NavState::kStopped;
  double drest = 0.0;
  double mapkno = 0.0;
  double dtrav = 0.0;
  bool has_target = false;
  int64_t target_id = -1;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  // What became of target_id: once it is over (no target), a reached or given-up target is
  // remembered for the blacklist, and a cancelled one is simply dropped.
  nav::TargetOutcome outcome = nav::TargetOutcome::kNone;
};

// An order for one robot, in that robot's own map frame.
struct TargetCommand {
  std::string robot;
  int64_t target_id = -1;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  bool cancel = false;
  Branch branch = Branch::kNoFrontier;
};

// Why a frontier that is still in the map is offered to no robot.
enum class LeftReason {
  kGaveUpNoPath,      // given up twice (by any robots): the navigator found no path
  kGaveUpNoProgress,  // given up twice: the robot made no progress towards it
  kUnobservable,      // reached, and still a frontier revisit_grace_s later
  kNoPath,            // found, but no live robot's wavefront reaches its target
  kTooNarrow,         // its free space joins a robot's only through gaps the disc does not fit,
                      // even with relaxed clearance
};
const char* LeftReasonName(LeftReason reason);  // "gave_up_no_path", ..., "too_narrow"

struct LeftFrontier {
  Frontier frontier;
  LeftReason reason = LeftReason::kNoPath;
};

struct GroupFrontiers {
  std::string group;
  std::vector<Frontier> frontiers;  // group frame: the ones offered (held-back ones included)
  // Group frame: the ones no robot is sent to, and why. Frontiers too narrow for the disc are
  // only looked for in a round where the group has no other frontier (the end is near), so
  // that a round costs no second search while there is work.
  std::vector<LeftFrontier> left;
};

struct RoundResult {
  std::vector<TargetCommand> commands;
  std::vector<GroupFrontiers> frontiers;
  int num_frontiers = 0;  // reachable and not blacklisted for good (held-back ones count)
  int num_groups = 0;
  double known_area_m2 = 0.0;
  bool finished = false;
  std::string reason;
};

// The decision-maker of the whole team, without LCM: fed with statuses, poses and the current
// groups (merged maps with their members' transforms, or robots alone with their own maps),
// it finds the frontiers of every group, runs the chosen policy and turns its orders into
// targets in each robot's own map frame. It also keeps the blacklist and detects the end.
class Decider {
 public:
  Decider(std::vector<std::string> robots, const DeciderOptions& options = {});

  void ReportStatus(const std::string& robot, const RobotReport& report, double time_s);
  void ReportPose(const std::string& robot, const Rigid2& pose_in_own_map, double time_s);

  // One decision round. Robots that belong to no group (no map yet) get no orders.
  RoundResult Decide(double time_s, const std::vector<MapGroup>& groups);

  // Whether the robot counts as in failure at time_s: it reported failure, or has been silent
  // for longer than status_timeout_s (never heard: since the first round).
  bool IsFailed(const std::string& robot, double time_s) const;
  // Target ids count on from here (before the first order only). A restarted decision-maker
  // starts past the ids its predecessor handed out, which navigators would take as repeats.
  void StartTargetIdsAt(int64_t first_id) {
    if (next_target_id_ == 1) next_target_id_ = std::max<int64_t>(1, first_id);
  }

  const std::vector<std::string>& robots() const { return robots_; }
  const DeciderOptions& options() const { return options_; }

 private:
  struct RobotRecord {
    std::optional<RobotReport> report;
    double report_time_s = -1.0;
    std::optional<Rigid2> pose;
    // Where it went, own map frame, newest last: kTrailSpacing apart, clear_robot_trail_m
    // in all.
    std::deque<Eigen::Vector2d> trail;
    // The last order sent (own map frame), while it is meant to be followed.
    bool has_order = false;
    int64_t order_id = -1;
    Eigen::Vector2d order_point = Eigen::Vector2d::Zero();
    double order_time_s = -1.0;
    double adopted_until_s = -1.0;  // the order was adopted from the status; kept until then
  };
  struct DroppedTarget {
    std::string robot;
    Eigen::Vector2d point;  // the robot's own map frame
    double time_s;
    nav::TargetOutcome outcome;  // reached or given up
    bool reached() const { return outcome == nav::TargetOutcome::kReached; }
  };
  struct Blocked {
    Eigen::Vector2d point;
    std::string robot;  // empty: for everyone, for good
    LeftReason reason;  // why, when it is for good
  };
  struct GroupWork;
  bool IsFailed(const RobotRecord& record, double time_s) const;
  void LearnFromFirstStatus(const std::string& robot, const RobotReport& report, double time_s,
                            RobotRecord* record);
  // The stages of a round, in order.
  RobotView ViewOf(const MapGroup& group, const GroupMember& member, RobotRecord* record,
                   double time_s) const;
  void ApplyOrder(const GroupMember& member, const RobotRecord& record, double time_s,
                  RobotView* view) const;
  std::vector<GroupWork> BuildViews(double time_s, const std::vector<MapGroup>& groups,
                                    DecisionInput* input, std::vector<std::string>* view_robot,
                                    RoundSummary* summary);
  std::vector<Blocked> BlockedPoints(const MapGroup& group, double time_s) const;
  std::vector<Frontier> DropBlacklisted(std::vector<Frontier> frontiers,
                                        const std::vector<Blocked>& blocked,
                                        std::vector<std::vector<std::string>>* barred,
                                        std::vector<LeftFrontier>* left) const;
  // The frontiers of a group none of whose frontiers fits its robots' discs, found through
  // every free cell instead; clusters that share a cell with one already `known` are skipped.
  // Those a robot can look at from where its disc fits (only with narrow_view_range), with the
  // robots held back from each, go into `observable`; the rest are left as too narrow (or as
  // given up, where blacklisted).
  // Those that a robot's own map reaches (narrow_through_own_maps) go there too, with that
  // map's path cost per robot in `own_map_cost` (per robot of the input; empty for the others).
  struct NarrowFrontiers {
    std::vector<Frontier> observable;
    std::vector<std::vector<std::string>> barred;
    std::vector<std::vector<double>> own_map_cost;  // per observable one
    std::vector<LeftFrontier> left;
  };
  NarrowFrontiers FindNarrowFrontiers(const GroupWork& w, const DecisionInput& input,
                                      const std::vector<Eigen::Vector2d>& seeds,
                                      const std::vector<Blocked>& blocked,
                                      const std::vector<LeftFrontier>& known) const;
  // Path costs (as FillPathCosts's) from each live robot of the group to each target (group
  // frame) on the robot's own map; kUnreachable where that map does not reach it.
  std::vector<std::vector<double>> OwnMapCosts(const GroupWork& w, const DecisionInput& input,
                                               const std::vector<Eigen::Vector2d>& targets) const;
  // Moves the candidates that no live robot reaches, and that are not held back from one that
  // does, from the offered frontiers to the left ones.
  void LeaveUnreached(const std::vector<GroupWork>& work, const DecisionInput& input,
                      const std::vector<bool>& held_back, RoundResult* result) const;
  void AddGroupFrontiers(double time_s, GroupWork* w, DecisionInput* input,
                         RoundResult* result) const;
  // The cost map options with the disc shrunk by relaxed_clearance_m.
  nav::CostMapOptions RelaxedCostMapOptions() const;
  // Path costs of every live robot to its group's candidates; true where a candidate is
  // held back from some robot that could reach it.
  std::vector<bool> FillPathCosts(const std::vector<GroupWork>& work, DecisionInput* input) const;
  std::vector<TargetCommand> ToCommands(double time_s, const std::vector<Order>& orders,
                                        const DecisionInput& input,
                                        const std::vector<std::string>& view_robot,
                                        const std::vector<GroupWork>& work);

  std::vector<std::string> robots_;
  DeciderOptions options_;
  std::map<std::string, RobotRecord> records_;
  std::vector<DroppedTarget> dropped_;
  ExplorationMonitor monitor_;
  int64_t next_target_id_ = 1;
  double start_time_s_ = -1.0;
};

// Frontier exploration of one robot on its own map, without the decision-maker: what a lone
// navigator uses before (or without) any order. Picks the frontier with the best score
// (path cost - size gain, as the paper policy), skipping blacklisted points.
class SoloExplorer {
 public:
  explicit SoloExplorer(const FrontierOptions& frontiers = {}, const DecisionOptions& decision = {},
                        double blacklist_radius_m = 0.6)
      : frontier_options_(frontiers),
        decision_options_(decision),
        blacklist_radius_m_(blacklist_radius_m) {}

  std::optional<Eigen::Vector2d> Choose(const OccupancyGrid& map, const nav::CostMap& cost_map,
                                        const Eigen::Vector2d& position) const;
  void Blacklist(const Eigen::Vector2d& point) { blacklist_.push_back(point); }

 private:
  FrontierOptions frontier_options_;
  DecisionOptions decision_options_;
  double blacklist_radius_m_;
  std::vector<Eigen::Vector2d> blacklist_;
};

}  // namespace mrslam::decide

#endif  // MRSLAM_DECIDE_DECIDER_H_
