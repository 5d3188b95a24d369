#include "decide/decider.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace mrslam::decide {
namespace {

// Path costs as the navigator plans: the wavefront with the disc, and for a robot that
// reaches none of the targets, again with the relaxed clearance. `relaxed_map` gives that
// cost map when it is first needed, or null when there is none to try.
template <typename RelaxedMap>
void NavigatorWavefront(const nav::CostMap& disc_map, RelaxedMap relaxed_map,
                        const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& targets,
                        const nav::GridPlannerOptions& wavefront, nav::DistanceField* field) {
  nav::ComputeDistanceField(disc_map, from, wavefront, &targets, field);
  const bool reaches_none = std::none_of(
      targets.begin(), targets.end(), [&](const auto& t) { return std::isfinite(field->At(t)); });
  if (!reaches_none || targets.empty()) return;
  if (const nav::CostMap* relaxed = relaxed_map()) {
    nav::ComputeDistanceField(*relaxed, from, wavefront, &targets, field);
  }
}

}  // namespace

const char* LeftReasonName(LeftReason reason) {
  switch (reason) {
    case LeftReason::kGaveUpNoPath:
      return "gave_up_no_path";
    case LeftReason::kGaveUpNoProgress:
      return "gave_up_no_progress";
    case LeftReason::kUnobservable:
      return "unobservable";
    case LeftReason::kNoPath:
      return "no_path";
    case LeftReason::kTooNarrow:
      return "too_narrow";
  }
  return "unknown";
}

Decider::Decider(std::vector<std::string> robots, const DeciderOptions& options)
    : robots_(std::move(robots)), options_(options), monitor_(options.end) {
  for (const std::string& r : robots_) records_[r];
}

bool Decider::IsFailed(const RobotRecord& record, double time_s) const {
  if (!record.report)
    return start_time_s_ >= 0.0 && time_s - start_time_s_ > options_.status_timeout_s;
  if (record.report->state == NavState::kFailure) return true;
  return time_s - record.report_time_s > options_.status_timeout_s;
}

bool Decider::IsFailed(const std::string& robot, double time_s) const {
  const auto it = records_.find(robot);
  return it != records_.end() && IsFailed(it->second, time_s);
}

void Decider::ReportStatus(const std::string& robot, const RobotReport& report, double time_s) {
  auto it = records_.find(robot);
  if (it == records_.end()) return;
  RobotRecord& record = it->second;
  if (!record.report && !record.has_order) LearnFromFirstStatus(robot, report, time_s, &record);
  // The order we sent is over: remember where, so that it is not handed out again.
  if (record.has_order && !report.has_target && report.target_id == record.order_id) {
    switch (report.outcome) {
      case nav::TargetOutcome::kReached:
      case nav::TargetOutcome::kGaveUpNoPath:
      case nav::TargetOutcome::kGaveUpNoProgress:
        dropped_.push_back({robot, record.order_point, time_s, report.outcome});
        record.has_order = false;
        break;
      case nav::TargetOutcome::kCancelled:
        record.has_order = false;
        break;
      case nav::TargetOutcome::kNone:
      case nav::TargetOutcome::kActive:
        break;  // not over yet as far as the navigator says
    }
  }
  record.report = report;
  record.report_time_s = time_s;
}

// A decision-maker that starts while the robots are under way (a restart) takes over what
// their navigators say, so that the plan survives it: a followed target becomes its order,
// kept for adopt_grace_s; a reached or given-up one is remembered for the blacklist.
void Decider::LearnFromFirstStatus(const std::string& robot, const RobotReport& report,
                                   double time_s, RobotRecord* record) {
  if (report.state == NavState::kFailure) return;
  if (report.has_target && report.outcome == nav::TargetOutcome::kActive) {
    record->has_order = true;
    record->order_id = report.target_id;
    record->order_point = report.target;
    record->order_time_s = time_s;
    record->adopted_until_s = time_s + options_.adopt_grace_s;
  } else if (!report.has_target &&
             (report.outcome == nav::TargetOutcome::kReached || nav::GaveUp(report.outcome))) {
    dropped_.push_back({robot, report.target, time_s, report.outcome});
  }
}

