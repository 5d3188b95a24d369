# mrslam_datasets: real laser logs (CARMEN) and odometry with drift for them. No LCM here.
find_package(ZLIB REQUIRED)
add_library(mrslam_datasets
  carmen_log.cc)
target_include_directories(mrslam_datasets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_datasets PUBLIC mrslam::common mrslam::slam Eigen3::Eigen
  PRIVATE ZLIB::ZLIB)
add_library(mrslam::datasets ALIAS mrslam_datasets)
