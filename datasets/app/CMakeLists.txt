add_executable(mrslam-logplay logplay_main.cc)
target_link_libraries(mrslam-logplay PRIVATE mrslam::datasets_play mrslam::sim_lcm
  nlohmann_json::nlohmann_json CLI11::CLI11)
