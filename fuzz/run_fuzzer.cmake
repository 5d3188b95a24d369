# Runs one libFuzzer binary for a bounded time on a copy of its seed corpus, so that the
# source tree is never written. Fails when the fuzzer finds a crash, leak, timeout or OOM.
# A fixed seed makes a red run repeatable from its log; a seed of 0 lets libFuzzer pick one.
#   cmake -DFUZZER=bin -DCORPUS=dir -DWORK_DIR=dir -DSECONDS=n [-DSEED=n] [-DDICT=file]
#         -P run_fuzzer.cmake
foreach(var FUZZER CORPUS WORK_DIR SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus ${WORK_DIR}/artifacts)
file(GLOB seeds ${CORPUS}/*)
if(NOT seeds)
  message(FATAL_ERROR "run_fuzzer.cmake: no seeds in ${CORPUS}")
endif()
file(COPY ${seeds} DESTINATION ${WORK_DIR}/corpus)
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
set(dict_args "")
if(DEFINED DICT AND EXISTS "${DICT}")
  set(dict_args -dict=${DICT})
endif()
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -seed=${SEED} -rss_limit_mb=2048 -timeout=60
          -print_final_stats=1 ${dict_args} -artifact_prefix=${WORK_DIR}/artifacts/
          ${WORK_DIR}/corpus
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  file(GLOB artifacts ${WORK_DIR}/artifacts/*)
  message(FATAL_ERROR "${FUZZER} found a bug (exit ${result}); reproducers: ${artifacts}\n"
                      "Rerun one with: ${FUZZER} FILE")
endif()
