# slam: per-robot scan-matching SLAM (library without LCM), its process and benchmark.
add_library(mrslam_slam
  line_landmarks.cc
  log_odds_grid.cc
  loop_closure.cc
  multi_resolution_map.cc
  pose_graph.cc
  scan_matcher.cc
  scan_line_smoother.cc
  scan_to_scan_matcher.cc
  slam_processor.cc)
target_include_directories(mrslam_slam PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_slam PUBLIC mrslam::common Eigen3::Eigen)
add_library(mrslam::slam ALIAS mrslam_slam)

foreach(part app bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