void Decider::ReportPose(const std::string& robot, const Rigid2& pose_in_own_map, double) {
  auto it = records_.find(robot);
  if (it == records_.end()) return;
  RobotRecord& record = it->second;
  record.pose = pose_in_own_map;
  if (options_.clear_robot_trail_m <= 0.0) return;
  // Points half a footprint apart leave no gap in the cleared band between them.
  const double spacing = 0.5 * options_.clear_robot_footprint_m;
  const Eigen::Vector2d& p = pose_in_own_map.translation();
  if (!record.trail.empty() && (record.trail.back() - p).norm() < spacing) return;
  record.trail.push_back(p);
  const size_t max_points = static_cast<size_t>(std::ceil(options_.clear_robot_trail_m / spacing));
  while (record.trail.size() > max_points) record.trail.pop_front();
}

// A group's share of the round: its robots' views, its candidates and its cost map.
struct Decider::GroupWork {
  const MapGroup* group;
  std::vector<int> views;  // indices into input.robots
  int first_candidate = 0;
  int num_candidates = 0;
  OccupancyGrid grid;  // the group's map with the robots' footprints cleared
  nav::CostMap cost_map;
  bool relaxed = false;  // cost_map has relaxed clearance already: no frontier fitted the disc
  std::vector<uint8_t> reached;  // cells the disc search reached; only with narrow_view_range
  struct Trail {
    const std::deque<Eigen::Vector2d>* points;  // own map frame; the record's, unchanged in a round
    const GroupMember* member;
  };
  std::vector<Trail> trails;                     // the live robots'
  std::vector<std::vector<std::string>> barred;  // per candidate: robots held back from it
  // Per candidate: its path cost per robot of the input on their own maps, where the group's
  // map does not reach it (FindNarrowFrontiers); empty: the group map's wavefront decides.
  std::vector<std::vector<double>> own_map_cost;
};

RobotView Decider::ViewOf(const MapGroup& group, const GroupMember& member, RobotRecord* record,
                          double time_s) const {
  RobotView view;
  view.name = member.robot;
  view.group = group.name;
  view.position = member.map_to_group * record->pose->translation();
  const bool failed = IsFailed(*record, time_s);
  if (failed) {
    view.state = NavState::kFailure;
    record->has_order = false;  // its target goes back to the pool
  } else if (record->report) {
    view.state = record->report->state;
    view.drest = record->report->drest;
    view.mapkno = record->report->mapkno;
    view.dtrav = record->report->dtrav;
    if (record->report->has_target) {
      view.has_target = true;
      view.target = member.map_to_group * record->report->target;
    }
  } else {
    view.state = NavState::kPause;  // alive but not reporting yet
  }
  if (!failed) ApplyOrder(member, *record, time_s, &view);
  return view;
}

// The order held for a live robot, over what its status says (which may lag behind it).
void Decider::ApplyOrder(const GroupMember& member, const RobotRecord& record, double time_s,
                         RobotView* view) const {
  if (!record.has_order) return;
  const RobotReport* report = record.report ? &*record.report : nullptr;
  const bool reported = report != nullptr && report->target_id == record.order_id;
  const Eigen::Vector2d order = member.map_to_group * record.order_point;
  // An order just sent counts as followed until the status catches up with it. So does one
  // the navigator never took: without a target it has lost it (a dropped message, or a
  // restarted navigator), and kept, the order is sent again as it stands.
  const bool settling = !reported && time_s - record.order_time_s < options_.order_settle_s;
  const bool lost = !reported && !settling && report != nullptr && !report->has_target;
  if (settling || lost) {
    if (settling || view->state == NavState::kStopped) view->state = NavState::kOperation;
    view->has_target = true;
    view->target = order;
    return;
  }
  if (view->has_target) view->target = order;
  // An adopted target the robot still follows is its own for now, as a paused robot's.
  if (reported && report->has_target && time_s < record.adopted_until_s) {
    view->state = NavState::kPause;
  }
}

