# tools/: the multi-host run (tools/multihost-run makes its own network namespaces, root needed).
if(TARGET mrslam-slam AND TARGET mrslam-nav AND TARGET mrslam-merge AND TARGET mrslam-decide)
  mrslam_add_catch_test(multihost_test reliability SOURCES multihost_test.cc
    LIBS nlohmann_json::nlohmann_json)
  add_dependencies(multihost_test mrslam mrslam-sim mrslam-slam mrslam-nav mrslam-merge
    mrslam-decide)
endif()

# The repository carries no copy of the public data and no path of the machine it sits on.
add_test(NAME "tools.repository holds no shared data or machine paths"
  COMMAND ${CMAKE_SOURCE_DIR}/tools/check-no-shared-data ${MRSLAM_DATA_DIR})
set_tests_properties("tools.repository holds no shared data or machine paths" PROPERTIES
  SKIP_REGULAR_EXPRESSION "${MRSLAM_SKIP_REGEX}")

# The size rule of the code (issue #23): no function over 80 lines, none over 60 unexplained.
add_test(NAME "tools.no function over 80 lines, none over 60 without a reason"
  COMMAND ${CMAKE_SOURCE_DIR}/tools/function-lengths --check)

# `mrslam --version` and `mrslam <command> --version` name the version and the commit.
if(TARGET mrslam)
  foreach(command_line "--version" "run --version" "slam --version")
    separate_arguments(version_arguments UNIX_COMMAND "${command_line}")
    add_test(NAME "tools.mrslam ${command_line} prints the version and git hash"
      COMMAND $<TARGET_FILE:mrslam> ${version_arguments})
    set_tests_properties("tools.mrslam ${command_line} prints the version and git hash"
      PROPERTIES PASS_REGULAR_EXPRESSION "^mrslam ${PROJECT_VERSION} \\((unknown|[0-9a-f]+)")
  endforeach()
endif()

