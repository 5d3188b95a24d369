# merge: pairwise map merging (the paper's pipeline and a feature baseline), Algorithm 1,
# hysteresis, the `mrslam merge` command, the benchmark and the online process. See README.md.
add_library(mrslam_merge
  classified_grid.cc
  corner_detector.cc
  cylindrical_descriptor.cc
  distance_field.cc
  feature_matcher.cc
  grid_fusion.cc
  map_matcher.cc
  merger_checkpoint.cc
  merger_state_file.cc
  multi_map_merger.cc
  online_merger.cc
  paper_matcher.cc
  spectrum_search.cc
  staged_matcher.cc
  structural_walls.cc
  transform_hysteresis.cc)
target_include_directories(mrslam_merge PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_merge PUBLIC mrslam::common mrslam::checkpoint_file Eigen3::Eigen
  PRIVATE ${OpenCV_LIBS})
add_library(mrslam::merge ALIAS mrslam_merge)
# The descriptor similarity is a popcount per 64 bits: use the instruction where there is one.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mpopcnt MRSLAM_MERGE_HAVE_POPCNT)
if(MRSLAM_MERGE_HAVE_POPCNT)
  target_compile_options(mrslam_merge PRIVATE -mpopcnt)
endif()

# The `mrslam merge` command, as a library for the launcher and as a standalone tool.
add_library(mrslam_merge_cli merge_command.cc)
target_include_directories(mrslam_merge_cli PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_merge_cli PUBLIC mrslam::merge
  PRIVATE mrslam::common CLI11::CLI11 nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_library(mrslam::merge_cli ALIAS mrslam_merge_cli)

add_executable(mrslam-merge-tool merge_tool_main.cc)
target_link_libraries(mrslam-merge-tool PRIVATE mrslam_merge_cli)

add_executable(mrslam-bench-merge bench/bench_merge.cc bench/log_map_pairs.cc)
target_link_libraries(mrslam-bench-merge PRIVATE mrslam::merge mrslam::common mrslam::datasets CLI11::CLI11
  nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_compile_definitions(mrslam-bench-merge PRIVATE MRSLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt AND TARGET mrslam::lcmio)
  add_subdirectory(app)
endif()