std::vector<Decider::GroupWork> Decider::BuildViews(double time_s,
                                                    const std::vector<MapGroup>& groups,
                                                    DecisionInput* input,
                                                    std::vector<std::string>* view_robot,
                                                    RoundSummary* summary) {
  std::vector<GroupWork> work;
  for (const MapGroup& group : groups) {
    if (group.grid.empty()) continue;
    GroupWork w{&group, {}, 0, 0, {}, {}, false, {}, {}, {}, {}};
    for (const GroupMember& member : group.members) {
      auto it = records_.find(member.robot);
      if (it == records_.end()) continue;
      RobotRecord& record = it->second;
      if (!record.pose) continue;
      RobotView view = ViewOf(group, member, &record, time_s);
      if (view.state != NavState::kFailure) {
        ++summary->live_robots_with_maps;
        if (!record.trail.empty()) {
          w.trails.push_back({&record.trail, &member});
        }
      }
      w.views.push_back(static_cast<int>(input->robots.size()));
      input->robots.push_back(std::move(view));
      view_robot->push_back(member.robot);
    }
    work.push_back(std::move(w));
  }
  return work;
}

// Blacklist: targets given up on, and reached targets that stayed frontiers. A first give-up
// bars the frontier only for the robot that gave up (another robot, coming from elsewhere, may
// well get there), for blacklist_ttl_s; a second give-up, or a reached target that stayed a
// frontier, drops it for everyone.
std::vector<Decider::Blocked> Decider::BlockedPoints(const MapGroup& group, double time_s) const {
  std::vector<Blocked> blocked;
  for (const DroppedTarget& d : dropped_) {
    const GroupMember* member = group.Find(d.robot);
    if (member == nullptr) continue;
    const Eigen::Vector2d p = member->map_to_group * d.point;
    if (d.reached()) {
      if (time_s - d.time_s >= options_.revisit_grace_s) {
        blocked.push_back({p, "", LeftReason::kUnobservable});
      }
      continue;
    }
    int strikes = 0;
    for (const DroppedTarget& e : dropped_) {
      const GroupMember* other = group.Find(e.robot);
      if (e.reached() || other == nullptr) continue;
      if ((other->map_to_group * e.point - p).norm() <= options_.blacklist_radius_m) ++strikes;
    }
    const LeftReason reason = d.outcome == nav::TargetOutcome::kGaveUpNoPath
                                  ? LeftReason::kGaveUpNoPath
                                  : LeftReason::kGaveUpNoProgress;
    if (strikes >= 2) {
      blocked.push_back({p, "", reason});
    } else if (time_s - d.time_s < options_.blacklist_ttl_s) {
      blocked.push_back({p, d.robot, reason});
    }
  }
  return blocked;
}

// Drops the frontiers blocked for everyone into `left`, with the latest such block's reason;
// `barred` gets, per kept frontier, the robots held back from it.
std::vector<Frontier> Decider::DropBlacklisted(std::vector<Frontier> frontiers,
                                               const std::vector<Blocked>& blocked,
                                               std::vector<std::vector<std::string>>* barred,
                                               std::vector<LeftFrontier>* left) const {
  std::vector<Frontier> kept;
  for (Frontier& f : frontiers) {
    const Blocked* permanent = nullptr;
    std::vector<std::string> robots;
    for (const Blocked& b : blocked) {
      if ((f.target - b.point).norm() > options_.blacklist_radius_m) continue;
      if (b.robot.empty()) permanent = &b;  // the latest: dropped_ is in time order
      robots.push_back(b.robot);
    }
    if (permanent != nullptr) {
      left->push_back({std::move(f), permanent->reason});
      continue;
    }
    kept.push_back(std::move(f));
    barred->push_back(std::move(robots));
  }
  return kept;
}

