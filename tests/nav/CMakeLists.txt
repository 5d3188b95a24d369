# Navigation tests. Their ctest area is decide (issue 5 owns navigation).
mrslam_add_catch_test(mrslam_nav_tests decide
  SOURCES cost_map_test.cc grid_planner_test.cc path_smoother_test.cc local_controller_test.cc
          navigator_test.cc reachable_area_test.cc
  LIBS mrslam::nav)

# mrslam-nav itself over LCM.
if(TARGET mrslam-nav)
  mrslam_add_catch_test(nav_process_test decide SOURCES nav_process_test.cc LIBS mrslam::lcmio
    NETNS)
  add_dependencies(nav_process_test mrslam-nav)
endif()

# The `nav:` section reader of the process.
mrslam_add_catch_test(nav_config_tests decide SOURCES nav_config_test.cc
  LIBS mrslam_nav_app_config)
