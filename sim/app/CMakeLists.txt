# The LCM side shared by the processes that own the run's clock (mrslam-sim, mrslam-logplay):
# the clock server, the sensor channels' publisher, and their shared command line and summary.
add_library(mrslam_sim_lcm clock_owner.cc clock_server.cc sensor_publisher.cc)
target_include_directories(mrslam_sim_lcm PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_sim_lcm PUBLIC mrslam::sim_clock mrslam::lcmio mrslam::scenario
  nlohmann_json::nlohmann_json CLI11::CLI11)
add_library(mrslam::sim_lcm ALIAS mrslam_sim_lcm)

if(NOT TARGET mrslam_sim_world)
  message(STATUS "mrslam-sim: sim/world not built yet")
  return()
endif()
add_executable(mrslam-sim sim_main.cc)
target_link_libraries(mrslam-sim PRIVATE mrslam::scenario mrslam::sim_lcm mrslam::sim_world
  nlohmann_json::nlohmann_json CLI11::CLI11)
