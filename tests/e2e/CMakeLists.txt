mrslam_add_catch_test(e2e_run_test e2e SOURCES run_test.cc LIBS nlohmann_json::nlohmann_json
  NETNS)
# The runs need the programs they start.
add_dependencies(e2e_run_test mrslam mrslam-sim)

# Exploration needs every process; it is registered once they are all built.
if(TARGET mrslam-slam AND TARGET mrslam-nav AND TARGET mrslam-decide AND TARGET mrslam-merge)
  mrslam_add_catch_test(e2e_explore_test e2e SOURCES explore_test.cc
    LIBS nlohmann_json::nlohmann_json NETNS)
  # Area "reliability" (issue #8): one whole run per injected fault, and corrupt messages and
  # run isolation (see README.md, "Faults").
  mrslam_add_catch_test(e2e_faults_test reliability SOURCES faults_test.cc
    LIBS nlohmann_json::nlohmann_json NETNS)
  mrslam_add_catch_test(e2e_isolation_test reliability SOURCES isolation_test.cc
    LIBS nlohmann_json::nlohmann_json NETNS)
  # Opt-in (label large, left out of scripts/bootstrap test): six robots on a real floor plan.
  add_test(NAME "e2e.large: six robots explore a 400 square metre real floor plan"
    COMMAND e2e_explore_test "[large]")
  set_tests_properties("e2e.large: six robots explore a 400 square metre real floor plan"
    PROPERTIES LABELS large TIMEOUT 3600 SKIP_REGULAR_EXPRESSION "${MRSLAM_SKIP_REGEX}")
  foreach(test e2e_explore_test e2e_faults_test e2e_isolation_test)
    add_dependencies(${test} mrslam mrslam-sim mrslam-slam mrslam-nav mrslam-decide mrslam-merge)
  endforeach()
endif()

# Log robots (issue 18): mrslam-logplay in place of the sim, on the real Intel log (skipped
# without the data directory).
if(TARGET mrslam-logplay AND TARGET mrslam-slam AND TARGET mrslam-merge)
  mrslam_add_catch_test(e2e_log_robots_test e2e SOURCES log_robots_test.cc
    LIBS nlohmann_json::nlohmann_json mrslam::datasets NETNS)
  add_dependencies(e2e_log_robots_test mrslam mrslam-logplay mrslam-slam mrslam-merge)
endif()
