# Determinism across processes (docs/reliability.md): three fresh `hbf plan --seed 1
# --max-iterations ${ITER} --out` processes on ${SCENE} write byte-identical plan files, and end
# with the same exit code. The iteration budget, not the clock, must end an unsolved run: the
# timeout is generous (${TIMEOUT} s) and a run that hits it fails the test (a clock-bound result is
# not reproducible).
file(MAKE_DIRECTORY ${OUTDIR})
set(first "")
foreach(i 1 2 3)
  set(out ${OUTDIR}/plan-${i}.json)
  file(REMOVE ${out})
  execute_process(COMMAND ${HBF} plan ${SCENE} --seed 1 --max-iterations ${ITER}
                          --timeout ${TIMEOUT} --json --out ${out}
                  WORKING_DIRECTORY ${WORKDIR}
                  RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT code MATCHES "^[01]$")
    message(FATAL_ERROR "run ${i}: exit ${code}\n${stdout}\n${stderr}")
  endif()
  if(code EQUAL 1 AND stdout MATCHES "\"time_s\":([0-9.]+)")
    if(CMAKE_MATCH_1 GREATER_EQUAL ${TIMEOUT})
      message(FATAL_ERROR "run ${i} hit the ${TIMEOUT} s clock limit: not a reproducible result")
    endif()
  endif()
  file(READ ${out} bytes HEX)
  if(i EQUAL 1)
    set(first "${bytes}")
    set(firstCode ${code})
    string(REGEX MATCH "\"status\":\"[a-z]+\"" status "${stdout}")
  else()
    if(NOT code EQUAL firstCode)
      message(FATAL_ERROR "run ${i} exited ${code}, run 1 exited ${firstCode}")
    endif()
    if(NOT bytes STREQUAL first)
      message(FATAL_ERROR "run ${i} wrote a plan file that differs from run 1's: ${OUTDIR}")
    endif()
  endif()
endforeach()
file(SIZE ${OUTDIR}/plan-1.json size)
message(STATUS "${SCENE}: 3 identical plan files (${size} bytes), ${status}, exit ${firstCode}")
