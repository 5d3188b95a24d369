mrslam_add_catch_test(sim_scenario_test sim SOURCES scenario_test.cc shipped_scenarios_test.cc faults_test.cc
  floor_plan_preparation_test.cc
  LIBS mrslam::scenario)
