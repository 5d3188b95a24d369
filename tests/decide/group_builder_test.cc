#include "decide/app/group_builder.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/nav/test_grids.h"

namespace mrslam::decide {
namespace {

std::map<std::string, OccupancyGrid> Maps() {
  return {{"Jade", testing::Room(10, 10)},
          {"Luna", testing::Room(10, 10)},
          {"Mars", testing::Room(10, 10)}};
}

const MapGroup* Named(const std::vector<MapGroup>& groups, const std::string& name) {
  for (const auto& g : groups) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

TEST_CASE("groups: before any merge every robot is a group of its own", "[decide]") {
  auto maps = Maps();
  maps.erase("Mars");  // no map yet: no group
  const auto groups = BuildGroups({"Jade", "Luna", "Mars"}, maps, {}, nullptr, "");
  REQUIRE(groups.size() == 2);
  for (const auto& g : groups) {
    REQUIRE(g.members.size() == 1);
    CHECK(g.members.front().robot == g.name);
    CHECK(g.members.front().map_to_group.translation().norm() == 0.0);
    CHECK(g.grid.width() == 10);
  }
}

TEST_CASE("groups: merged robots share the merged map, the rest stay alone", "[decide]") {
  std::map<std::string, RobotTransform> transforms;
  transforms["Jade"] = {"Jade_Luna", true, Rigid2::Identity()};
  transforms["Luna"] = {"Jade_Luna", true, Rigid2(1.0, 2.0, M_PI / 2)};
  transforms["Mars"] = {"", false, Rigid2()};
  const OccupancyGrid merged = testing::Room(30, 20);
  auto groups = BuildGroups({"Jade", "Luna", "Mars"}, Maps(), transforms, &merged, "Jade_Luna");
  REQUIRE(groups.size() == 2);
  const MapGroup* pair = Named(groups, "Jade_Luna");
  REQUIRE(pair);
  CHECK(pair->grid.width() == 30);
  REQUIRE(pair->Find("Luna"));
  CHECK(pair->Find("Luna")->map_to_group.x() == Approx(1.0));
  CHECK(pair->Find("Luna")->map_to_group.angle() == Approx(M_PI / 2));
  REQUIRE(Named(groups, "Mars"));

  // Without a merged map of that group, the members' maps are composed.
  groups = BuildGroups({"Jade", "Luna", "Mars"}, Maps(), transforms, nullptr, "");
  pair = Named(groups, "Jade_Luna");
  REQUIRE(pair);
  CHECK(pair->grid.width() > 10);  // Luna's rotated, shifted room widens it
  CHECK(pair->grid.height() > 10);
}

TEST_CASE("groups: a group of one valid member is just that robot", "[decide]") {
  std::map<std::string, RobotTransform> transforms;
  transforms["Jade"] = {"Jade_Luna", true, Rigid2::Identity()};
  transforms["Luna"] = {"Jade_Luna", false, Rigid2()};
  const auto groups = BuildGroups({"Jade", "Luna"}, Maps(), transforms, nullptr, "");
  CHECK(groups.size() == 2);
  CHECK(Named(groups, "Jade"));
  CHECK(Named(groups, "Luna"));
}

}  // namespace
}  // namespace mrslam::decide
