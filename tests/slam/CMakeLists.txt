# slam area: unit tests of the SLAM library on synthetic rooms, the map codec, and the
# process over LCM with the simulator.
add_library(mrslam_slam_test_world STATIC synthetic_world.cc)
target_link_libraries(mrslam_slam_test_world PUBLIC mrslam::slam)

mrslam_add_catch_test(slam_tests slam
  SOURCES
    log_odds_grid_test.cc
    line_landmarks_test.cc
    correlative_search_test.cc
    loop_closure_test.cc
    multi_resolution_map_test.cc
    pose_graph_test.cc
    scan_matcher_test.cc
    scan_spacing_test.cc
    scan_line_smoother_test.cc
    scan_to_scan_matcher_test.cc
    slam_processor_test.cc
    map_codec_test.cc
    moving_obstacle_test.cc
    slam_options_reader_test.cc
    slam_checkpoint_test.cc
  LIBS mrslam_slam_test_world mrslam::slam mrslam::slam_options mrslam::slam_checkpoint
    mrslam::checkpoint_file mrslam::common)

if(TARGET mrslam-slam AND TARGET mrslam-sim)
  mrslam_add_catch_test(slam_process_test slam
    SOURCES slam_process_test.cc
    LIBS mrslam::slam_eval mrslam::lcmio mrslam::scenario mrslam::common
    NETNS)
  add_dependencies(slam_process_test mrslam-slam mrslam-sim)
endif()

# The benchmark's bad options: exit code 2 and the reason, not an abort. Area "bench", so the
# sanitizer build (which builds no benchmark) leaves it out.
if(TARGET mrslam-bench-slam)
  foreach(bad "--levels;2;map.num_levels" "--graph-iterations;0;max_iterations"
              "--graph-min-step-m;-1;minimum steps")
    list(GET bad 0 option)
    list(GET bad 1 value)
    list(GET bad 2 reason)
    add_test(NAME "bench.mrslam-bench-slam ${option} ${value} exits with code 2 and names ${reason}"
      COMMAND sh -c "out=$(\"$0\" --only office ${option} ${value} 2>&1); rc=$?; echo \"$out\"; \
[ \"$rc\" -eq 2 ] && printf '%s' \"$out\" | grep -qF '${reason}'"
        $<TARGET_FILE:mrslam-bench-slam>)
  endforeach()
  # --logs: a folder without logs, and a malformed log, are bad input naming the file.
  set(bench_logs_dir ${CMAKE_CURRENT_BINARY_DIR}/bench_logs)
  file(MAKE_DIRECTORY ${bench_logs_dir}/empty ${bench_logs_dir}/malformed)
  file(WRITE ${bench_logs_dir}/malformed/broken.log "FLASER 3 1.0 2.0\n")
  foreach(case "empty;empty;no CARMEN log" "malformed;broken;broken.log:1")
    list(GET case 0 folder)
    list(GET case 1 log_name)
    list(GET case 2 reason)
    add_test(NAME "bench.mrslam-bench-slam --logs ${folder} exits with code 2 and names ${reason}"
      COMMAND sh -c "out=$(\"$0\" --only ${log_name} --logs \"$1\" 2>&1); rc=$?; echo \"$out\"; \
[ \"$rc\" -eq 2 ] && printf '%s' \"$out\" | grep -qF '${reason}'"
        $<TARGET_FILE:mrslam-bench-slam> ${bench_logs_dir}/${folder})
  endforeach()
endif()