void Decider::AddGroupFrontiers(double time_s, GroupWork* w, DecisionInput* input,
                                RoundResult* result) const {
  const MapGroup& group = *w->group;
  std::vector<Eigen::Vector2d> seeds;
  for (const int v : w->views) {
    if (input->robots[v].state != NavState::kFailure) seeds.push_back(input->robots[v].position);
  }
  w->grid = nav::FreeOccupiedNear(group.grid, seeds, options_.clear_robot_footprint_m);
  for (const GroupWork::Trail& trail : w->trails) {
    ClearTrail(*trail.points, trail.member->map_to_group, trail.member->own_map,
               options_.clear_robot_footprint_m, options_.frontiers.occupied_threshold, &w->grid);
  }
  const OccupancyGrid& grid = w->grid;
  w->cost_map = nav::BuildCostMap(grid, options_.cost_map);
  std::vector<uint8_t>* reached = options_.narrow_view_range_m > 0.0 ? &w->reached : nullptr;
  std::vector<Frontier> found =
      FindFrontiers(grid, seeds, options_.frontiers, &w->cost_map, reached);
  if (found.empty() && options_.relaxed_clearance_m > 0.0) {
    // None fits the disc: the navigators' relaxed clearance may still get there.
    w->cost_map = nav::BuildCostMap(grid, RelaxedCostMapOptions());
    w->relaxed = true;
    found = FindFrontiers(grid, seeds, options_.frontiers, &w->cost_map, reached);
  }
  const std::vector<Blocked> blocked = BlockedPoints(group, time_s);
  GroupFrontiers published{group.name, {}, {}};
  std::vector<Frontier> frontiers =
      DropBlacklisted(std::move(found), blocked, &w->barred, &published.left);
  if (frontiers.empty()) {
    NarrowFrontiers narrow = FindNarrowFrontiers(*w, *input, seeds, blocked, published.left);
    for (LeftFrontier& f : narrow.left) published.left.push_back(std::move(f));
    frontiers = std::move(narrow.observable);
    w->barred = std::move(narrow.barred);
    w->own_map_cost = std::move(narrow.own_map_cost);
  }
  w->first_candidate = static_cast<int>(input->candidates.size());
  for (const Frontier& f : frontiers) {
    Candidate c;
    c.group = group.name;
    c.point = f.target;
    c.size_m = f.size_m;
    c.cells.reserve(f.cells.size());
    for (const Eigen::Vector2i& cell : f.cells) {
      c.cells.push_back(group.grid.geometry.CellCenter(cell.x(), cell.y()));
    }
    input->candidates.push_back(std::move(c));
  }
  w->num_candidates = static_cast<int>(frontiers.size());
  published.frontiers = std::move(frontiers);
  result->frontiers.push_back(std::move(published));
  const CellCounts counts = CountCells(group.grid);
  result->known_area_m2 += static_cast<double>(counts.free + counts.occupied) *
                           group.grid.resolution() * group.grid.resolution();
}

