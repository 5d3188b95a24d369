#include "merge/multi_map_merger.h"

#include <algorithm>
#include <set>

namespace mrslam {
namespace merge {

namespace {

int KnownCells(const OccupancyGrid& grid) {
  int known = 0;
  for (const int8_t v : grid.cells) known += v >= 0;
  return known;
}

// The pairs (i < j) of groups not yet failed, in the order they are to be tried.
std::vector<std::pair<size_t, size_t>> PairsToTry(
    const std::vector<MapGroup>& groups,
    const std::set<std::pair<std::string, std::string>>& failed, bool largest_overlap_first) {
  std::vector<int> known(groups.size(), 0);
  if (largest_overlap_first) {
    for (size_t i = 0; i < groups.size(); ++i) known[i] = KnownCells(groups[i].grid);
  }
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i = 0; i < groups.size(); ++i) {
    for (size_t j = i + 1; j < groups.size(); ++j) {
      if (!failed.count(std::make_pair(groups[i].name, groups[j].name))) pairs.emplace_back(i, j);
    }
  }
  if (largest_overlap_first) {
    const auto potential = [&](const std::pair<size_t, size_t>& p) {
      return std::min(known[p.first], known[p.second]);
    };
    std::stable_sort(pairs.begin(), pairs.end(),
                     [&](const auto& x, const auto& y) { return potential(x) > potential(y); });
  }
  return pairs;
}

// The virtual robot "A_B": A's frame, B's members placed by frame_b_to_a.
MapGroup Join(const MapGroup& a, const MapGroup& b, const Rigid2& frame_b_to_a,
              const FusionOptions& fusion) {
  MapGroup joined;
  joined.name = a.name + "_" + b.name;
  joined.members = a.members;
  joined.member_to_group = a.member_to_group;
  for (const std::string& member : b.members) {
    joined.members.push_back(member);
    joined.member_to_group[member] = frame_b_to_a * b.member_to_group.at(member);
  }
  joined.grid = FuseGrids({{&a.grid, Rigid2::Identity()}, {&b.grid, frame_b_to_a}}, fusion);
  return joined;
}

// Group b's frame -> group a's, through a held transform of one member of each; false when
// no such pair holds. Two single robots are their own pair, which the decision already saw.
bool JoinThroughMembers(const MapGroup& a, const MapGroup& b, const HeldPairTransform& held,
                        Rigid2* frame_b_to_a, std::string* through) {
  if (!held || (a.members.size() == 1 && b.members.size() == 1)) return false;
  for (const std::string& member_a : a.members) {
    for (const std::string& member_b : b.members) {
      Rigid2 b_to_a;
      if (!held(member_a, member_b, &b_to_a)) continue;
      *frame_b_to_a =
          a.member_to_group.at(member_a) * b_to_a * b.member_to_group.at(member_b).inverse();
      *through = member_a + " + " + member_b;
      return true;
    }
  }
  return false;
}

}  // namespace

MultiMapMerger::MultiMapMerger(const MapMatcher& matcher, const FusionOptions& fusion)
    : matcher_(matcher) {
  options_.fusion = fusion;
}

MultiMapMerger::MultiMapMerger(const MapMatcher& matcher, const MultiMapMergerOptions& options)
    : matcher_(matcher), options_(options) {}

MultiMergeResult MultiMapMerger::Merge(std::vector<NamedGrid> maps, const PairDecision& decision,
                                       const HeldPairTransform& held) const {
  std::sort(maps.begin(), maps.end(),
            [](const NamedGrid& x, const NamedGrid& y) { return x.name < y.name; });
  MultiMergeResult out;
  std::vector<MapGroup> groups;
  for (NamedGrid& m : maps) {
    MapGroup g;
    g.name = m.name;
    g.members = {m.name};
    g.member_to_group[m.name] = Rigid2::Identity();
    g.grid = std::move(m.grid);
    groups.push_back(std::move(g));
  }
  std::set<std::pair<std::string, std::string>> failed;
  bool merged_any = true;
  while (groups.size() > 1 && merged_any) {
    merged_any = false;
    for (const auto& [i, j] : PairsToTry(groups, failed, options_.largest_overlap_first)) {
      const auto key = std::make_pair(groups[i].name, groups[j].name);
      PairAttempt attempt;
      attempt.map_a = groups[i].name;
      attempt.map_b = groups[j].name;
      attempt.members_b = groups[j].members;
      attempt.estimate = EstimateFrameTransform(matcher_, groups[i].grid, groups[j].grid);
      if (decision) {
        attempt.merged = decision(attempt.map_a, attempt.map_b, groups[i].grid, groups[j].grid,
                                  attempt.estimate, &attempt.frame_b_to_a);
      } else {
        attempt.merged = attempt.estimate.result.accepted;
        attempt.frame_b_to_a = attempt.estimate.frame_b_to_a;
      }
      if (!attempt.merged) {
        attempt.merged = JoinThroughMembers(groups[i], groups[j], held, &attempt.frame_b_to_a,
                                            &attempt.through_pair);
      }
      out.attempts.push_back(attempt);
      if (!attempt.merged) {
        failed.insert(key);
        continue;
      }
      groups[i] = Join(groups[i], groups[j], attempt.frame_b_to_a, options_.fusion);
      groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(j));
      merged_any = true;
      break;  // the scan restarts over the new set of groups
    }
  }
  out.groups = std::move(groups);
  return out;
}

}  // namespace merge
}  // namespace mrslam
