# Decision-making tests (frontiers, decision tree, groups, end detection): area decide.
mrslam_add_catch_test(mrslam_decide_tests decide
  SOURCES frontier_finder_test.cc frontier_viewpoint_test.cc map_group_test.cc decision_test.cc
          exploration_monitor_test.cc decider_test.cc group_builder_test.cc
          decide_config_test.cc
  LIBS mrslam::decide mrslam_decide_app_lib)

# Closed-loop exploration on the kinematic team model (no LCM).
mrslam_add_catch_test(mrslam_explore_model_tests decide
  SOURCES explore_model_test.cc
  LIBS mrslam_explore_model mrslam::scenario)

# The whole system over LCM (needs every process; runs in its own network namespace).
mrslam_add_catch_test(mrslam_explore_run_tests decide NETNS
  SOURCES explore_run_test.cc
  LIBS nlohmann_json::nlohmann_json)

# Area reliability: decide, or a robot's nav, killed and restarted mid-run (README.md, "Faults").
mrslam_add_catch_test(decide_restart_run_tests reliability NETNS
  SOURCES restart_run_test.cc
  LIBS nlohmann_json::nlohmann_json)
foreach(process mrslam mrslam-sim mrslam-slam mrslam-merge mrslam-nav mrslam-decide)
  if(TARGET ${process})
    add_dependencies(mrslam_explore_run_tests ${process})
    add_dependencies(decide_restart_run_tests ${process})
  endif()
endforeach()