Decider::NarrowFrontiers Decider::FindNarrowFrontiers(
    const GroupWork& w, const DecisionInput& input, const std::vector<Eigen::Vector2d>& seeds,
    const std::vector<Blocked>& blocked, const std::vector<LeftFrontier>& known) const {
  // The search through every free cell finds the clusters the disc search found again:
  // those already known keep their reason.
  const int width = w.grid.width();
  std::vector<bool> known_cell(static_cast<size_t>(width) * w.grid.height(), false);
  for (const LeftFrontier& f : known) {
    for (const Eigen::Vector2i& c : f.frontier.cells) known_cell[c.y() * width + c.x()] = true;
  }
  ViewpointOptions view_options;
  view_options.range_m = options_.narrow_view_range_m;
  view_options.occupied_threshold = options_.frontiers.occupied_threshold;
  // Those a robot can look at are sent to where it can see them from, and blacklisted there
  // when that did not reveal them.
  std::vector<Frontier> observable, hidden;
  for (Frontier& f : FindFrontiers(w.grid, seeds, options_.frontiers)) {
    const bool seen = std::any_of(f.cells.begin(), f.cells.end(), [&](const Eigen::Vector2i& c) {
      return known_cell[c.y() * width + c.x()];
    });
    if (seen) continue;
    const std::optional<Eigen::Vector2i> view =
        w.reached.empty() ? std::nullopt : FindViewpoint(w.grid, w.reached, f, view_options);
    if (!view) {
      hidden.push_back(std::move(f));
      continue;
    }
    f.target_cell = *view;
    f.target = w.grid.geometry.CellCenter(view->x(), view->y());
    observable.push_back(std::move(f));
  }
  NarrowFrontiers narrow;
  narrow.observable = DropBlacklisted(std::move(observable), blocked, &narrow.barred, &narrow.left);
  narrow.own_map_cost.resize(narrow.observable.size());
  std::vector<std::vector<std::string>> hidden_barred;
  hidden = DropBlacklisted(std::move(hidden), blocked, &hidden_barred, &narrow.left);
  std::vector<std::vector<double>> own_cost;  // per robot, per hidden frontier
  if (options_.narrow_through_own_maps && !hidden.empty()) {
    std::vector<Eigen::Vector2d> targets;
    for (const Frontier& f : hidden) targets.push_back(f.target);
    own_cost = OwnMapCosts(w, input, targets);
  }
  for (size_t i = 0; i < hidden.size(); ++i) {
    std::vector<double> costs;
    for (const std::vector<double>& robot : own_cost) costs.push_back(robot[i]);
    if (std::none_of(costs.begin(), costs.end(), [](double c) { return std::isfinite(c); })) {
      narrow.left.push_back({std::move(hidden[i]), LeftReason::kTooNarrow});
      continue;
    }
    narrow.observable.push_back(std::move(hidden[i]));
    narrow.barred.push_back(std::move(hidden_barred[i]));
    narrow.own_map_cost.push_back(std::move(costs));
  }
  return narrow;
}

std::vector<std::vector<double>> Decider::OwnMapCosts(
    const GroupWork& w, const DecisionInput& input,
    const std::vector<Eigen::Vector2d>& targets) const {
  std::vector<std::vector<double>> costs(input.robots.size(),
                                         std::vector<double>(targets.size(), kUnreachable));
  nav::GridPlannerOptions wavefront = options_.planner;
  wavefront.allow_unknown = false;  // as FillPathCosts: through known space
  for (const int v : w.views) {
    const RobotView& robot = input.robots[v];
    const GroupMember* member = w.group->Find(robot.name);
    if (robot.state == NavState::kFailure || !member || !member->own_map) continue;
    const Rigid2 group_to_own = member->map_to_group.inverse();
    const Eigen::Vector2d position = group_to_own * robot.position;
    const OccupancyGrid grid =
        nav::FreeOccupiedNear(*member->own_map, {position}, options_.clear_robot_footprint_m);
    std::vector<Eigen::Vector2d> own_targets;
    for (const Eigen::Vector2d& t : targets) own_targets.push_back(group_to_own * t);
    std::optional<nav::CostMap> relaxed;
    const auto relaxed_map = [&]() -> const nav::CostMap* {
      if (options_.relaxed_clearance_m <= 0.0) return nullptr;
      relaxed = nav::BuildCostMap(grid, RelaxedCostMapOptions());
      return &*relaxed;
    };
    nav::DistanceField field;
    NavigatorWavefront(nav::BuildCostMap(grid, options_.cost_map), relaxed_map, position,
                       own_targets, wavefront, &field);
    for (size_t k = 0; k < own_targets.size(); ++k) {
      const float cost = field.At(own_targets[k]);
      if (std::isfinite(cost)) costs[v][k] = cost;
    }
  }
  return costs;
}

