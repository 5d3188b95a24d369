# mrslam-render: the run's renderer on LCM (a thin shell around mrslam::render).
# mrslam_render_options: its `render:` section reader, which the launcher checks before a run.
add_library(mrslam_render_options render_options.cc)
target_include_directories(mrslam_render_options PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mrslam_render_options PUBLIC mrslam::options_section)
add_library(mrslam::render_options ALIAS mrslam_render_options)

add_executable(mrslam-render render_main.cc)
target_link_libraries(mrslam-render PRIVATE mrslam::render_options mrslam::render
  mrslam::scenario mrslam::datasets_play mrslam::lcmio mrslam::lcmtypes CLI11::CLI11 yaml-cpp)
