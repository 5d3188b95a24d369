# Area "tools": shared grid, image and geometry code.
mrslam_add_catch_test(common_test tools
  SOURCES map_image_test.cc beam_directions_test.cc options_section_test.cc
  checkpoint_file_test.cc rigid2_test.cc
  LIBS mrslam::common mrslam::options_section mrslam::checkpoint_file)