void Decider::LeaveUnreached(const std::vector<GroupWork>& work, const DecisionInput& input,
                             const std::vector<bool>& held_back, RoundResult* result) const {
  for (size_t g = 0; g < work.size(); ++g) {
    const GroupWork& w = work[g];
    GroupFrontiers& published = result->frontiers[g];
    std::vector<Frontier> offered;
    for (int i = 0; i < w.num_candidates; ++i) {
      const int c = w.first_candidate + i;
      bool reached = held_back[c];
      for (size_t v = 0; v < input.robots.size() && !reached; ++v) {
        reached = std::isfinite(input.cost[v][c]);
      }
      if (reached) {
        offered.push_back(std::move(published.frontiers[i]));
      } else {
        published.left.push_back({std::move(published.frontiers[i]), LeftReason::kNoPath});
      }
    }
    published.frontiers = std::move(offered);
  }
}

nav::CostMapOptions Decider::RelaxedCostMapOptions() const {
  return nav::WithRelaxedClearance(options_.cost_map, options_.relaxed_clearance_m);
}

std::vector<bool> Decider::FillPathCosts(const std::vector<GroupWork>& work,
                                         DecisionInput* input) const {
  input->cost.assign(input->robots.size(),
                     std::vector<double>(input->candidates.size(), kUnreachable));
  nav::GridPlannerOptions wavefront = options_.planner;
  wavefront.allow_unknown = false;  // frontiers are reached through known space
  std::vector<bool> held_back(input->candidates.size(), false);
  nav::DistanceField field;  // one for every robot's wavefront: its storage is reused
  for (const GroupWork& w : work) {
    std::vector<Eigen::Vector2d> targets;
    for (int c = w.first_candidate; c < w.first_candidate + w.num_candidates; ++c) {
      targets.push_back(input->candidates[c].point);
    }
    std::optional<nav::CostMap> relaxed;  // built for the first robot that needs it
    for (const int v : w.views) {
      const RobotView& robot = input->robots[v];
      if (robot.state == NavState::kFailure) continue;
      const auto relaxed_map = [&]() -> const nav::CostMap* {
        if (w.relaxed || options_.relaxed_clearance_m <= 0.0) return nullptr;
        if (!relaxed) relaxed = nav::BuildCostMap(w.grid, RelaxedCostMapOptions());
        return &*relaxed;
      };
      NavigatorWavefront(w.cost_map, relaxed_map, robot.position, targets, wavefront, &field);
      for (int c = w.first_candidate; c < w.first_candidate + w.num_candidates; ++c) {
        double& cost = input->cost[v][c];
        const size_t i = static_cast<size_t>(c - w.first_candidate);
        const bool own = i < w.own_map_cost.size() && !w.own_map_cost[i].empty();
        cost = own ? w.own_map_cost[i][v] : field.At(input->candidates[c].point);
        const std::vector<std::string>& barred = w.barred[c - w.first_candidate];
        if (std::isfinite(cost) &&
            std::find(barred.begin(), barred.end(), robot.name) != barred.end()) {
          held_back[c] = true;  // still to be explored: it holds up the end
          cost = kUnreachable;
        }
      }
    }
  }
  return held_back;
}

