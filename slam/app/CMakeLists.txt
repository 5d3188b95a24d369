# mrslam-slam: the per-robot SLAM process (a thin LCM shell around mrslam::slam).
# mrslam_slam_app_config: its `slam:` section reader, which the launcher checks before a run.
add_library(mrslam_slam_app_config slam_config.cc)
target_include_directories(mrslam_slam_app_config PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_slam_app_config PUBLIC mrslam::slam_options)
add_library(mrslam::slam_app_config ALIAS mrslam_slam_app_config)

if(TARGET mrslam_lcmio AND TARGET mrslam_scenario)
  add_executable(mrslam-slam slam_main.cc)
  target_link_libraries(mrslam-slam PRIVATE mrslam::slam_app_config mrslam::slam mrslam::slam_checkpoint mrslam::checkpoint_file mrslam::lcmio
                        mrslam::scenario CLI11::CLI11 yaml-cpp)
endif()
