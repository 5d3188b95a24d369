# mrslam_nav: robot-side navigation (cost map, planner, local controller, navigator). No LCM.
# The mrslam-nav process lives in app/.
add_library(mrslam_nav
  cost_map.cc
  grid_planner.cc
  path_smoother.cc
  local_controller.cc
  map_stats.cc
  reachable_area.cc
  navigator.cc)
target_include_directories(mrslam_nav PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_nav PUBLIC mrslam::common Eigen3::Eigen)
add_library(mrslam::nav ALIAS mrslam_nav)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
