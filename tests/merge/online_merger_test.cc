#include "merge/online_merger.h"

#include <catch2/catch.hpp>

#include "test_maps.h"

namespace mrslam {
namespace merge {
namespace {

using testing::MakeThreeMaps;
using testing::ThreeMaps;

TEST_CASE("online merger runs on its schedule and places every robot in the global frame") {
  if (testing::TestMapsMissing()) return;
  const ThreeMaps three = MakeThreeMaps();
  OnlineMergerOptions options;
  options.period_s = 2.0;
  OnlineMerger merger({"R3", "R1", "R2"}, options);
  CHECK(merger.robots() == std::vector<std::string>{"R1", "R2", "R3"});
  CHECK_FALSE(merger.Due(0));  // no map yet
  CHECK_FALSE(merger.SetMap("stranger", three.maps[0].grid));
  for (const NamedGrid& m : three.maps) CHECK(merger.SetMap(m.name, m.grid));
  REQUIRE(merger.Due(1000000));
  // The first accepted estimates are held back: a pair needs two in a row. R1 + R3 merge on
  // the second run; the virtual robot R1_R3 is a new pair with R2, which merges on the third.
  const OnlineMergeOutput first = merger.Step(1000000);
  CHECK(first.global_group == "R1");
  for (const PairAttempt& a : first.attempts) CHECK_FALSE(a.merged);
  CHECK(merger.Step(2000000).global_group == "R1_R3");
  const OnlineMergeOutput out = merger.Step(3000000);
  CHECK(out.global_group == "R1_R3_R2");
  REQUIRE(out.placements.size() == 3);
  const Rigid2 source_to_r1 = three.frame_to_source.at("R1").inverse();
  for (const RobotPlacement& p : out.placements) {
    INFO(p.robot);
    CHECK(p.valid);
    CHECK(p.group == "R1_R3_R2");
    const Rigid2 truth = source_to_r1 * three.frame_to_source.at(p.robot);
    CHECK((p.to_global.translation() - truth.translation()).norm() < 0.1);
  }
  CHECK(out.placements[0].accepted_utime == 1000000);  // the global frame's own robot
  CHECK(out.placements[1].accepted_utime == 3000000);  // R2
  CHECK(out.placements[2].accepted_utime == 2000000);  // R3
  CHECK_FALSE(out.merged.empty());
  // Nothing changed: not due, however long we wait.
  CHECK_FALSE(merger.Due(60000000));
  // A republished identical map changes nothing either.
  merger.SetMap("R2", three.maps[1].grid);
  CHECK_FALSE(merger.Due(60000000));
  // A changed map is due only after the period.
  OccupancyGrid grown = three.maps[1].grid;
  for (int i = 0; i < 500; ++i) grown.cells[i] = kCellFree;
  merger.SetMap("R2", grown);
  CHECK_FALSE(merger.Due(4500000));
  CHECK(merger.Due(5000000));
  // The held transforms stay put: hysteresis keeps accepted_utime from the first merge.
  const OnlineMergeOutput again = merger.Step(5000000);
  for (size_t i = 0; i < again.placements.size(); ++i) {
    CHECK(again.placements[i].accepted_utime == out.placements[i].accepted_utime);
  }
}

TEST_CASE("online merger restored from a checkpoint places every robot as before") {
  if (testing::TestMapsMissing()) return;
  const ThreeMaps three = MakeThreeMaps();
  OnlineMergerOptions options;
  OnlineMerger merger({"R1", "R2", "R3"}, options);
  for (const NamedGrid& m : three.maps) merger.SetMap(m.name, m.grid);
  merger.Step(1000000);
  merger.Step(2000000);
  const OnlineMergeOutput before = merger.Step(3000000);
  REQUIRE(before.global_group == "R1_R3_R2");

  // A restarted merger that never hears R2 again (its robot died) still merges its map.
  OnlineMerger restarted({"R1", "R2", "R3"}, options);
  const MergerCheckpoint checkpoint =
      DecodeMergerCheckpoint(EncodeMergerCheckpoint(merger.Checkpoint(3000000)), "test");
  CHECK(restarted.Restore(checkpoint) == 3);
  restarted.SetMap("R1", three.maps[0].grid);
  CHECK_FALSE(restarted.Due(4000000));  // the schedule goes on from the last step
  REQUIRE(restarted.Due(5000000));
  const OnlineMergeOutput after = restarted.Step(5000000);
  CHECK(after.global_group == "R1_R3_R2");
  REQUIRE(after.placements.size() == before.placements.size());
  for (size_t i = 0; i < after.placements.size(); ++i) {
    INFO(after.placements[i].robot);
    CHECK(after.placements[i].valid);
    CHECK(after.placements[i].accepted_utime == before.placements[i].accepted_utime);
    CHECK((after.placements[i].to_global.translation() -
           before.placements[i].to_global.translation())
              .norm() < 1e-9);
    CHECK(after.placements[i].to_global.angle() ==
          Approx(before.placements[i].to_global.angle()).margin(1e-12));
  }
  CHECK(after.merged.cells == before.merged.cells);
}

TEST_CASE("online merger restores only the robots of its own team") {
  if (testing::TestMapsMissing()) return;
  const ThreeMaps three = MakeThreeMaps();
  OnlineMerger merger({"R1", "R2", "R3"}, OnlineMergerOptions{});
  for (const NamedGrid& m : three.maps) merger.SetMap(m.name, m.grid);
  OnlineMerger smaller({"R1", "R3"}, OnlineMergerOptions{});
  CHECK(smaller.Restore(merger.Checkpoint(0)) == 2);
  CHECK(smaller.Checkpoint(0).maps.size() == 2);
}

TEST_CASE("online merger marks robots outside the global map as not placed") {
  if (testing::TestMapsMissing()) return;
  ThreeMaps three = MakeThreeMaps();
  OnlineMerger merger({"R1", "R2", "R3"}, OnlineMergerOptions());
  merger.SetMap("R1", three.maps[0].grid);
  merger.SetMap("R2", three.maps[1].grid);
  const OnlineMergeOutput out = merger.Step(0);
  REQUIRE(out.placements.size() == 3);
  CHECK(out.placements[1].group == "R2");
  CHECK_FALSE(out.placements[2].valid);  // R3 has no map
  CHECK(out.placements[2].group.empty());
}

TEST_CASE("online merger leaves maps that know too little area out") {
  if (testing::TestMapsMissing()) return;
  const ThreeMaps three = MakeThreeMaps();
  OnlineMergerOptions options;
  options.min_known_area_m2 = 8.0;
  OnlineMerger merger({"R1", "R3"}, options);
  merger.SetMap("R1", three.maps[0].grid);
  // 40 x 40 cells of R3 at 0.05 m: 4 m^2 at most.
  merger.SetMap("R3", testing::Window(three.maps[2].grid, 150, 200, 40, 40));
  for (int64_t t : {1000000, 2000000, 3000000}) {
    const OnlineMergeOutput out = merger.Step(t);
    CHECK(out.too_young == std::vector<std::string>{"R3"});
    CHECK(out.attempts.empty());
    CHECK_FALSE(out.placements[1].valid);
  }
  merger.SetMap("R3", three.maps[2].grid);
  merger.Step(4000000);
  const OnlineMergeOutput grown = merger.Step(5000000);
  CHECK(grown.too_young.empty());
  CHECK(grown.placements[1].valid);
}

TEST_CASE("online merger revokes a held transform that the grown maps contradict") {
  if (testing::TestMapsMissing()) return;
  ThreeMaps three = MakeThreeMaps();
  OnlineMergerOptions options;
  options.revoke_after_failures = 2;
  OnlineMerger merger({"R1", "R3"}, options);
  merger.SetMap("R1", three.maps[0].grid);
  merger.SetMap("R3", three.maps[2].grid);
  merger.Step(1000000);
  REQUIRE(merger.Step(2000000).placements[1].valid);

  SECTION("a better estimate replaces it at once") {
    // R3's map frame moves by 3 m (as if its SLAM had re-anchored): the held transform is
    // now wrong by 3 m, and the matcher finds the right one.
    OccupancyGrid moved = three.maps[2].grid;
    moved.geometry.origin += Eigen::Vector2d(3.0, 0.0);
    merger.SetMap("R3", moved);
    const OnlineMergeOutput fail_once = merger.Step(3000000);
    CHECK(fail_once.revoked.empty());
    CHECK(fail_once.placements[1].valid);  // one failed check is not enough
    const OnlineMergeOutput replaced = merger.Step(4000000);
    REQUIRE(replaced.revoked.size() == 1);
    CHECK(replaced.revoked[0].rfind("R1 + R3", 0) == 0);
    CHECK(replaced.revoked[0].find("replaced") != std::string::npos);
    REQUIRE(replaced.placements[1].valid);
    CHECK(replaced.placements[1].accepted_utime == 4000000);
    const Rigid2 truth = three.frame_to_source.at("R1").inverse() * three.frame_to_source.at("R3") *
                         Rigid2(-3.0, 0.0, 0.0);
    CHECK((replaced.placements[1].to_global.translation() - truth.translation()).norm() < 0.1);
  }

  SECTION("with no better estimate the pair splits") {
    // R3's map is now of another part of the building, which R1 never saw.
    merger.SetMap("R3", three.maps[1].grid);
    CHECK(merger.Step(3000000).placements[1].valid);
    const OnlineMergeOutput split = merger.Step(4000000);
    REQUIRE(split.revoked.size() == 1);
    CHECK(split.revoked[0].find("replaced") == std::string::npos);
    CHECK_FALSE(split.placements[1].valid);
    CHECK(split.global_group == "R1");
    CHECK_FALSE(merger.Step(5000000).placements[1].valid);
  }
}

TEST_CASE("online merger keeps a held transform that the grown maps still support") {
  if (testing::TestMapsMissing()) return;
  ThreeMaps three = MakeThreeMaps();
  OnlineMerger merger({"R1", "R3"}, OnlineMergerOptions());
  merger.SetMap("R1", three.maps[0].grid);
  merger.SetMap("R3", three.maps[2].grid);
  merger.Step(1000000);
  const Rigid2 held = merger.Step(2000000).placements[1].to_global;
  // R3 loses part of its map (the matcher may now fail), but what remains still agrees.
  OccupancyGrid cut = three.maps[2].grid;
  for (int y = 0; y < cut.height() / 2; ++y) {
    for (int x = 0; x < cut.width(); ++x) cut.at(x, y) = kCellUnknown;
  }
  merger.SetMap("R3", cut);
  for (int64_t t : {3000000, 4000000, 5000000}) {
    const OnlineMergeOutput out = merger.Step(t);
    CHECK(out.revoked.empty());
    REQUIRE(out.placements[1].valid);
    CHECK((out.placements[1].to_global.translation() - held.translation()).norm() < 1e-9);
  }
}

}  // namespace
}  // namespace merge
}  // namespace mrslam
