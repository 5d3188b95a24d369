#include "decide/app/group_builder.h"

#include <set>

namespace mrslam::decide {

std::vector<MapGroup> BuildGroups(const std::vector<std::string>& robots,
                                  const std::map<std::string, OccupancyGrid>& own_maps,
                                  const std::map<std::string, RobotTransform>& transforms,
                                  const OccupancyGrid* merged_map,
                                  const std::string& merged_owner) {
  std::map<std::string, std::vector<std::string>> members;  // group -> robots (name order)
  for (const std::string& r : robots) {
    const auto t = transforms.find(r);
    if (t == transforms.end() || !t->second.valid || t->second.group.empty()) continue;
    if (own_maps.count(r) == 0) continue;
    members[t->second.group].push_back(r);
  }
  std::set<std::string> grouped;
  std::vector<MapGroup> groups;
  int merged_groups = 0;
  for (const auto& [name, list] : members) merged_groups += list.size() >= 2 ? 1 : 0;
  for (const auto& [name, list] : members) {
    if (list.size() < 2) continue;  // merged with nobody (yet)
    MapGroup group;
    group.name = name;
    std::vector<PlacedGrid> placed;
    for (const std::string& r : list) {
      group.members.push_back({r, transforms.at(r).map_to_global, &own_maps.at(r)});
      placed.push_back({&own_maps.at(r), transforms.at(r).map_to_global});
      grouped.insert(r);
    }
    const bool merged_is_ours =
        merged_map != nullptr && !merged_map->empty() &&
        (merged_owner == name ||
         (merged_groups == 1 && (merged_owner.empty() || merged_owner == "MERGED")));
    if (merged_is_ours) {
      group.grid = *merged_map;
    } else {
      group.grid = ComposeGrids(placed, own_maps.at(list.front()).resolution());
    }
    groups.push_back(std::move(group));
  }
  for (const std::string& r : robots) {
    if (grouped.count(r) || own_maps.count(r) == 0) continue;
    groups.push_back(MapGroup{r, own_maps.at(r), {{r, Rigid2::Identity(), &own_maps.at(r)}}});
  }
  return groups;
}

}  // namespace mrslam::decide