# `mrslam spy` shows a live run in the real lcm-spy, under Xvfb (screenshots in the build's
# spy_test/ folder; spy_probe.jar is the Java agent that reads lcm-spy's window).
if(TARGET mrslam AND TARGET mrslam-sim AND TARGET mrslam-slam AND TARGET mrslam-merge)
  set(probe_jar ${CMAKE_CURRENT_BINARY_DIR}/spy_probe.jar)
  set(probe_source ${CMAKE_CURRENT_SOURCE_DIR}/spy_probe/mrslam/spyprobe/SpyProbe.java)
  set(probe_classes ${CMAKE_CURRENT_BINARY_DIR}/spy_probe_classes)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/spy_probe.manifest
    "Premain-Class: mrslam.spyprobe.SpyProbe\n")
  add_custom_command(OUTPUT ${probe_jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${probe_classes}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${probe_classes}
    COMMAND ${Java_JAVAC_EXECUTABLE} -Xlint:all -Werror -cp ${MRSLAM_SPY_JAR} -d ${probe_classes}
      ${probe_source}
    COMMAND ${Java_JAR_EXECUTABLE} cfm ${probe_jar} ${CMAKE_CURRENT_BINARY_DIR}/spy_probe.manifest
      -C ${probe_classes} .
    DEPENDS ${probe_source} ${MRSLAM_SPY_JAR} mrslam_spy_jar
    COMMENT "javac the lcm-spy test probe, spy_probe.jar")
  add_custom_target(spy_probe_jar ALL DEPENDS ${probe_jar})
  mrslam_add_netns_test("tools.spy opens lcm-spy on a live run with every channel decoded"
    ${CMAKE_CURRENT_SOURCE_DIR}/spy_screenshot_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${probe_jar} ${CMAKE_CURRENT_BINARY_DIR}/spy_test)
endif()

# `mrslam replay` of a log recorded by stock lcm-logger, without mrslam's LOG.json.
if(TARGET mrslam AND TARGET mrslam-sim AND TARGET mrslam-slam AND TARGET mrslam-merge)
  mrslam_add_netns_test("tools.replay plays a stock lcm-logger log with --scenario"
    ${CMAKE_CURRENT_SOURCE_DIR}/replay_stock_log_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/replay_stock_test)
endif()

# Stock lcm-logplayer of a `mrslam run --log` log drives `mrslam monitor` like a live run.
if(TARGET mrslam AND TARGET mrslam-sim AND TARGET mrslam-slam AND TARGET mrslam-merge)
  mrslam_add_netns_test("tools.logplayer of a run's log drives mrslam monitor"
    ${CMAKE_CURRENT_SOURCE_DIR}/logplayer_monitor_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/logplayer_monitor_test)
endif()

# LCM_DEFAULT_URL, LCM's own variable, is honoured after --lcm-url and MRSLAM_LCM_URL.
if(TARGET mrslam AND TARGET mrslam-sim)
  set(default_url "udpm://239.255.76.67:7791?ttl=0")
  mrslam_add_netns_test("tools.mrslam run takes its URL from LCM_DEFAULT_URL"
    env -u MRSLAM_LCM_URL LCM_DEFAULT_URL=${default_url} $<TARGET_FILE:mrslam> run
    ${CMAKE_SOURCE_DIR}/scenarios/small.yaml --controller wander --without slam,merge,render
    --time-limit 2 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/lcm_default_url_run)
  set_tests_properties("tools.mrslam run takes its URL from LCM_DEFAULT_URL" PROPERTIES
    PASS_REGULAR_EXPRESSION "LCM URL udpm://239\\.255\\.76\\.67:7791\\?ttl=0")
  add_test(NAME "tools.mrslam spy takes its URL from LCM_DEFAULT_URL after MRSLAM_LCM_URL"
    COMMAND env -u MRSLAM_LCM_URL LCM_DEFAULT_URL=${default_url} $<TARGET_FILE:mrslam> spy --print)
  set_tests_properties("tools.mrslam spy takes its URL from LCM_DEFAULT_URL after MRSLAM_LCM_URL"
    PROPERTIES PASS_REGULAR_EXPRESSION "--lcm-url=udpm://239\\.255\\.76\\.67:7791\\?ttl=0")
  add_test(NAME "tools.mrslam spy prefers MRSLAM_LCM_URL to LCM_DEFAULT_URL"
    COMMAND env MRSLAM_LCM_URL=udpm://239.255.76.67:7792?ttl=0 LCM_DEFAULT_URL=${default_url}
      $<TARGET_FILE:mrslam> spy --print)
  set_tests_properties("tools.mrslam spy prefers MRSLAM_LCM_URL to LCM_DEFAULT_URL"
    PROPERTIES PASS_REGULAR_EXPRESSION "--lcm-url=udpm://239\\.255\\.76\\.67:7792\\?ttl=0")
endif()

# Every run writes TUM trajectories; the ATE recomputed from them equals report.json's.
if(TARGET mrslam AND TARGET mrslam-sim AND TARGET mrslam-slam)
  mrslam_add_netns_test("tools.trajectories in TUM format give the report's ATE"
    ${CMAKE_CURRENT_SOURCE_DIR}/trajectories_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/trajectory_run)
endif()

# `run --json` and `experiment --json`: the summary as one JSON object alone on stdout.
if(TARGET mrslam AND TARGET mrslam-sim AND TARGET mrslam-slam)
  mrslam_add_netns_test("tools.run and experiment --json print one JSON object"
    ${CMAKE_CURRENT_SOURCE_DIR}/json_summary_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/json_summary_test)
endif()

# Exit code 3: a crashed simulator or one that cannot be started (1 is the time limit's).
if(TARGET mrslam)
  mrslam_add_netns_test("tools.exit codes: run exits 3 when the simulator crashes or is missing"
    ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/exit_codes_test)
endif()

# A typo in a process's own scenario section exits 2 naming the key, before anything starts.
if(TARGET mrslam)
  mrslam_add_netns_test("tools.mrslam run exits 2 naming a typo in a process's section"
    ${CMAKE_CURRENT_SOURCE_DIR}/bad_section_test.sh ${CMAKE_BINARY_DIR}/bin
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bad_section_test)
endif()