std::vector<TargetCommand> Decider::ToCommands(double time_s, const std::vector<Order>& orders,
                                               const DecisionInput& input,
                                               const std::vector<std::string>& view_robot,
                                               const std::vector<GroupWork>& work) {
  std::vector<TargetCommand> commands;
  for (size_t v = 0; v < orders.size(); ++v) {
    const Order& order = orders[v];
    const std::string& robot = view_robot[v];
    RobotRecord& record = records_[robot];
    const MapGroup* group = nullptr;
    for (const GroupWork& w : work) {
      if (w.group->name == input.robots[v].group) group = w.group;
    }
    TargetCommand command;
    command.robot = robot;
    command.branch = order.branch;
    switch (order.kind) {
      case OrderKind::kNone:
        continue;
      case OrderKind::kKeep:
        if (!record.has_order) continue;  // it follows a target of its own choosing
        command.target_id = record.order_id;
        command.point = record.order_point;
        if (order.branch == Branch::kPausedSelf && time_s < record.adopted_until_s) {
          command.branch = Branch::kAdopted;
        }
        break;
      case OrderKind::kAssign:
        command.target_id = next_target_id_++;
        command.point = GroupToRobotFrame(*group, robot, input.candidates[order.candidate].point);
        record.has_order = true;
        record.order_id = command.target_id;
        record.order_point = command.point;
        record.order_time_s = time_s;
        record.adopted_until_s = -1.0;
        break;
      case OrderKind::kIdle:
        command.cancel = true;
        command.target_id = record.has_order ? record.order_id : -1;
        record.has_order = false;
        record.adopted_until_s = -1.0;
        break;
    }
    commands.push_back(command);
  }
  return commands;
}

RoundResult Decider::Decide(double time_s, const std::vector<MapGroup>& groups) {
  if (start_time_s_ < 0.0) start_time_s_ = time_s;
  RoundResult result;
  DecisionInput input;
  std::vector<std::string> view_robot;  // robot name per view
  RoundSummary summary;
  summary.time_s = time_s - start_time_s_;
  for (const std::string& r : robots_) {
    if (!IsFailed(records_[r], time_s)) ++summary.live_robots;
  }
  std::vector<GroupWork> work = BuildViews(time_s, groups, &input, &view_robot, &summary);
  // Frontiers and path costs per group.
  for (GroupWork& w : work) AddGroupFrontiers(time_s, &w, &input, &result);
  result.num_groups = static_cast<int>(work.size());
  const std::vector<bool> held_back = FillPathCosts(work, &input);
  LeaveUnreached(work, input, held_back, &result);
  for (const GroupFrontiers& g : result.frontiers) {
    summary.reachable_frontiers += static_cast<int>(g.frontiers.size());
  }
  result.num_frontiers = summary.reachable_frontiers;

  const std::vector<Order> orders = decide::Decide(options_.policy, input, options_.decision);
  result.commands = ToCommands(time_s, orders, input, view_robot, work);
  monitor_.Update(summary);
  result.finished = monitor_.finished();
  result.reason = monitor_.reason();
  return result;
}

std::optional<Eigen::Vector2d> SoloExplorer::Choose(const OccupancyGrid& map,
                                                    const nav::CostMap& cost_map,
                                                    const Eigen::Vector2d& position) const {
  const std::vector<Frontier> frontiers =
      FindFrontiers(map, {position}, frontier_options_, &cost_map);
  if (frontiers.empty()) return std::nullopt;
  std::vector<Eigen::Vector2d> targets;
  for (const Frontier& f : frontiers) targets.push_back(f.target);
  nav::GridPlannerOptions wavefront;
  wavefront.allow_unknown = false;
  const nav::DistanceField field =
      nav::ComputeDistanceField(cost_map, position, wavefront, &targets);
  std::optional<Eigen::Vector2d> best;
  double best_score = 0.0;
  for (const Frontier& f : frontiers) {
    bool blocked = false;
    for (const Eigen::Vector2d& b : blacklist_)
      blocked = blocked || (f.target - b).norm() <= blacklist_radius_m_;
    const double cost = field.At(f.target);
    if (blocked || !std::isfinite(cost)) continue;
    const double score = FrontierScore(cost, f.size_m, decision_options_);
    if (!best || score < best_score) {
      best = f.target;
      best_score = score;
    }
  }
  return best;
}

}  // namespace mrslam::decide
