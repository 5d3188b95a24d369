#include "merge/online_merger.h"

#include <algorithm>

namespace mrslam {
namespace merge {
namespace {

double KnownArea(const OccupancyGrid& grid) {
  size_t known = 0;
  for (const int8_t c : grid.cells) known += c != kCellUnknown;
  return static_cast<double>(known) * grid.resolution() * grid.resolution();
}

int ChangedCells(const OccupancyGrid& a, const OccupancyGrid& b, int enough) {
  if (a.width() != b.width() || a.height() != b.height() ||
      (a.geometry.origin - b.geometry.origin).norm() > 1e-9 || a.resolution() != b.resolution()) {
    return enough;
  }
  int changed = 0;
  for (size_t i = 0; i < a.cells.size() && changed < enough; ++i)
    changed += a.cells[i] != b.cells[i];
  return changed;
}

}  // namespace

OnlineMerger::OnlineMerger(std::vector<std::string> robots, const OnlineMergerOptions& options)
    : robots_(std::move(robots)),
      options_(options),
      matcher_(CreateMatcher(options.method)),
      verifier_(options.verification, "verify") {
  std::sort(robots_.begin(), robots_.end());
  robots_.erase(std::unique(robots_.begin(), robots_.end()), robots_.end());
}

bool OnlineMerger::SetMap(const std::string& robot, OccupancyGrid grid) {
  if (std::find(robots_.begin(), robots_.end(), robot) == robots_.end()) return false;
  auto it = maps_.find(robot);
  if (it == maps_.end()) {
    changed_[robot] = true;
    maps_.emplace(robot, std::move(grid));
    return true;
  }
  if (ChangedCells(it->second, grid, options_.min_changed_cells) >= options_.min_changed_cells) {
    changed_[robot] = true;
    it->second = std::move(grid);
  }
  return true;
}

bool OnlineMerger::Due(int64_t utime) const {
  bool any_changed = false;
  for (const auto& kv : changed_) any_changed = any_changed || kv.second;
  if (!any_changed) return false;
  return last_step_utime_ < 0 ||
         utime - last_step_utime_ >= static_cast<int64_t>(options_.period_s * 1e6);
}

MergerCheckpoint OnlineMerger::Checkpoint(int64_t utime) const {
  MergerCheckpoint c;
  c.utime = utime;
  c.last_step_utime = last_step_utime_;
  c.robots = robots_;
  for (const auto& [robot, grid] : maps_) c.maps.push_back({robot, grid, changed_.at(robot)});
  for (const auto& [names, pair] : pairs_) {
    c.pairs.push_back({names.first, names.second, pair.hysteresis.state(), pair.failed_checks,
                       pair.accepted_utime});
  }
  c.robot_accepted_utime = robot_accepted_utime_;
  return c;
}

int OnlineMerger::Restore(const MergerCheckpoint& c) {
  maps_.clear();
  changed_.clear();
  pairs_.clear();
  robot_accepted_utime_.clear();
  // A robot no longer in the team is left out; pairs name groups too, so they are kept.
  const auto in_team = [this](const std::string& robot) {
    return std::find(robots_.begin(), robots_.end(), robot) != robots_.end();
  };
  for (const RobotMapCheckpoint& map : c.maps) {
    if (!in_team(map.robot)) continue;
    maps_[map.robot] = map.grid;
    changed_[map.robot] = true;
  }
  for (const PairCheckpoint& p : c.pairs) {
    PairState& pair =
        pairs_.emplace(std::make_pair(p.first, p.second), PairState(options_.hysteresis))
            .first->second;
    pair.hysteresis.Restore(p.hysteresis);
    pair.failed_checks = p.failed_checks;
    pair.accepted_utime = p.accepted_utime;
  }
  for (const auto& [robot, utime] : c.robot_accepted_utime) {
    if (in_team(robot)) robot_accepted_utime_[robot] = utime;
  }
  last_step_utime_ = c.last_step_utime;
  return static_cast<int>(maps_.size());
}

OnlineMergeOutput OnlineMerger::Step(int64_t utime) {
  last_step_utime_ = utime;
  for (auto& kv : changed_) kv.second = false;
  OnlineMergeOutput out;
  out.utime = utime;
  const std::vector<NamedGrid> named = MapsOldEnough(&out.too_young);
  const PairDecision decision = [this, utime, &out](
                                    const std::string& a, const std::string& b,
                                    const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                                    const FrameEstimate& estimate, Rigid2* transform) {
    return DecidePair(utime, a, b, grid_a, grid_b, estimate, transform, &out.revoked);
  };
  MultiMapMergerOptions merger;
  merger.fusion = options_.fusion;
  merger.largest_overlap_first = options_.largest_overlap_first;
  const HeldPairTransform held = [this, utime, &out](const std::string& a, const std::string& b,
                                                     Rigid2* b_to_a) {
    return HeldRobotTransform(utime, a, b, b_to_a, &out.revoked);
  };
  MultiMergeResult result = MultiMapMerger(*matcher_, merger).Merge(named, decision, held);
  out.attempts = std::move(result.attempts);
  PlaceRobots(result.groups, utime, &out);
  return out;
}

std::vector<NamedGrid> OnlineMerger::MapsOldEnough(std::vector<std::string>* too_young) const {
  std::vector<NamedGrid> named;
  for (const auto& kv : maps_) {
    if (KnownArea(kv.second) < options_.min_known_area_m2) {
      too_young->push_back(kv.first);
      continue;
    }
    named.push_back({kv.first, kv.second});
  }
  return named;
}

bool OnlineMerger::DecidePair(int64_t utime, const std::string& a, const std::string& b,
                              const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                              const FrameEstimate& estimate, Rigid2* transform,
                              std::vector<std::string>* revoked) {
  const auto key = std::make_pair(a, b);
  PairState& pair = pairs_.try_emplace(key, options_.hysteresis).first->second;
  TransformHysteresis& h = pair.hysteresis;
  if (h.Update(estimate.result.accepted, estimate.frame_b_to_a, estimate.result.similarity)) {
    pair.accepted_utime = utime;
  }
  if (!h.has_transform()) return false;
  if (estimate.result.accepted && h.Confirms(estimate.frame_b_to_a)) {
    pair.failed_checks = 0;
  } else if (!RecheckHeldTransform(utime, a + " + " + b, grid_a, grid_b, estimate, &pair,
                                   revoked)) {
    return false;
  }
  *transform = h.transform();
  return true;
}

bool OnlineMerger::RecheckHeldTransform(int64_t utime, const std::string& pair_name,
                                        const OccupancyGrid& grid_a, const OccupancyGrid& grid_b,
                                        const FrameEstimate& estimate, PairState* pair,
                                        std::vector<std::string>* revoked) {
  TransformHysteresis& h = pair->hysteresis;
  const FrameEstimate check = VerifyFrameTransform(verifier_, grid_a, grid_b, h.transform());
  if (check.result.accepted) {
    pair->failed_checks = 0;
    return true;
  }
  if (++pair->failed_checks < options_.revoke_after_failures) return true;
  pair->failed_checks = 0;
  const std::string why = std::string(RejectReasonName(check.result.reason)) +
                          (check.result.detail.empty() ? "" : ", " + check.result.detail);
  if (estimate.result.accepted) {
    // The newest estimate passes every test the held one now fails: take it at once rather
    // than splitting the pair for two rounds.
    h.Replace(estimate.frame_b_to_a, estimate.result.similarity);
    pair->accepted_utime = utime;
    revoked->push_back(pair_name + ": " + why + "; replaced by the newest estimate");
    return true;
  }
  h.Revoke();
  revoked->push_back(pair_name + ": " + why);
  return false;
}

bool OnlineMerger::HeldRobotTransform(int64_t utime, const std::string& robot_a,
                                      const std::string& robot_b, Rigid2* b_to_a,
                                      std::vector<std::string>* revoked) {
  const bool in_order = robot_a < robot_b;
  const auto key = in_order ? std::make_pair(robot_a, robot_b) : std::make_pair(robot_b, robot_a);
  const auto pair = pairs_.find(key);
  if (pair == pairs_.end() || !pair->second.hysteresis.has_transform()) return false;
  const auto first = maps_.find(key.first), second = maps_.find(key.second);
  if (first == maps_.end() || second == maps_.end()) return false;
  // No newer estimate of this pair exists: its robots are matched as parts of groups now.
  if (!RecheckHeldTransform(utime, key.first + " + " + key.second, first->second, second->second,
                            FrameEstimate(), &pair->second, revoked)) {
    return false;
  }
  const Rigid2& held = pair->second.hysteresis.transform();
  *b_to_a = in_order ? held : held.inverse();
  return true;
}

void OnlineMerger::PlaceRobots(const std::vector<MapGroup>& groups, int64_t utime,
                               OnlineMergeOutput* out) {
  // The global map: the largest group, the first by name order among equals.
  const MapGroup* global = nullptr;
  for (const MapGroup& g : groups) {
    if (!global || g.members.size() > global->members.size()) global = &g;
  }
  // Figures of the attempt that brought each robot in.
  std::map<std::string, const PairAttempt*> joined_by;
  for (const PairAttempt& attempt : out->attempts) {
    if (!attempt.merged) continue;
    for (const std::string& member : attempt.members_b) joined_by[member] = &attempt;
  }
  for (const std::string& robot : robots_) {
    RobotPlacement p;
    p.robot = robot;
    for (const MapGroup& g : groups) {
      if (g.member_to_group.count(robot)) p.group = g.name;
    }
    if (global && global->member_to_group.count(robot)) {
      p.valid = true;
      p.to_global = global->member_to_group.at(robot);
      auto it = joined_by.find(robot);
      PlaceInGlobal(it == joined_by.end() ? nullptr : it->second, utime, &p);
    } else {
      robot_accepted_utime_.erase(robot);  // split off (or never merged): starts over
    }
    out->placements.push_back(p);
  }
  if (global) {
    out->global_group = global->name;
    out->merged = global->grid;
  }
}

void OnlineMerger::PlaceInGlobal(const PairAttempt* joined_by, int64_t utime, RobotPlacement* p) {
  const std::string& robot = p->robot;
  if (joined_by) {
    p->similarity = joined_by->estimate.result.similarity;
    p->inliers = joined_by->estimate.result.inliers;
    auto t = pairs_.find({joined_by->map_a, joined_by->map_b});
    if (t != pairs_.end() && t->second.accepted_utime >= 0) {
      robot_accepted_utime_[robot] = t->second.accepted_utime;
    }
  } else {
    p->similarity = 1.0;  // the global frame's own robot
    if (!robot_accepted_utime_.count(robot)) robot_accepted_utime_[robot] = utime;
  }
  p->accepted_utime = robot_accepted_utime_[robot];
}

}  // namespace merge
}  // namespace mrslam
