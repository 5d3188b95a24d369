#ifndef MRSLAM_TESTS_RENDER_FAKE_RUN_H_
#define MRSLAM_TESTS_RENDER_FAKE_RUN_H_

#include <Eigen/Core>

// Where render_fake_publisher puts things in the world of scenarios/small.yaml (the right
// room, which the wandering robots do not reach in 12 s), so that render_process_test can
// look for them in final.png. The publisher converts them into the frames the channels use.
namespace mrslam::render::fake_run {

// The merged map (group Jade_Luna, reference robot Luna): a 1 m x 1 m grid whose left half
// (in its frame) is free and right half occupied; this is its centre in the world.
inline const Eigen::Vector2d kMergedCentre(6.0, 1.2);
// A frontier of the group.
inline const Eigen::Vector2d kFrontier(7.0, 4.5);
inline constexpr int kFrontierCells = 10;
// A frontier of the group that no robot is sent to (a crossed ring, centred here).
inline const Eigen::Vector2d kLeftFrontier(7.0, 2.5);
// A point on Jade's planned path (a 1 m segment through it along world x).
inline const Eigen::Vector2d kJadePathMiddle(5.6, 4.3);
// Luna's target.
inline const Eigen::Vector2d kLunaTarget(7.2, 3.5);

}  // namespace mrslam::render::fake_run

#endif  // MRSLAM_TESTS_RENDER_FAKE_RUN_H_
