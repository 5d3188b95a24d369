add_library(mrslam_sim_clock lockstep_barrier.cc lockstep_timing.cc)
target_include_directories(mrslam_sim_clock PUBLIC ${CMAKE_SOURCE_DIR})
add_library(mrslam::sim_clock ALIAS mrslam_sim_clock)
