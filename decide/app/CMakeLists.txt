# mrslam-decide: the team's decision-maker (a thin shell around mrslam::decide).
add_library(mrslam_decide_app_lib decide_config.cc group_builder.cc status_report.cc)
target_include_directories(mrslam_decide_app_lib PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_decide_app_lib PUBLIC mrslam::decide mrslam::scenario mrslam::lcmtypes
  yaml-cpp)

add_executable(mrslam-decide decide_main.cc)
target_link_libraries(mrslam-decide PRIVATE mrslam_decide_app_lib mrslam::lcmio mrslam::lcmtypes
  CLI11::CLI11)
