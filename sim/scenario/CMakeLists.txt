add_library(mrslam_scenario scenario.cc faults.cc floor_plan_preparation.cc)
target_include_directories(mrslam_scenario PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_scenario PUBLIC mrslam::common mrslam::options_section yaml-cpp
  Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
add_library(mrslam::scenario ALIAS mrslam_scenario)
# Where `log: data:...` paths point unless MRSLAM_DATA_DIR says otherwise at run time.
if(NOT DEFINED MRSLAM_DATA_DIR)
  get_filename_component(MRSLAM_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
endif()
target_compile_definitions(mrslam_scenario PRIVATE MRSLAM_DEFAULT_DATA_DIR="${MRSLAM_DATA_DIR}")
