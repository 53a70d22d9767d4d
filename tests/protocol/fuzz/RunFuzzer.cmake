# ctest driver of the decoder fuzzer: replays the saved corpus, then fuzzes for a bounded time.
# New inputs go to a scratch corpus in the build tree, crash inputs next to it.
file(MAKE_DIRECTORY "${WORK_DIR}/corpus")
execute_process(
  COMMAND "${FUZZER}" -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
          -print_final_stats=1 "-artifact_prefix=${WORK_DIR}/" "${WORK_DIR}/corpus" "${CORPUS}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "decoder fuzzer failed (exit ${rc}); the input is in ${WORK_DIR}/")
endif()
