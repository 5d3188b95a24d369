# mrslam-merge: the online merge process (a thin LCM shell around mrslam::merge).
# mrslam_merge_app_config: its `merge:` section reader, which the launcher checks before a run.
add_library(mrslam_merge_app_config merge_config.cc)
target_include_directories(mrslam_merge_app_config PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_merge_app_config PUBLIC mrslam::merge mrslam::options_section)
add_library(mrslam::merge_app_config ALIAS mrslam_merge_app_config)

add_executable(mrslam-merge merge_main.cc)
target_link_libraries(mrslam-merge PRIVATE mrslam::merge_app_config mrslam::merge mrslam::lcmio
  mrslam::scenario mrslam::common CLI11::CLI11)
