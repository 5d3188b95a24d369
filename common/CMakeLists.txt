# mrslam_common: geometry, grids, map images and the grid codec. No LCM here.
add_library(mrslam_common
  occupancy_grid.cc
  map_image.cc
  grid_codec.cc)
target_include_directories(mrslam_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_common PUBLIC Eigen3::Eigen
  PRIVATE ${OpenCV_LIBS} yaml-cpp PkgConfig::ZSTD)
add_library(mrslam::common ALIAS mrslam_common)

# mrslam_options_section: the reader of scenario sections (common/options_section.h), apart
# so that the geometry above does not pull in yaml-cpp for its users.
add_library(mrslam_options_section options_section.cc)
target_include_directories(mrslam_options_section PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_options_section PUBLIC yaml-cpp)
add_library(mrslam::options_section ALIAS mrslam_options_section)

# mrslam_checkpoint_file: the processes' checkpoint container (common/checkpoint_file.h).
# zlib: its CRC-32; nlohmann-json: its CBOR body.
add_library(mrslam_checkpoint_file checkpoint_file.cc)
target_include_directories(mrslam_checkpoint_file PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_checkpoint_file PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ZLIB::ZLIB)
add_library(mrslam::checkpoint_file ALIAS mrslam_checkpoint_file)
