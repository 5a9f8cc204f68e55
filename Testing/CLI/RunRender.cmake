# Runs vgRender once and checks what it did (ctest calls this with cmake -P).
#   RENDER        the vgRender executable
#   ARGS          its arguments, separated by "|"
#   EXPECT_EXIT   the exit status wanted (default 0)
# When EXPECT_EXIT is 0: OUTPUT (the PNG named in ARGS) must be written and stdout must report
# the sample count, and stderr a "vg render: warning:" line matching EXPECT_WARNING if it is
# given; then COMPARE (TestVGRenderCompare) runs with OUTPUT and COMPARE_ARGS ("|").
# Otherwise: stderr must be exactly one line, "vg render: error: ..." matching EXPECT_ERROR, and
# the status must be EXPECT_EXIT exactly (a crash reports a signal name instead, and fails).
if (NOT DEFINED EXPECT_EXIT)
  set(EXPECT_EXIT 0)
endif ()
string(REPLACE "|" ";" args "${ARGS}")
if (DEFINED OUTPUT)
  file(REMOVE "${OUTPUT}")
endif ()
execute_process(COMMAND "${RENDER}" ${args}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
message("vgRender ${args}\n--- status: ${status}\n--- stdout:\n${out}--- stderr:\n${err}---")
if (NOT "${status}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_EXIT}")
endif ()

if (EXPECT_EXIT EQUAL 0)
  if (NOT EXISTS "${OUTPUT}")
    message(FATAL_ERROR "${OUTPUT} was not written")
  endif ()
  if (NOT out MATCHES "done +[0-9.]+ s \\((ray casting|splatting) [0-9.]+ s\\), [1-9][0-9]* (samples|splats)")
    message(FATAL_ERROR "stdout does not report the time and a non-zero sample count")
  endif ()
  if (DEFINED EXPECT_WARNING AND NOT err MATCHES "vg render: warning: [^\n]*${EXPECT_WARNING}")
    message(FATAL_ERROR "stderr has no warning matching '${EXPECT_WARNING}'")
  endif ()
  if (DEFINED COMPARE)
    string(REPLACE "|" ";" compare_args "${COMPARE_ARGS}")
    execute_process(COMMAND "${COMPARE}" "${OUTPUT}" ${compare_args} RESULT_VARIABLE compared)
    if (NOT compared EQUAL 0)
      message(FATAL_ERROR "${OUTPUT} does not match (${COMPARE} ${compare_args})")
    endif ()
  endif ()
  return ()
endif ()

string(REGEX REPLACE "\n$" "" line "${err}")
if (line STREQUAL "" OR line MATCHES "\n")
  message(FATAL_ERROR "stderr is not exactly one line")
endif ()
if (NOT line MATCHES "^vg render: error: ")
  message(FATAL_ERROR "stderr does not start with 'vg render: error: '")
endif ()
if (NOT line MATCHES "${EXPECT_ERROR}")
  message(FATAL_ERROR "the error does not match '${EXPECT_ERROR}'")
endif ()
