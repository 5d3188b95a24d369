# The exploration benchmark, and the kinematic team model it (and a test) can run on.
add_library(mrslam_explore_model explore_model.cc)
target_include_directories(mrslam_explore_model PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_explore_model PUBLIC mrslam::decide)

add_executable(mrslam-bench-explore bench_explore.cc)
target_link_libraries(mrslam-bench-explore PRIVATE mrslam_explore_model mrslam::scenario
  mrslam::common CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
target_compile_definitions(mrslam-bench-explore PRIVATE
  MRSLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MRSLAM_BINARY_DIR="${CMAKE_BINARY_DIR}")
