# slam area: unit tests of the SLAM library on synthetic rooms, the map codec, and the
# process over LCM with the simulator.
add_library(mrslam_slam_test_world STATIC synthetic_world.cc)
target_link_libraries(mrslam_slam_test_world PUBLIC mrslam::slam)

mrslam_add_catch_test(slam_tests slam
  SOURCES
    log_odds_grid_test.cc
    line_landmarks_test.cc
    loop_closure_test.cc
    multi_resolution_map_test.cc
    pose_graph_test.cc
    scan_matcher_test.cc
    scan_line_smoother_test.cc
    scan_to_scan_matcher_test.cc
    slam_processor_test.cc
    map_codec_test.cc
    moving_obstacle_test.cc
  LIBS mrslam_slam_test_world mrslam::slam mrslam::common)

if(TARGET mrslam-slam AND TARGET mrslam-sim)
  mrslam_add_catch_test(slam_process_test slam
    SOURCES slam_process_test.cc
    LIBS mrslam::slam_eval mrslam::lcmio mrslam::scenario mrslam::common
    NETNS)
  add_dependencies(slam_process_test mrslam-slam mrslam-sim)
endif()
