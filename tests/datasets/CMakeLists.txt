# datasets area: the CARMEN log reader, odometry with drift, and the offline SLAM on logs.
find_package(ZLIB REQUIRED)  # the gzip test writes its own .gz
mrslam_add_catch_test(datasets_tests datasets
  SOURCES
    carmen_log_test.cc
    drifting_odometry_test.cc
  LIBS mrslam::datasets mrslam::common ZLIB::ZLIB)

# The log player of `mrslam run` on log robots (mrslam-logplay's library).
mrslam_add_catch_test(datasets_log_player_test datasets SOURCES log_player_test.cc
  LIBS mrslam::datasets_play)

# The log player of `mrslam run` on log robots (mrslam-logplay's library).
mrslam_add_catch_test(datasets_log_player_test datasets SOURCES log_player_test.cc
  LIBS mrslam::datasets_play)
