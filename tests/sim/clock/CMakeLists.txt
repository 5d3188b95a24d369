mrslam_add_catch_test(sim_clock_test sim SOURCES lockstep_barrier_test.cc lockstep_timing_test.cc LIBS mrslam::sim_clock)
