# Evaluation helpers (routes through floor plans, wall distance field), shared by the
# benchmark and the process test.
add_library(mrslam_slam_eval STATIC route_planner.cc trajectory_metrics.cc)
target_include_directories(mrslam_slam_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_slam_eval PUBLIC mrslam::common Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
add_library(mrslam::slam_eval ALIAS mrslam_slam_eval)

# mrslam-bench-slam: SLAM accuracy and per-scan time on routes through simulated buildings.
if(TARGET mrslam_sim_world)
  add_executable(mrslam-bench-slam bench_slam.cc log_cases.cc)
  target_link_libraries(mrslam-bench-slam PRIVATE mrslam::slam mrslam::slam_eval mrslam::datasets
                        mrslam::sim_world mrslam::common CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_definitions(mrslam-bench-slam PRIVATE MRSLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
