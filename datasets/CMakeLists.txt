# mrslam_datasets: real laser logs (CARMEN), odometry with drift for them, and the offline
# SLAM run on them that `mrslam slam` and `mrslam-bench-slam --logs` share. No LCM here.
add_library(mrslam_datasets
  carmen_log.cc
  drifting_odometry.cc
  offline_slam.cc
  offline_figures_json.cc
  offline_outputs.cc)
target_include_directories(mrslam_datasets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_datasets PUBLIC mrslam::common mrslam::slam mrslam::slam_eval
  mrslam::sim_world Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB ${OpenCV_LIBS})
add_library(mrslam::datasets ALIAS mrslam_datasets)

# mrslam_datasets_play (issue 18, log robots in `mrslam run`): a scenario's log robots (their
# stretches, the reference map) and the log player that mrslam-logplay wraps. No LCM here.
add_library(mrslam_datasets_play log_team.cc log_player.cc reference_map.cc)
target_include_directories(mrslam_datasets_play PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_datasets_play PUBLIC mrslam::datasets mrslam::scenario)
add_library(mrslam::datasets_play ALIAS mrslam_datasets_play)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
