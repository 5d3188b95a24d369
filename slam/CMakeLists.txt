# slam: per-robot scan-matching SLAM (library without LCM), its process and benchmark.
add_library(mrslam_slam
  line_landmarks.cc
  log_odds_grid.cc
  correlative_search.cc
  loop_closure.cc
  multi_resolution_map.cc
  pose_graph.cc
  scan_matcher.cc
  scan_spacing.cc
  scan_line_smoother.cc
  scan_to_scan_matcher.cc
  slam_processor.cc)
target_include_directories(mrslam_slam PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_slam PUBLIC mrslam::common Eigen3::Eigen)
add_library(mrslam::slam ALIAS mrslam_slam)

# mrslam_slam_options: SlamOptions from a scenario's `slam:` section (slam_options_reader.h).
add_library(mrslam_slam_options slam_options_reader.cc)
target_include_directories(mrslam_slam_options PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_slam_options PUBLIC mrslam::slam mrslam::options_section)
add_library(mrslam::slam_options ALIAS mrslam_slam_options)

# mrslam_slam_checkpoint: the SLAM process's state files (slam_checkpoint.h), apart so that the
# library above does not pull in the checkpoint container for its users.
add_library(mrslam_slam_checkpoint slam_checkpoint.cc)
target_include_directories(mrslam_slam_checkpoint PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_slam_checkpoint PUBLIC mrslam::slam
  PRIVATE mrslam::checkpoint_file)
add_library(mrslam::slam_checkpoint ALIAS mrslam_slam_checkpoint)

foreach(part app bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
