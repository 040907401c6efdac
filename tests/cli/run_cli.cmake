# Runs ${HBF} with ${ARGS} (a ;-list) and checks the exit code and, optionally, stdout/stderr regexes.
execute_process(COMMAND ${HBF} ${ARGS}
                WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
set(ok TRUE)
if(NOT "${code}" STREQUAL "${EXPECT_EXIT}")
  message(SEND_ERROR "exit code ${code}, expected ${EXPECT_EXIT}")
  set(ok FALSE)
endif()
if(EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(SEND_ERROR "stdout does not match '${EXPECT_STDOUT}'")
  set(ok FALSE)
endif()
if(EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(SEND_ERROR "stderr does not match '${EXPECT_STDERR}'")
  set(ok FALSE)
endif()
if(NOT ok)
  message(FATAL_ERROR "hbf ${ARGS}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
endif()
