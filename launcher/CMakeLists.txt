add_library(mrslam_launcher process_group.cc run_monitor.cc run_evaluator.cc laser_coverage.cc
  run_command.cc
  fault_schedule.cc
  monitor_command.cc inject_command.cc plot_axes.cc
  spy_command.cc replay_command.cc report_writer.cc experiment_command.cc log_maps.cc
  slam_command.cc process_sections.cc)
target_include_directories(mrslam_launcher PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_launcher PUBLIC mrslam::scenario mrslam::sim_clock mrslam::lcmio
  mrslam::nav
  nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads ${OpenCV_LIBS})
target_link_libraries(mrslam_launcher PUBLIC mrslam::datasets)  # mrslam slam
target_link_libraries(mrslam_launcher PUBLIC mrslam::datasets_play)  # log robots in mrslam run
# The processes' own section readers, checked before a run starts (process_sections.h).
target_link_libraries(mrslam_launcher PRIVATE mrslam::slam_app_config mrslam::merge_app_config
  mrslam_nav_app_config mrslam_decide_app_lib)
if(TARGET mrslam_render_options)
  target_link_libraries(mrslam_launcher PRIVATE mrslam::render_options)
  target_compile_definitions(mrslam_launcher PRIVATE MRSLAM_HAVE_RENDER_OPTIONS)
endif()

# The version and git hash for `mrslam --version`, refreshed at every build.
set(MRSLAM_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/mrslam_version.h)
add_custom_target(mrslam_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${MRSLAM_VERSION_HEADER}
    -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${MRSLAM_VERSION_HEADER}
  COMMENT "mrslam_version.h")

add_executable(mrslam main.cc)
target_link_libraries(mrslam PRIVATE mrslam_launcher)
add_dependencies(mrslam mrslam_version_header)
target_include_directories(mrslam PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
if(TARGET mrslam_merge_cli)
  target_link_libraries(mrslam PRIVATE mrslam_merge_cli)
  target_compile_definitions(mrslam PRIVATE MRSLAM_HAVE_MERGE_CLI)
endif()
