# datasets area: the CARMEN log reader, odometry with drift, and the offline SLAM on logs.
find_package(ZLIB REQUIRED)  # the gzip test writes its own .gz
mrslam_add_catch_test(datasets_tests datasets
  SOURCES
    carmen_log_test.cc
    drifting_odometry_test.cc
    offline_slam_test.cc
  LIBS mrslam::datasets mrslam::common ZLIB::ZLIB)

# `mrslam slam` as a user runs it.
if(TARGET mrslam)
  mrslam_add_catch_test(datasets_slam_command_test datasets SOURCES slam_command_test.cc
    LIBS nlohmann_json::nlohmann_json)
  add_dependencies(datasets_slam_command_test mrslam)
endif()

# The offline SLAM on a stretch of a real log (skipped without the data): area slam, so that
# its cases read "slam.real log: ...".
mrslam_add_catch_test(datasets_real_log_test slam SOURCES real_log_test.cc
  LIBS mrslam::datasets)

# The log player of `mrslam run` on log robots (mrslam-logplay's library).
mrslam_add_catch_test(datasets_log_player_test datasets SOURCES log_player_test.cc
  LIBS mrslam::datasets_play)
