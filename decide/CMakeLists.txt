# mrslam_decide: frontiers, the paper's decision tree and the other policies, groups of merged
# robots, end detection. No LCM. The mrslam-decide process lives in app/, the exploration
# benchmark in bench/.
add_library(mrslam_decide
  frontier_finder.cc
  frontier_viewpoint.cc
  map_group.cc
  decision.cc
  exploration_monitor.cc
  decider.cc)
target_include_directories(mrslam_decide PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_decide PUBLIC mrslam::nav mrslam::common Eigen3::Eigen)
add_library(mrslam::decide ALIAS mrslam_decide)

foreach(part app bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
