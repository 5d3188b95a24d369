# mrslam-render: the run's renderer on LCM (a thin shell around mrslam::render).
add_executable(mrslam-render render_main.cc)
target_link_libraries(mrslam-render PRIVATE mrslam::render mrslam::scenario mrslam::datasets_play
  mrslam::lcmio mrslam::lcmtypes CLI11::CLI11 yaml-cpp)
